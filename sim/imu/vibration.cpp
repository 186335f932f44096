#include "sim/imu/vibration.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/rotation.h"

namespace winta::sim {
namespace {

constexpr double kTwoPi = 2.0 * kPi;
// Terms of the alias sum either side of f: the resonance's tail falls as 1/f^2, so the omitted
// remainder is below 1e-6 of the in-band density for every valid mode at any rate >= 10 Hz.
constexpr int kAliasTerms = 4000;

// Exact transition of the resonance over T in normalised states z = [w x, x'] (both unit
// variance in steady state), and the Cholesky factor of its process noise I - Phi Phi^T.
void discretise(double hz, double damping, double T, Eigen::Matrix2d& Phi, Eigen::Matrix2d& L) {
  const double w = kTwoPi * hz, a = damping * w, wd = w * std::sqrt(1.0 - damping * damping);
  const double e = std::exp(-a * T), c = std::cos(wd * T), s = std::sin(wd * T);
  // e^{A T} for A = [[0, 1], [-w^2, -2 a]] in x, then D e^{AT} D^-1 with D = diag(w, 1).
  Phi << e * (c + a / wd * s), e * w * s / wd,
         -e * w * s / wd, e * (c - a / wd * s);
  Eigen::Matrix2d Q = Eigen::Matrix2d::Identity() - Phi * Phi.transpose();
  Q = 0.5 * (Q + Q.transpose());
  Eigen::LLT<Eigen::Matrix2d> llt(Q);
  if (llt.info() != Eigen::Success) throw std::runtime_error("vibration: resonance discretisation not positive definite");
  L = llt.matrixL();
}

Eigen::Matrix<double, 6, 1> channels(const Eigen::Vector3d& gyro_deg_s, const Eigen::Vector3d& accel_mps2, double k) {
  Eigen::Matrix<double, 6, 1> c;
  c << k * gyro_deg_s * kDegToRad, k * accel_mps2;
  return c;
}

}  // namespace

double road_mode_psd(double hz, double damping, double f_hz) {
  const double w = kTwoPi * hz, W = kTwoPi * f_hz;
  const double d = w * w - W * W, b = 2.0 * damping * w * W;
  return 4.0 * damping * w * W * W / (d * d + b * b);
}

double aliased_psd_one_sided(double hz, double damping, double fs_hz, double f_hz) {
  double sum = road_mode_psd(hz, damping, f_hz);
  for (int k = 1; k <= kAliasTerms; ++k)
    sum += road_mode_psd(hz, damping, f_hz - k * fs_hz) + road_mode_psd(hz, damping, f_hz + k * fs_hz);
  return 2.0 * sum;
}

double alias_frequency(double f_hz, double fs_hz) {
  const double r = std::fmod(std::fabs(f_hz), fs_hz);
  return r > 0.5 * fs_hz ? fs_hz - r : r;
}

ImuVibration::ImuVibration(const VibrationOptions& options, double rate_hz, std::uint64_t run_seed)
    : opt_(options), dt_s_(rate_hz > 0.0 ? 1.0 / rate_hz : 0.0), rng_(run_seed, RandomStream::ImuVibration) {
  auto errors = options.validate();
  if (!(rate_hz > 0.0)) errors.push_back("rate_hz must be > 0");
  if (!errors.empty()) {
    std::string msg = "VibrationOptions invalid:";
    for (const auto& e : errors) msg += " " + e + ";";
    throw std::runtime_error(msg);
  }
  // per-run draws in a fixed order: harmonic phases, then each mode's stationary initial state
  for (int c = 0; c < 6; ++c) engine_phase_rad_[c] = rng_.uniform(0.0, kTwoPi);
  engine_amp_ = channels(options.engine_gyro_rms_deg_s, options.engine_accel_rms_mps2, std::sqrt(2.0) * options.scale);
  for (int k = 0; k < kEngineFloorModes + kRoadModes; ++k) {  // the engine floor, then the road modes
    const bool road = k >= kEngineFloorModes;
    const ResonanceMode& r = road ? options.road[k - kEngineFloorModes] : options.engine_floor[k];
    Mode m;
    discretise(r.hz, r.damping, dt_s_, m.Phi, m.L);
    for (int c = 0; c < 6; ++c) {
      const double z0 = rng_.normal(), z1 = rng_.normal();
      m.x.col(c) << z0, z1;
    }
    m.rms = channels(r.gyro_rms_deg_s, r.accel_rms_mps2, options.scale);
    m.speed_scaled = road;
    modes_.push_back(m);
  }
}

VibrationRates ImuVibration::next(double speed_mps) {
  const double v = std::max(0.0, speed_mps);
  const double g = v < kStandstillSpeedMps ? 0.0 : std::pow(v / opt_.road_ref_speed_mps, opt_.road_speed_exponent);
  Eigen::Matrix<double, 6, 1> y;
  for (int c = 0; c < 6; ++c) y[c] = engine_amp_[c] * std::sin(phase_rad_ + engine_phase_rad_[c]);
  for (const Mode& m : modes_) y += (m.speed_scaled ? g : 1.0) * m.rms.cwiseProduct(m.x.row(1).transpose());

  // advance to the next output instant; the draws do not depend on the speed or the amplitudes
  const double rpm = std::min(opt_.engine_max_rpm, opt_.engine_idle_rpm + opt_.engine_rpm_per_mps * v);
  phase_rad_ = std::fmod(phase_rad_ + kTwoPi * opt_.engine_order * rpm / 60.0 * dt_s_, kTwoPi);
  for (Mode& m : modes_) {
    for (int c = 0; c < 6; ++c) {
      const double n0 = rng_.normal(), n1 = rng_.normal();
      m.x.col(c) = m.Phi * m.x.col(c) + m.L * Eigen::Vector2d(n0, n1);
    }
  }
  VibrationRates out;
  out.omega_b_rad_s = y.head<3>();
  out.f_b_mps2 = y.tail<3>();
  return out;
}

void add_vibration(std::vector<ImuSample>& imu, const TruthTrajectory& truth, const VibrationOptions& options,
                   double rate_hz, std::uint64_t run_seed) {
  if (!options.enabled()) return;
  ImuVibration vibration(options, rate_hz, run_seed);
  for (ImuSample& s : imu) {
    const VibrationRates r = vibration.next(truth.interpolate(s.t_s).v_n_mps.norm());
    s.dtheta_b_rad += r.omega_b_rad_s * s.dt_s;
    s.dvel_b_mps += r.f_b_mps2 * s.dt_s;
  }
}

}  // namespace winta::sim

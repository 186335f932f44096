#pragma once
// Test-only synthetic drives whose truth is, by construction, the strapdown integration of
// clean increments: the commanded body motion (forward acceleration, yaw rate) is turned into
// increments with the INS model at the current truth state, and the truth is the Strapdown
// output. Any estimator error is then due to the noise and errors the test adds.
#include <cmath>
#include <vector>

#include "core/geodesy.h"
#include "core/gnss_sample.h"
#include "core/imu_sample.h"
#include "core/odometry_sample.h"
#include "core/rotation.h"
#include "estimator/ins/strapdown.h"

namespace winta::est::test {

struct DriveProfile {
  double rate_hz = 100.0;        // IMU rate [Hz]
  double static_s = 5.0;         // static start [s]
  double accel_s = 5.0;          // forward acceleration phase after it [s]
  double accel_mps2 = 1.0;       // [m/s^2]
  double total_s = 60.0;         // [s]
  double turn_rate_rad_s = 0.2;  // amplitude of the sinusoidal yaw rate after the acceleration [rad/s]
  double turn_period_s = 20.0;   // [s]
  double yaw0_rad = 0.3;         // initial yaw [rad]
  double roll0_rad = 0.0, pitch0_rad = 0.0;
  double v0_mps = 0.0;           // initial forward speed (a start at speed) [m/s]
};

struct SyntheticDrive {
  Geodetic origin{0.5, 0.2, 100.0};
  std::vector<ImuSample> imu;   // clean increments, k = 1..N on the grid k / rate
  std::vector<NavState> truth;  // truth[k] at t = k / rate (truth[0] = start)
};

inline SyntheticDrive make_drive(const DriveProfile& d) {
  SyntheticDrive out;
  const LocalNedFrame frame(out.origin);
  NavState x;
  x.q_n_b = quat_from_euler(d.roll0_rad, d.pitch0_rad, d.yaw0_rad);
  x.v_n_mps = x.q_n_b * Eigen::Vector3d(d.v0_mps, 0.0, 0.0);
  Strapdown ins(frame, x);
  out.truth.push_back(x);
  const double dt = 1.0 / d.rate_hz;
  const int n = static_cast<int>(std::lround(d.total_s * d.rate_hz));
  for (int k = 1; k <= n; ++k) {
    const double tm = (k - 0.5) * dt;
    const NavState& s = ins.state();
    const Eigen::Matrix3d C_b_n = s.q_n_b.toRotationMatrix().transpose();
    const NavFrameRates r = nav_frame_rates(frame, s.p_n_m, s.v_n_mps);
    const double t_turn = tm - d.static_s - d.accel_s;
    const double a = (tm > d.static_s && tm <= d.static_s + d.accel_s) ? d.accel_mps2 : 0.0;
    const double yaw_rate = t_turn > 0 ? d.turn_rate_rad_s * std::sin(2.0 * kPi * t_turn / d.turn_period_s) : 0.0;
    const double v_fwd = (C_b_n * s.v_n_mps).x() + 0.5 * a * dt;
    ImuSample imu;
    imu.t_s = k * dt;
    imu.dt_s = dt;
    imu.dtheta_b_rad = (Eigen::Vector3d(0, 0, yaw_rate) + C_b_n * (r.omega_ie_n_rad_s + r.omega_en_n_rad_s)) * dt;
    imu.dvel_b_mps = (Eigen::Vector3d(a, v_fwd * yaw_rate, 0) +
                      C_b_n * (-r.g_n_mps2 + (2.0 * r.omega_ie_n_rad_s + r.omega_en_n_rad_s).cross(s.v_n_mps))) * dt;
    ins.propagate(imu);
    out.imu.push_back(imu);
    out.truth.push_back(ins.state());
  }
  return out;
}

// Antenna positions at every full second (status FIX, honest sigma), optionally with noise.
template <class Rng>
std::vector<GnssSample> make_gnss(const SyntheticDrive& d, const Eigen::Vector3d& l_b, double rate_hz,
                                  const Eigen::Vector3d& sigma, Rng* rng) {
  const LocalNedFrame frame(d.origin);
  std::vector<GnssSample> g;
  const double imu_rate = 1.0 / d.imu.front().dt_s;
  const int step = static_cast<int>(std::lround(imu_rate / rate_hz));
  for (std::size_t k = 0; k < d.truth.size(); k += step) {
    GnssSample s;
    s.t_s = d.truth[k].t_s;
    s.p_n_m = d.truth[k].p_n_m + d.truth[k].q_n_b * l_b;
    if (rng)
      for (int i = 0; i < 3; ++i) s.p_n_m[i] += sigma[i] * rng->normal();
    const Geodetic geo = frame.to_geodetic(s.p_n_m);
    s.lat_rad = geo.lat_rad; s.lon_rad = geo.lon_rad; s.h_m = geo.h_m;
    s.sigma_ned_m = sigma;
    s.status = GnssStatus::Fix;
    s.num_sats = 20;
    g.push_back(s);
  }
  return g;
}

// Perfect LIO in its level frame l (yaw 0 and origin at the start pose).
inline std::vector<OdometrySample> make_lio(const SyntheticDrive& d, double rate_hz) {
  std::vector<OdometrySample> l;
  const double yaw0 = yaw_from_quat(d.truth.front().q_n_b);
  const Eigen::Matrix3d R_l_n = Eigen::AngleAxisd(-yaw0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double imu_rate = 1.0 / d.imu.front().dt_s;
  const int step = static_cast<int>(std::lround(imu_rate / rate_hz));
  for (std::size_t k = 0; k < d.truth.size(); k += step) {
    OdometrySample s;
    s.t_s = d.truth[k].t_s;
    s.p_l_m = R_l_n * (d.truth[k].p_n_m - d.truth.front().p_n_m);
    s.q_l_b = Eigen::Quaterniond(R_l_n) * d.truth[k].q_n_b;
    s.v_l_mps = R_l_n * d.truth[k].v_n_mps;
    s.cov_pose = Eigen::Matrix<double, 6, 6>::Identity() * 1e-6;
    l.push_back(s);
  }
  return l;
}

}  // namespace winta::est::test

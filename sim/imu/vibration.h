#pragma once
// IMU vibration (model and keys: vibration_options.h): engine harmonics plus speed-scaled road
// resonances, sampled the way a MEMS IMU polled without an anti-alias filter samples them.
//
// Sampling. Each process is continuous in time and is evaluated exactly at the output instants
// t_k (a point sample), never averaged over the interval: the harmonic from its integrated phase,
// each resonance by the exact discretisation of its stochastic differential equation over one
// output period (Phi = e^{A T}, Q_d = P_inf - Phi P_inf Phi^T; no internal high rate is needed
// because the discretisation is exact). So energy above Nyquist folds back as a real polled
// sensor's does: a harmonic at f appears at |f - k fs|, and the sampled resonance's PSD is the
// aliased sum sum_k S(f - k fs) of its continuous PSD (aliased_psd_one_sided()). The sample
// enters the output increment as y(t_k) dt: the increment of a sensor that reports the sampled
// rate, which is what the car log's logger records.
//
// The vibration is a sensor effect: the truth trajectory is untouched (its zero-mean processes
// are added to the ideal increments before the sensor error model, so they pass through scale
// factor, misalignment, saturation and quantization like any sensed motion).
// Randomness: Rng(run_seed, RandomStream::ImuVibration); nothing is drawn when disabled.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/imu_sample.h"
#include "core/random.h"
#include "core/truth.h"
#include "sim/imu/vibration_options.h"

namespace winta::sim {

// Two-sided PSD [1/Hz] of a unit-variance resonance, the velocity x' of
//   x'' + 2 zeta w x' + w^2 x = sigma n(t),  n white (unit intensity), w = 2 pi hz,
// with sigma^2 = 4 zeta w so that var x' = 1 (and var x = 1 / w^2, E[x x'] = 0). With W = 2 pi f:
//   S(f) = 4 zeta w W^2 / ((w^2 - W^2)^2 + (2 zeta w W)^2),  integral over all f = 1.
// Zero at f = 0, so the mode has no DC and its continuous integral (x) stays bounded.
double road_mode_psd(double hz, double damping, double f_hz);
// One-sided PSD [1/Hz] on [0, fs/2] of the same resonance point-sampled at fs: 2 sum_k S(f - k fs).
double aliased_psd_one_sided(double hz, double damping, double fs_hz, double f_hz);
// Where a tone at f appears after sampling at fs: |f - k fs| folded into [0, fs/2].
double alias_frequency(double f_hz, double fs_hz);

struct VibrationRates {
  Eigen::Vector3d omega_b_rad_s = Eigen::Vector3d::Zero();  // added angular rate, body [rad/s]
  Eigen::Vector3d f_b_mps2 = Eigen::Vector3d::Zero();       // added specific force, body [m/s^2]
};

class ImuVibration {
 public:
  // Throws std::runtime_error if options.validate() reports errors or rate_hz <= 0.
  ImuVibration(const VibrationOptions& options, double rate_hz, std::uint64_t run_seed);
  // The vibration at the current output instant for the given ground speed, then advances all
  // processes by one output period 1 / rate_hz. Call once per output sample, in time order.
  VibrationRates next(double speed_mps);

 private:
  struct Mode {  // one resonance, exactly discretised over the output period
    Eigen::Matrix2d Phi, L;  // transition, Cholesky factor of Q_d
    Eigen::Matrix<double, 2, 6> x;  // states [x, x'] per (gyro xyz, accel xyz), x' unit variance
    Eigen::Matrix<double, 6, 1> rms;  // gyro [rad/s] xyz, accel [m/s^2] xyz (road: at the reference speed)
    bool speed_scaled = true;         // road modes: times g(v); the engine floor: not
  };
  VibrationOptions opt_;
  double dt_s_;
  Rng rng_;
  double phase_rad_ = 0.0;
  Eigen::Matrix<double, 6, 1> engine_phase_rad_, engine_amp_;  // per-channel offset, peak amplitude
  std::vector<Mode> modes_;
};

// Adds the vibration to every sample of an ideal increment stream on a fixed grid at rate_hz
// (speed from the truth at each sample's end time). No-op when !options.enabled().
void add_vibration(std::vector<ImuSample>& imu, const TruthTrajectory& truth, const VibrationOptions& options,
                   double rate_hz, std::uint64_t run_seed);

}  // namespace winta::sim

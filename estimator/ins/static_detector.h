#pragma once
// Static-start detection from evidence: a stretch at the beginning of the data counts as a
// standstill only if the IMU's own statistics say so and, where GNSS is available, the antenna
// did not move within its reported sigma. Levelling, the gyro-bias initialisation and the
// zero-velocity updates of every method use nothing else (estimator/docs/math.md,
// "Initialization" 1).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/gnss_sample.h"
#include "core/imu_sample.h"
#include "estimator/ins/initialization_options.h"

namespace winta::est {

// White-noise densities of the IMU the detector compares the data with (the filter's own).
struct ImuWhiteNoise {
  double gyro_arw_rad_sqrt_s = 0.0;    // angle random walk [rad/sqrt(s)]
  double accel_vrw_mps_sqrt_s = 0.0;   // velocity random walk [m/s/sqrt(s)]
};

struct StaticStart {
  bool found = false;          // at least min_static_s of confirmed static data at the beginning
  double t_begin_s = 0.0;      // start of the first IMU interval [s]
  double t_end_s = 0.0;        // end of the static interval (motion onset) [s]
  Eigen::Vector3d mean_f_b_mps2 = Eigen::Vector3d::Zero();        // mean specific force
  Eigen::Vector3d mean_omega_b_rad_s = Eigen::Vector3d::Zero();   // mean angular rate
  int num_samples = 0;
  // what ended it: "imu" (the IMU statistics), "gnss" (the antenna moved while the IMU saw
  // nothing, e.g. a constant acceleration from the first sample), "gnss_unconfirmed" (the first
  // two GNSS epochs already disagree: no standstill is confirmed), "gnss_ambiguous" (GNSS too
  // coarse to rule out an acceleration that looks like a tilt: no standstill) or "end_of_data"
  std::string end_reason;
  bool gnss_checked = false;   // at least one GNSS epoch fell inside the IMU's static span
};

StaticStart detect_static_start(const std::vector<ImuSample>& imu, const std::vector<GnssSample>& gnss,
                                const InitOptions& options, const ImuWhiteNoise& noise);

// First sample index in [from, to] at which the IMU leaves the static model (mean specific
// force f_ref, mean rate w_ref, per-sample noise sigma_f / sigma_w): the sample deviates by more
// than options.static_onset_sigma sigmas and so does the mean of it and the next 9 samples
// (scaled by sqrt(n)), so that one noisy sample is not an onset. Returns `to` + 1 if none.
std::size_t refine_motion_onset(const std::vector<ImuSample>& imu, std::size_t from, std::size_t to,
                                const Eigen::Vector3d& f_ref, const Eigen::Vector3d& w_ref, double sigma_f,
                                double sigma_w, const InitOptions& options);

}  // namespace winta::est

#pragma once
// Start of the LIO: levels the local frame l from the mean specific force of a quiet IMU window
// (roll, pitch) and takes the gyro bias from its mean rate. Yaw is 0 by definition of l.
// A window is quiet while no sample's rate exceeds init_gyro_motion_rad_s and no sample's specific
// force differs from the window mean by more than init_accel_motion_mps2 (per vector: a
// horizontal acceleration barely changes |f|), and while the mean specific force of its latest
// init_trend_window_s does not differ from that of its first by more than 4 sigma of the LIO's own
// accelerometer noise model (a slow ramp stays inside the per-sample bound but not inside this
// one). The window completes after init_static_duration_s,
// or - if motion begins earlier - once at least init_min_duration_s of quiet data precede it.
// The IMU cannot tell a standstill from a constant velocity or a constant acceleration. A quiet
// window of the full init_static_duration_s at the very start of the data is taken for a
// standstill (as FAST-LIO does); a shorter one, or one found after motion was seen, is not (a
// start that accelerates from the first sample ends the window within a fraction of a second),
// and the LIO starts from it with wide velocity and gravity priors (lidar_inertial_odometry.cpp,
// math.md "LIO gravity").
#include <Eigen/Core>
#include <deque>
#include <optional>

#include "core/imu_sample.h"
#include "estimator/lio/lio_options.h"

namespace winta::est {

struct StaticInitResult {
  double t_s = 0.0;                                       // end of the static window (state time)
  Eigen::Matrix3d R_l_b = Eigen::Matrix3d::Identity();    // levelled attitude, yaw 0
  Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();
  double gravity_mps2 = 9.81;                             // |mean specific force|
  double duration_s = 0.0;                                // length of the static window used
  bool standstill_assumed = true;                         // a full quiet window with no motion before it
};

// Roll/pitch of R_l_b from a static specific force in FRD (which reads about (0, 0, -g)).
Eigen::Matrix3d level_rotation_from_specific_force(const Eigen::Vector3d& f_b_mps2);

class StaticInitializer {
 public:
  explicit StaticInitializer(const LioOptions& options) : opt_(options) {}
  // Feeds one sample; returns the result once the static window is complete.
  std::optional<StaticInitResult> add(const ImuSample& s);

 private:
  std::optional<StaticInitResult> finish() const;
  void restart();
  bool trend_moves(const ImuSample& s);

  LioOptions opt_;
  double t_first_s_ = 0.0;
  double t_last_s_ = 0.0;
  double duration_s_ = 0.0;
  Eigen::Vector3d sum_dtheta_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_dvel_ = Eigen::Vector3d::Zero();
  int count_ = 0;
  bool motion_seen_ = false;
  // trend test: the first init_trend_window_s of the window, and its latest as a sliding sum
  Eigen::Vector3d head_dvel_ = Eigen::Vector3d::Zero();
  double head_s_ = 0.0;
  std::deque<ImuSample> tail_;
  Eigen::Vector3d tail_dvel_ = Eigen::Vector3d::Zero();
  double tail_s_ = 0.0;
  double seen_s_ = 0.0;
};

}  // namespace winta::est

#pragma once
// winta's LiDAR-inertial odometry: FAST-LIO2 / Faster-LIO style iterated error-state KF with
// IMU-driven deskew, voxel downsampling and scan-to-map point-to-plane registration against a
// hashed voxel map of bounded radius. Fed only what a real LIO gets: scans with per-point
// times, raw IMU increments and the calibrated mounting.
//
// Local frame l: levelled from the accelerometers over the start window, z down, yaw 0 and origin
// at the start body pose; the map lives in it. Gravity in l is estimated (lio_state.h), and the
// output is expressed in l' = C l, re-levelled by that estimate (gravity_levelling.h): WinTA-GIL's
// registration (Eq. (8)) estimates only yaw and translation between l' and n, so l' must be level
// even when the start window was an acceleration. Stock FAST-LIO2 maps in the first IMU frame
// instead, which is not levelled.
#include <deque>
#include <optional>
#include <vector>

#include "core/imu_sample.h"
#include "core/lidar_scan.h"
#include "core/mounting.h"
#include "core/odometry_sample.h"
#include "estimator/lio/imu_propagator.h"
#include "estimator/lio/iterated_update.h"
#include "estimator/lio/lio_options.h"
#include "estimator/lio/lio_state.h"
#include "estimator/lio/lio_timings.h"
#include "estimator/lio/scan_deskew.h"
#include "estimator/lio/static_initializer.h"
#include "estimator/lio/voxel_downsample.h"
#include "estimator/lio/voxel_hash_map.h"

namespace winta::est {

class LidarInertialOdometry {
 public:
  // Throws std::runtime_error listing every invalid option.
  LidarInertialOdometry(const LioOptions& options, const Mounting& mounting);

  // IMU samples in time order; all samples up to a scan's end must arrive before add_scan.
  void add_imu(const ImuSample& s);
  // Processes one sweep; nullopt until the start window is complete (or for a scan
  // that ends before the current state time).
  std::optional<OdometrySample> add_scan(const LidarScan& scan);

  const LioTimings& timings() const { return timings_; }
  bool initialized() const { return initialized_; }
  const LioState& state() const { return x_; }
  const UpdateReport& last_update() const { return last_update_; }
  const VoxelHashMap& map() const { return map_; }
  // The start was taken for a standstill and the first registrations refuted it (check_standstill).
  bool standstill_refuted() const { return standstill_refuted_; }
  // After a start in motion: the registrations do not yet agree with the prediction (lio_options.h).
  bool settling() const { return settling_; }

 private:
  void initialize(const StaticInitResult& r);
  OdometrySample make_output(const UpdateReport& rep) const;
  void set_motion_priors(double sigma_vel_mps, double sigma_gravity_horizontal_mps2);
  void advance_standstill_hypothesis(const LioState& before, const LioState& predicted);
  bool check_standstill();  // true when the registration just made refutes an assumed standstill
  void update_settling(const LioState& prior);
  const std::vector<Eigen::Vector3f>& deskew_and_downsample(const LidarScan& scan, const NodeEndState& end);
  UpdateReport register_scan(const LidarScan& scan, const LioState& prior);

  LioOptions opt_;
  Mounting mounting_;
  StaticInitializer init_;
  bool initialized_ = false;
  LioState x_;
  std::deque<ImuSample> imu_;
  ImuSample last_imu_used_;
  double t_last_imu_s_ = -1e300;
  std::vector<ImuPoseNode> nodes_;
  VoxelHashMap map_;
  VoxelDownsampler downsampler_;
  std::vector<Eigen::Vector3f> points_b_;  // downsampled scan (body frame), reused between scans
  std::vector<Eigen::Vector3f> thinned_;   // points_b_ thinned for the update, reused between scans
  Eigen::Vector3d p_last_prune_l_m_ = Eigen::Vector3d::Zero();
  UpdateReport last_update_;
  LioTimings timings_;
  int standstill_checks_left_ = 0;
  bool standstill_refuted_ = false;
  Eigen::Vector3d p_last_position_fix_l_m_ = Eigen::Vector3d::Zero();
  double t_last_position_fix_s_ = 0.0;  // last scan whose pose a registration fixed (or the map seed)
  // the standstill hypothesis: where the IMU alone puts the vehicle if it was at rest at the start
  Eigen::Vector3d hypothesis_p_l_m_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d hypothesis_v_l_mps_ = Eigen::Vector3d::Zero();
  double hypothesis_t0_s_ = 0.0;
  bool settling_ = false;
  int settled_scans_ = 0;        // consecutive consistent registrations while settling
};

}  // namespace winta::est

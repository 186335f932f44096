#pragma once
// One output of a LiDAR-inertial odometry, in its own local frame l (gravity-aligned, z down,
// yaw = 0 and origin at the start pose). Produced by winta's LIO or read from a TUM file on replay.
#include <algorithm>
#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace winta {

struct OdometrySample {
  double t_s = 0.0;
  Eigen::Vector3d p_l_m = Eigen::Vector3d::Zero();             // body (IMU) position in l
  Eigen::Quaterniond q_l_b = Eigen::Quaterniond::Identity();   // body attitude, b -> l
  Eigen::Vector3d v_l_mps = Eigen::Vector3d::Zero();           // body velocity in l
  // Pose covariance, order [rotation (rad, small angle in l), position (m, in l)]. Eq. (11) uses
  // the trace of its position block.
  // This covariance is LOCAL: the LIO's filter treats its map as truth, so it does not grow with the
  // drift of the pose over distance (lio_only adds that itself: estimator/methods/lio_drift_model.h).
  Eigen::Matrix<double, 6, 6> cov_pose = Eigen::Matrix<double, 6, 6>::Identity() * 1e-4;
  // Velocity covariance in l [m^2/s^2] (the LIO filter's P block of v_l); grows in directions the
  // scans do not constrain. All zeros = not reported (e.g. a replayed TUM trajectory).
  Eigen::Matrix3d cov_vel_l = Eigen::Matrix3d::Zero();
  double degeneracy_min_eig = 0.0;  // smallest eigenvalue of the point-to-plane information (translation part)
  bool degenerate = false;          // the registration was ill-conditioned for this scan
  // After a start in motion (no standstill, or one the scans refuted) the odometry's first outputs
  // carry the transient of a guessed velocity; `settling` holds until its registrations have agreed
  // with its own prediction for a while (LioOptions::settle_scans). Replayed trajectories: false.
  bool settling = false;
};

// Index of the first output after the last `settling` one: 0 when none is flagged (or there are
// none), nullopt when the odometry is still settling at its last output.
inline std::optional<std::size_t> first_settled_index(const std::vector<OdometrySample>& lio) {
  const auto last = std::find_if(lio.rbegin(), lio.rend(), [](const OdometrySample& s) { return s.settling; });
  if (last == lio.rend()) return 0;
  if (last == lio.rbegin()) return std::nullopt;
  return static_cast<std::size_t>(lio.rend() - last);
}

}  // namespace winta

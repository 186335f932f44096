#pragma once
// The estimate's poses paired with the truth at the same instants: the common input of the
// aligned (evo-style) trajectory metrics. evo pairs two trajectories by nearest timestamps
// (sync.associate_trajectories, 10 ms); here the truth, recorded at every physics step, is
// interpolated at each estimate time instead, as compute_errors (error_series.h) does.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/trajectory.h"
#include "core/truth.h"

namespace winta::eval {

struct MatchedPose {
  double t_s = 0.0;
  Eigen::Vector3d p_est_n_m = Eigen::Vector3d::Zero();   // estimated IMU position in n (NED) [m]
  Eigen::Vector3d p_true_n_m = Eigen::Vector3d::Zero();  // true IMU position in n [m]
  Eigen::Quaterniond q_est_n_b = Eigen::Quaterniond::Identity();   // estimated attitude b -> n
  Eigen::Quaterniond q_true_n_b = Eigen::Quaterniond::Identity();  // true attitude b -> n
  bool has_attitude = false;  // false: q_est_n_b is meaningless (position-only method)
};

// One MatchedPose per finite estimate sample inside the truth span (+- tolerance_s); truth is
// interpolated at the estimate's time, never extrapolated. Non-finite samples are left out (the
// run is flagged failed by evaluate_errors; the remaining poses still describe the trajectory).
std::vector<MatchedPose> match_poses(const Trajectory& est, const TruthTrajectory& truth,
                                     double tolerance_s = 1e-6);

// Positions of the matched poses as 3xN matrices (columns in time order), for the alignment.
Eigen::Matrix3Xd estimated_positions(const std::vector<MatchedPose>& poses);
Eigen::Matrix3Xd true_positions(const std::vector<MatchedPose>& poses);

// true when every pose carries an attitude (and there is at least one pose).
bool all_have_attitude(const std::vector<MatchedPose>& poses);

// Indices of the poses taken every step_s [s]: 0, then each first pose at least step_s after the
// previously taken one (1e-9 s slack, so that a uniform grid k * h yields every step_s / h-th pose
// despite rounding). On a uniform grid this is evo's frame delta (filter_pairs_by_index) and the
// KITTI devkit's step_size.
std::vector<std::size_t> indices_every(const std::vector<MatchedPose>& poses, double step_s);

}  // namespace winta::eval

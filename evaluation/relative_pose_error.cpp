#include "evaluation/relative_pose_error.h"

#include <Eigen/Geometry>
#include <cmath>

#include "core/rotation.h"

namespace winta::eval {
namespace {

std::vector<PosePairIndices> neighbours(const std::vector<std::size_t>& ids) {
  std::vector<PosePairIndices> pairs;
  for (std::size_t k = 1; k < ids.size(); ++k) pairs.emplace_back(ids[k - 1], ids[k]);
  return pairs;
}

// evo filter_pairs_by_path (consecutive pairs): the path restarts at each taken pose.
std::vector<std::size_t> indices_every_path(const std::vector<MatchedPose>& poses, double delta_m) {
  std::vector<std::size_t> ids;
  double path_m = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    path_m += (poses[i].p_est_n_m - poses[i - 1].p_est_n_m).norm();
    if (path_m >= delta_m) {
      ids.push_back(i);
      path_m = 0.0;
    }
  }
  return ids;
}

// Rotation angle in [0, pi] from a unit quaternion; atan2 keeps precision for small angles
// where evo's arccos((tr R - 1) / 2) loses it (same value otherwise).
double rotation_angle_rad(const Eigen::Quaterniond& q) {
  return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

}  // namespace

std::vector<PosePairIndices> rpe_pairs(const std::vector<MatchedPose>& poses, const RpeDelta& delta) {
  if (!(delta.value > 0.0) || poses.size() < 2) return {};
  if (delta.unit == DeltaUnit::Seconds) return neighbours(indices_every(poses, delta.value));
  return neighbours(indices_every_path(poses, delta.value));
}

PairError pose_pair_error(const MatchedPose& i, const MatchedPose& j) {
  // Q_i^-1 Q_j and P_i^-1 P_j: rotation q_i^-1 q_j, translation R_i^T (p_j - p_i)
  const Eigen::Quaterniond dq_true = i.q_true_n_b.conjugate() * j.q_true_n_b;
  const Eigen::Quaterniond dq_est = i.q_est_n_b.conjugate() * j.q_est_n_b;
  const Eigen::Vector3d dp_true_m = i.q_true_n_b.conjugate() * (j.p_true_n_m - i.p_true_n_m);
  const Eigen::Vector3d dp_est_m = i.q_est_n_b.conjugate() * (j.p_est_n_m - i.p_est_n_m);
  // E = (dq_true, dp_true)^-1 (dq_est, dp_est): R(E) = dq_true^-1 dq_est,
  // t(E) = dq_true^-1 (dp_est - dp_true), whose norm is |dp_est - dp_true|
  PairError e;
  e.translation_m = (dp_est_m - dp_true_m).norm();
  e.rotation_rad = rotation_angle_rad((dq_true.conjugate() * dq_est).normalized());
  return e;
}

RelativePoseError relative_pose_error(const std::vector<MatchedPose>& poses, const RpeDelta& delta) {
  std::vector<double> trans_m, rot_deg;
  if (all_have_attitude(poses)) {
    for (const auto& [i, j] : rpe_pairs(poses, delta)) {
      const PairError e = pose_pair_error(poses[i], poses[j]);
      trans_m.push_back(e.translation_m);
      rot_deg.push_back(e.rotation_rad * kRadToDeg);
    }
  }
  return {error_statistics(std::move(trans_m)), error_statistics(std::move(rot_deg))};
}

}  // namespace winta::eval

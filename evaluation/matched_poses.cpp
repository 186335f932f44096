#include "evaluation/matched_poses.h"

#include <algorithm>
#include <cmath>

namespace winta::eval {

std::vector<MatchedPose> match_poses(const Trajectory& est, const TruthTrajectory& truth,
                                     double tolerance_s) {
  std::vector<MatchedPose> out;
  if (truth.empty()) return out;
  out.reserve(est.samples.size());
  for (const PoseSample& s : est.samples) {
    if (!std::isfinite(s.t_s) || !s.p_n_m.allFinite()) continue;
    if (s.has_attitude && !s.q_n_b.coeffs().allFinite()) continue;
    if (s.t_s < truth.t_begin() - tolerance_s || s.t_s > truth.t_end() + tolerance_s) continue;
    const TruthSample gt = truth.interpolate(s.t_s);
    MatchedPose m;
    m.t_s = s.t_s;
    m.p_est_n_m = s.p_n_m;
    m.p_true_n_m = gt.p_n_m;
    m.has_attitude = s.has_attitude;
    if (s.has_attitude) m.q_est_n_b = s.q_n_b.normalized();
    m.q_true_n_b = gt.q_n_b.normalized();
    out.push_back(m);
  }
  return out;
}

Eigen::Matrix3Xd estimated_positions(const std::vector<MatchedPose>& poses) {
  Eigen::Matrix3Xd p(3, static_cast<Eigen::Index>(poses.size()));
  for (std::size_t i = 0; i < poses.size(); ++i) p.col(static_cast<Eigen::Index>(i)) = poses[i].p_est_n_m;
  return p;
}

Eigen::Matrix3Xd true_positions(const std::vector<MatchedPose>& poses) {
  Eigen::Matrix3Xd p(3, static_cast<Eigen::Index>(poses.size()));
  for (std::size_t i = 0; i < poses.size(); ++i) p.col(static_cast<Eigen::Index>(i)) = poses[i].p_true_n_m;
  return p;
}

bool all_have_attitude(const std::vector<MatchedPose>& poses) {
  return !poses.empty() &&
         std::all_of(poses.begin(), poses.end(), [](const MatchedPose& m) { return m.has_attitude; });
}

std::vector<std::size_t> indices_every(const std::vector<MatchedPose>& poses, double step_s) {
  constexpr double kSlackS = 1e-9;
  std::vector<std::size_t> ids;
  if (poses.empty() || !(step_s > 0.0)) return ids;
  ids.push_back(0);
  for (std::size_t i = 1; i < poses.size(); ++i) {
    if (poses[i].t_s - poses[ids.back()].t_s >= step_s - kSlackS) ids.push_back(i);
  }
  return ids;
}

}  // namespace winta::eval

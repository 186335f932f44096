#pragma once
// Matched trajectories with planted errors for the aligned / relative metric tests: a truth that
// spreads in all three axes and turns in all three angles (so every alignment is determined), and
// estimates made from it by a known transform.
#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <vector>

#include "core/rotation.h"
#include "evaluation/matched_poses.h"

namespace winta::eval::fixtures {

// 60 s at 10 Hz: a loop of ~40 x 30 m with 1 m of height change, yaw turning, roll/pitch rocking.
inline std::vector<MatchedPose> wiggly_truth(int n = 601, double dt_s = 0.1) {
  std::vector<MatchedPose> poses;
  for (int k = 0; k < n; ++k) {
    MatchedPose m;
    m.t_s = k * dt_s;
    const double t = m.t_s;
    m.p_true_n_m = Eigen::Vector3d(20.0 * std::sin(0.1 * t), 15.0 * std::sin(0.07 * t + 1.0), 0.5 * std::sin(0.3 * t));
    m.q_true_n_b = quat_from_euler(0.05 * std::sin(t), 0.03 * std::cos(0.5 * t), 0.1 * t);
    m.p_est_n_m = m.p_true_n_m;
    m.q_est_n_b = m.q_true_n_b;
    m.has_attitude = true;
    poses.push_back(m);
  }
  return poses;
}

// Estimate = s R p_true + t (positions only; the attitude stays the truth's).
inline std::vector<MatchedPose> planted(std::vector<MatchedPose> poses, double s, const Eigen::Matrix3d& R,
                                        const Eigen::Vector3d& t_m) {
  for (MatchedPose& m : poses) m.p_est_n_m = s * R * m.p_true_n_m + t_m;
  return poses;
}

inline Eigen::Matrix3d rot(double roll_rad, double pitch_rad, double yaw_rad) {
  return quat_from_euler(roll_rad, pitch_rad, yaw_rad).toRotationMatrix();
}

}  // namespace winta::eval::fixtures

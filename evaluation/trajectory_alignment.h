#pragma once
// Least-squares alignment of an estimated trajectory's positions to the true ones, the step evo
// takes before an aligned APE (`evo_ape --align [--correct_scale]`): find the transform that
// minimises sum_i |p_true_i - (s R p_est_i + t)|^2 over
//   SE3         R in SO(3), t, s = 1            (Umeyama 1991 without scale)
//   Sim3        R in SO(3), t, s > 0            (Umeyama 1991, eqs. 40-42)
//   PositionYaw R = rotation about the vertical (NED down) axis only, t, s = 1: the 4-DoF
//               alignment of VIO/LIO with gravity known (rpg_trajectory_evaluation "posyaw";
//               evo has no such mode)
//   None        identity.
// Positions only: as in evo, the attitudes take no part in the fit.
#include <Eigen/Core>

namespace winta::eval {

enum class Alignment { None, SE3, Sim3, PositionYaw };

// p_aligned_n_m = scale * R_n_e * p_est_e_m + t_n_m, where e is the frame the estimate believes
// to be n. `valid` is false when the fit is not determined: fewer than 3 positions; for SE3/Sim3
// a cross-covariance of rank < 2 (standing still or one straight line, where evo refuses too);
// for PositionYaw no horizontal spread of the estimate.
struct AlignmentTransform {
  Eigen::Matrix3d R_n_e = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t_n_m = Eigen::Vector3d::Zero();
  double scale = 1.0;  // evo's "scale correction": 1/s for an estimate s times too large
  bool valid = true;
};

// Columns of the two matrices are the same instants (see matched_poses.h).
AlignmentTransform align_trajectory(const Eigen::Matrix3Xd& p_est_e_m, const Eigen::Matrix3Xd& p_true_n_m,
                                    Alignment alignment);

// The estimate's positions moved by the transform.
Eigen::Matrix3Xd apply_alignment(const AlignmentTransform& T, const Eigen::Matrix3Xd& p_est_e_m);

}  // namespace winta::eval

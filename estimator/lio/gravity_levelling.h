#pragma once
// Re-levelling of the LIO output by the estimated gravity. The filter works in the map frame l,
// which the first scan fixes; if the initialization levelled over an acceleration it did not see,
// l is tilted against true gravity, and the gravity state g_l finds the tilt. The output frame
// l' = C l is the level frame closest to l: C is the minimal rotation taking g_l to (0, 0, |g_l|),
// which leaves the yaw unchanged to first order (estimator/docs/math.md, "LIO gravity").
#include <Eigen/Core>

#include "estimator/lio/lio_state.h"

namespace winta::est {

// Minimal rotation C with C g = |g| z (z down); the identity for g along +z (g must not point up).
Eigen::Matrix3d levelling_rotation(const Eigen::Vector3d& g_l_mps2);

// Output of the filter state in l': attitude, position, velocity, and the Jacobians of
// (dtheta' [left, in l'], dp', dv') with respect to the filter's error state, which give the
// output covariance including the tilt uncertainty of C.
struct LevelledOutput {
  Eigen::Matrix3d R_lp_b = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_lp_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_lp_mps = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 9, kStateDim> J = Eigen::Matrix<double, 9, kStateDim>::Zero();  // rows: rot, pos, vel
};

LevelledOutput levelled_output(const LioState& x);

}  // namespace winta::est

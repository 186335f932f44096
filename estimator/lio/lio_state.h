#pragma once
// State of the LIO's error-state Kalman filter. Nominal state in the local frame l (z down, yaw 0
// and origin at the start body pose, levelled from the accelerometers at the start); the error
// state uses a right (body-frame) rotation perturbation: R = R_hat * Exp(dtheta).
// Gravity in l is a state, as in FAST-LIO2: l is fixed by the map the first scan builds, so an
// initialization over an unseen acceleration (a moving start) leaves l tilted against true
// gravity by about atan(a/g); with gravity estimated the filter stays consistent with its map,
// and the output is re-levelled by the estimate (lidar_inertial_odometry.h, math.md).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace winta::est {

// Offsets of the blocks of the 15-dim error state.
enum LioStateIndex : int {
  kRot = 0,     // dtheta, body frame [rad]
  kPos = 3,     // dp in l [m]
  kVel = 6,     // dv in l [m/s]
  kBg = 9,      // gyro bias [rad/s]
  kBa = 12,     // accel bias [m/s^2]
  kGrav = 15,   // gravity in l [m/s^2], additive (its norm is left free: the vertical position pins it)
  kStateDim = 18,
};

using LioCovariance = Eigen::Matrix<double, kStateDim, kStateDim>;
using LioErrorVector = Eigen::Matrix<double, kStateDim, 1>;

struct LioState {
  double t_s = 0.0;
  Eigen::Matrix3d R_l_b = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_l_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_l_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d bg_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d ba_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d g_l_mps2 = Eigen::Vector3d(0.0, 0.0, 9.81);  // gravity in l (down-positive), estimated
  LioCovariance P = LioCovariance::Identity() * 1e-6;
};

// x (+) dx and x (-) y on the nominal state (covariance untouched).
LioState boxplus(const LioState& x, const LioErrorVector& dx);
LioErrorVector boxminus(const LioState& x, const LioState& y);

}  // namespace winta::est

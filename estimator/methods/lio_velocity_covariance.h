#pragma once
// Covariance of the LIO body velocity v_b = R_l_b^T v_l that the fused methods (baseline,
// winta_gil and its ablations) hand to ErrorStateEkf::update_body_velocity.
//
// The LIO reports the velocity block of its filter P (OdometrySample::cov_vel_l, in l). Rotated
// into the body: C_b = R_l_b^T P_vv R_l_b. Its eigenvalues are floored at sigma_floor^2
// (EstimatorOptions::lio_velocity_sigma_mps), so a direction the scans pin down to mm/s never
// claims more than the floor (the LIO velocity errors are correlated from scan to scan, which a
// white 10 Hz update cannot represent), while a direction that the scans do not constrain keeps
// the IMU-propagated growth of P and is down-weighted by the EKF itself (math.md, "LIO velocity
// covariance"). The attitude error of R_l_b is not added: its yaw part moves R_l_b and v_l together
// (l's yaw is common to both) and cancels in v_b; roll/pitch are held by gravity (~0.01 rad * v).
// A sample without a velocity covariance (all zeros, e.g. a replayed TUM file) gets the floor alone.
#include <Eigen/Core>

#include "core/odometry_sample.h"

namespace winta::est {

Eigen::Matrix3d lio_body_velocity_covariance(const OdometrySample& sample, double sigma_floor_mps);

}  // namespace winta::est

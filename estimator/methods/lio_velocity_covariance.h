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

// `inflation` (>= 1, see correlated_noise_inflation) multiplies the LIO's block before the floor:
// C = V max(inflation * Lambda, floor^2) V^T with C_b = V Lambda V^T.
Eigen::Matrix3d lio_body_velocity_covariance(const OdometrySample& sample, double sigma_floor_mps,
                                             double inflation = 1.0);

// The LIO velocity error is not white at the update rate: consecutive outputs share the map and
// the filter's own smoothing (measured: integrated autocorrelation of 2-45 outputs at 10 Hz, math.md).
// Modelled as first-order Gauss-Markov with correlation time tau, a sequence of updates dt apart
// carries the information of a white sequence whose variance is (1 + rho) / (1 - rho) times larger,
// rho = exp(-dt / tau) (the long-window variance of the mean of an AR(1) sequence). Returns that
// factor; 1 when tau <= 0 (off).
double correlated_noise_inflation(double dt_s, double tau_s);

}  // namespace winta::est

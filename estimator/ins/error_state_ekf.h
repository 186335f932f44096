#pragma once
// Error-state EKF around the strapdown mechanization (KF-GINS class).
// Error state (offsets P_ID.. in ekf_options.h): dp = p_true - p, dv = v_true - v (both n),
// phi with C_n_b,true = Exp(phi) C_n_b (small angle in n), db_g, db_a (, ds_g, ds_a) = true - est
// (, de_G: GNSS position error in n, true - est, with EkfOptions::estimate_gnss_error).
// After every update the error state is fed back into the nominal state and reset to zero.
// Updates use the Joseph form; P is symmetrised and its correlation-normalised eigenvalues are
// floored whenever a Cholesky factorisation fails.
#include <Eigen/Core>
#include <string>

#include "core/geodesy.h"
#include "core/gnss_sample.h"
#include "core/imu_sample.h"
#include "estimator/ins/ekf_options.h"
#include "estimator/ins/strapdown.h"

namespace winta::est {

using EkfMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kStateDimMax, kStateDimMax>;
using EkfVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kStateDimMax, 1>;

// Estimated IMU errors, in the sensor model of ekf_options.h.
struct ImuErrors {
  Eigen::Vector3d gyro_bias_b_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_b_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_scale = Eigen::Vector3d::Zero();   // s_g [-]
  Eigen::Vector3d accel_scale = Eigen::Vector3d::Zero();  // s_a [-]
  Eigen::Matrix<double, 6, 1> accel_misalignment = Eigen::Matrix<double, 6, 1>::Zero();  // m_a [-] (ekf_options.h)
};

// The off-diagonal matrix M_a of m = (m_xy, m_xz, m_yx, m_yz, m_zx, m_zy), and G(f) with M_a f = G(f) m.
Eigen::Matrix3d accel_misalignment_matrix(const Eigen::Matrix<double, 6, 1>& m);
Eigen::Matrix<double, 3, 6> accel_misalignment_jacobian(const Eigen::Vector3d& f);

struct UpdateResult {
  bool applied = false;
  double nis = 0.0;  // normalised innovation squared, y^T S^-1 y
};

class ErrorStateEkf {
 public:
  // P0 must be state_dim x state_dim (see initial_covariance()). Throws on invalid options.
  // gnss_status0: status of the GNSS epoch the position was initialised from (the GNSS-error block
  // of P0 belongs to its error process); None = unknown, the first GNSS update's status is adopted.
  ErrorStateEkf(const LocalNedFrame& frame, const EkfOptions& options, const NavState& x0,
                const ImuErrors& errors0, const EkfMatrix& P0, GnssStatus gnss_status0 = GnssStatus::None);

  // Compensates the raw increments with the estimated IMU errors, integrates them and
  // propagates P with the discretised error model (Phi = I + F dt, trapezoidal Q).
  void propagate(const ImuSample& raw);

  // Antenna position p_G = p + C_n_b l_b (+ e_G with the GNSS-error state); sigma from
  // gnss.sigma_ned_m times sigma_scale. With the GNSS-error state the variance is split into the
  // Gauss-Markov part (its steady-state variance from here on) and the white R, and a change of
  // gnss.status starts a new error process (the block is reset). nis_gate > 0 rejects the epoch
  // (not applied) when its NIS exceeds the gate.
  UpdateResult update_gnss_position(const GnssSample& gnss, const Eigen::Vector3d& p_b_antenna_m,
                                    double sigma_scale = 1.0, double nis_gate = 0.0);
  // Absolute body yaw (ZYX) pseudo-measurement; innovation wrapped to (-pi, pi].
  UpdateResult update_heading(double yaw_meas_rad, double sigma_rad);
  // v_n = 0 with the given per-axis sigma.
  UpdateResult update_zero_velocity(double sigma_mps);
  // Body-frame velocity v_b = C_b_n v_n (e.g. from LIO: v_b = R_l_b^T v_l, independent of the
  // unknown yaw of l in n); cov_b is its 3x3 covariance. nis_gate > 0 rejects it (not applied)
  // when its NIS exceeds the gate.
  UpdateResult update_body_velocity(const Eigen::Vector3d& v_b_mps, const Eigen::Matrix3d& cov_b,
                                    double nis_gate = 0.0);
  // Generic update: innovation y = z - h(x), Jacobian H (m x n), measurement covariance R;
  // skipped (applied = false) when nis_gate > 0 and the NIS exceeds it, or S is not PD.
  UpdateResult update(const Eigen::VectorXd& y, const Eigen::MatrixXd& H, const Eigen::MatrixXd& R,
                      double nis_gate = 0.0);

  const NavState& nav() const { return ins_.state(); }
  const ImuErrors& imu_errors() const { return errors_; }
  // Estimated GNSS position error e_G in n [m] (zero without the GNSS-error state).
  const Eigen::Vector3d& gnss_error_n_m() const { return gnss_error_n_m_; }
  const EkfMatrix& covariance() const { return P_; }
  int dim() const { return static_cast<int>(P_.rows()); }
  const EkfOptions& options() const { return options_; }
  // Empty when healthy; otherwise why the filter is considered failed (NaN, divergence).
  std::string health() const;

 private:
  void feedback(const EkfVector& dx);
  bool has_misalignment() const { return options_.estimate_scale_factors && options_.estimate_accel_misalignment; }
  void condition_covariance();
  void reset_gnss_error(const Eigen::Vector3d& sigma_gm_ned_m);

  EkfOptions options_;
  Strapdown ins_;
  ImuErrors errors_;
  EkfMatrix P_;
  Eigen::Vector3d last_omega_b_rad_s_ = Eigen::Vector3d::Zero();  // compensated rate of the last step
  Eigen::Vector3d last_f_b_mps2_ = Eigen::Vector3d::Zero();       // compensated specific force
  // GNSS-error state (estimate_gnss_error): nominal value, steady-state sigma of its Gauss-Markov
  // process (from the last GNSS epoch's reported sigma) and the status whose process it models
  Eigen::Vector3d gnss_error_n_m_ = Eigen::Vector3d::Zero();         // [m]
  Eigen::Vector3d gnss_error_sigma_n_m_ = Eigen::Vector3d::Zero();   // [m]
  GnssStatus gnss_error_status_ = GnssStatus::None;
};

// Diagonal P0 from the options, the position sigma (per axis) and the yaw sigma. With the
// GNSS-error state, position_sigma_m is taken as the reported sigma of the epoch the position is
// initialised from: dp0 = -(e_GM + e_white), so P(e_G) = f sigma^2 and P(dp, e_G) = -f sigma^2.
EkfMatrix initial_covariance(const EkfOptions& options, const Eigen::Vector3d& position_sigma_m,
                             double yaw_sigma_rad);

// A position initialised from an antenna fix, p = p_G - C l_b, carries the attitude error through
// the lever arm: dp = dp_G + [(C l_b) x] phi. Applies that map T (identity but T(dp, phi) =
// [l_n x]) to every block, P <- T P T^T, so that the antenna position keeps exactly the fix's
// covariance and a later fix at the same place tells the filter nothing about its attitude.
// Call it last, after every other block of P0 is set (it carries their correlations with phi).
void couple_lever_arm_to_position(EkfMatrix& P, const Eigen::Vector3d& lever_n_m);

}  // namespace winta::est

#include "estimator/methods/lio_drift_model.h"

namespace winta::est {

void LioDriftAccumulator::add(const Eigen::Vector3d& p_n_m, bool degenerate) {
  if (!started_) {
    started_ = true;
    p0_ = p_n_m;
    p_last_.setZero();
    return;
  }
  const Eigen::Vector3d a = p_last_;
  const Eigen::Vector3d b = p_n_m - p0_;
  const double du = (b - a).norm() * (degenerate ? m_.degenerate_factor : 1.0);
  // exact integrals over the straight piece p(t) = a + t (b - a), t in [0, 1], du = len dt
  W0_ += du;
  W1_ += du * 0.5 * (a + b);
  W2_ += du * ((a * a.transpose() + b * b.transpose()) / 3.0 + (a * b.transpose() + b * a.transpose()) / 6.0);
  if (degenerate) D_ += b - a;
  p_last_ = b;
}

Eigen::Matrix3d LioDriftAccumulator::position_covariance_m2() const {
  const Eigen::Vector3d ez = Eigen::Vector3d::UnitZ();
  Eigen::Matrix3d cov = W0_ * (m_.pos_h_m2_per_m * (Eigen::Matrix3d::Identity() - ez * ez.transpose()) +
                               m_.pos_v_m2_per_m * ez * ez.transpose());
  if (m_.yaw_rad2_per_m > 0.0 && W0_ > 0.0) {
    Eigen::Matrix3d K;  // [e_D x]
    K << 0, -1, 0, 1, 0, 0, 0, 0, 0;
    const Eigen::Vector3d& p = p_last_;
    Eigen::Matrix3d M = p * p.transpose() * W0_ - p * W1_.transpose() - W1_ * p.transpose() + W2_;
    M = 0.5 * (M + M.transpose());
    cov += m_.yaw_rad2_per_m * K * M * K.transpose();
  }
  const double s = m_.degenerate_scale_sigma;
  cov += s * s * D_.head<2>().squaredNorm() * (Eigen::Matrix3d::Identity() - ez * ez.transpose());
  return cov;
}

}  // namespace winta::est

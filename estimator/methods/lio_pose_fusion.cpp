#include "estimator/methods/lio_pose_fusion.h"

#include <cmath>

#include "core/rotation.h"

namespace winta::est {

void LioPoseFusion::anchor(const NavState& x, const OdometrySample& lio) {
  const double yaw_nl = wrap_pi(yaw_from_quat(x.q_n_b) - yaw_from_quat(lio.q_l_b));
  q_n_l_ = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_nl, Eigen::Vector3d::UnitZ()));
  p_n_anchor_m_ = x.p_n_m;
  p_l_anchor_m_ = lio.p_l_m;
  drift_ = LioDriftAccumulator(o_.drift);
  drift_.add(Eigen::Vector3d::Zero(), false);
  anchored_ = true;
}

UpdateResult LioPoseFusion::update(ErrorStateEkf& ekf, const OdometrySample& lio) {
  if (!anchored_) return {};
  const Eigen::Matrix3d R_n_l = q_n_l_.toRotationMatrix();
  const Eigen::Vector3d p_meas = p_n_anchor_m_ + R_n_l * (lio.p_l_m - p_l_anchor_m_);
  drift_.add(p_meas - p_n_anchor_m_, lio.degenerate);
  Eigen::Matrix3d R = R_n_l * lio.cov_pose.block<3, 3>(3, 3) * R_n_l.transpose() + drift_.position_covariance_m2();
  R += Eigen::Matrix3d::Identity() * o_.position_sigma_floor_m * o_.position_sigma_floor_m;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(3, ekf.dim());
  H.block<3, 3>(0, P_ID) = Eigen::Matrix3d::Identity();
  const UpdateResult up = ekf.update(p_meas - ekf.nav().p_n_m, H, R);
  const double yaw_var = lio.cov_pose(2, 2) + drift_.yaw_variance_rad2() + o_.yaw_sigma_floor_rad * o_.yaw_sigma_floor_rad;
  const UpdateResult uy = ekf.update_heading(yaw_from_quat(q_n_l_ * lio.q_l_b), std::sqrt(yaw_var));
  return {up.applied || uy.applied, up.nis + uy.nis};
}

}  // namespace winta::est

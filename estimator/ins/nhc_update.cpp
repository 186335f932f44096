#include "estimator/ins/nhc_update.h"

#include "core/rotation.h"

namespace winta::est {

UpdateResult update_nhc(ErrorStateEkf& ekf, double sigma_mps) {
  const NavState& x = ekf.nav();
  const Eigen::Matrix3d Ct = x.q_n_b.toRotationMatrix().transpose();
  const Eigen::Vector3d v_b = Ct * x.v_n_mps;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(2, ekf.dim());
  H.block<2, 3>(0, V_ID) = Ct.bottomRows<2>();
  H.block<2, 3>(0, PHI_ID) = (Ct * skew(x.v_n_mps)).bottomRows<2>();
  const Eigen::VectorXd y = -v_b.tail<2>();
  const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(2, 2) * sigma_mps * sigma_mps;
  return ekf.update(y, H, R);
}

}  // namespace winta::est

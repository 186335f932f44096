#include "estimator/lio/gravity_levelling.h"

#include <Eigen/Geometry>

#include "core/rotation.h"

namespace winta::est {

namespace {
// The minimal rotation from u = g/|g| to z as the half-way quaternion q ~ (1 + u.z, u x z), whose
// vector part (u_y, -u_x, 0) is horizontal; with its derivative, for the output Jacobian.
struct HalfWay {
  Eigen::Quaterniond q;
  Eigen::Matrix<double, 4, 3> dq_dg;  // d(w, x, y, z) / dg
};

HalfWay half_way(const Eigen::Vector3d& g) {
  const double gn = g.norm();
  const Eigen::Vector3d u = g / gn;
  const Eigen::Vector4d qt(1.0 + u.z(), u.y(), -u.x(), 0.0);  // unnormalized (w, x, y, z)
  const double n = qt.norm();
  const Eigen::Vector4d q = qt / n;
  Eigen::Matrix<double, 4, 3> dqt_du = Eigen::Matrix<double, 4, 3>::Zero();
  dqt_du(0, 2) = 1.0;
  dqt_du(1, 1) = 1.0;
  dqt_du(2, 0) = -1.0;
  const Eigen::Matrix3d du_dg = (Eigen::Matrix3d::Identity() - u * u.transpose()) / gn;
  const Eigen::Matrix4d normalize = (Eigen::Matrix4d::Identity() - q * q.transpose()) / n;
  return {Eigen::Quaterniond(q(0), q(1), q(2), q(3)), normalize * dqt_du * du_dg};
}
}  // namespace

Eigen::Matrix3d levelling_rotation(const Eigen::Vector3d& g_l_mps2) {
  return half_way(g_l_mps2).q.toRotationMatrix();
}

LevelledOutput levelled_output(const LioState& x) {
  LevelledOutput o;
  const HalfWay hw = half_way(x.g_l_mps2);
  const Eigen::Matrix3d C = hw.q.toRotationMatrix();
  o.R_lp_b = C * x.R_l_b;
  o.p_lp_m = C * x.p_l_m;
  o.v_lp_mps = C * x.v_l_mps;
  // A gravity error dg turns l' by the left angle dphi with Exp(dphi) = C(g + dg) C(g)^T; from
  // dq (x) q* for q = (w, v): dphi = 2 (-v dw + (w I + [v]x) dv). Its z part is second order in the
  // tilt: the minimal rotation keeps the yaw only to first order.
  Eigen::Matrix<double, 3, 4> dphi_dq;
  dphi_dq.col(0) = -2.0 * hw.q.vec();
  dphi_dq.rightCols<3>() = 2.0 * (hw.q.w() * Eigen::Matrix3d::Identity() + skew(hw.q.vec()));
  const Eigen::Matrix3d dphi_dg = dphi_dq * hw.dq_dg;
  o.J.block<3, 3>(0, kRot) = o.R_lp_b;  // body-frame dtheta seen as a left angle in l'
  o.J.block<3, 3>(0, kGrav) = dphi_dg;
  o.J.block<3, 3>(3, kPos) = C;
  o.J.block<3, 3>(3, kGrav) = -skew(o.p_lp_m) * dphi_dg;  // d(Exp(dphi) p') = dphi x p'
  o.J.block<3, 3>(6, kVel) = C;
  o.J.block<3, 3>(6, kGrav) = -skew(o.v_lp_mps) * dphi_dg;
  return o;
}

}  // namespace winta::est

// The LIO's output re-levelling (gravity_levelling.h): C takes the estimated gravity to +z without
// turning the yaw, and the output Jacobian matches a numerical one through boxplus.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rotation.h"
#include "estimator/lio/gravity_levelling.h"
#include "estimator/lio/imu_propagator.h"
#include "support/numerical_jacobian.h"

namespace winta::est {
namespace {

LioState tilted_state() {
  LioState x;
  x.R_l_b = quat_from_euler(0.02, -0.05, 1.1).toRotationMatrix();
  x.p_l_m = Eigen::Vector3d(12.0, -7.0, 0.4);
  x.v_l_mps = Eigen::Vector3d(3.0, 1.5, -0.1);
  // planted tilt of l: 6 deg about x, -3 deg about y
  x.g_l_mps2 = (Eigen::AngleAxisd(0.1047, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(-0.0524, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix()
                   .transpose() *
               Eigen::Vector3d(0, 0, 9.81);
  return x;
}

TEST(GravityLevelling, TakesGravityToDownWithoutTurningTheYaw) {
  const LioState x = tilted_state();
  const Eigen::Matrix3d C = levelling_rotation(x.g_l_mps2);
  EXPECT_LT((C * x.g_l_mps2 - Eigen::Vector3d(0, 0, x.g_l_mps2.norm())).norm(), 1e-12);
  EXPECT_LT((C * C.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  // minimal rotation: its axis is horizontal in l', so a vector's heading moves only at second order
  const Eigen::AngleAxisd aa(C);
  EXPECT_LT(std::abs(aa.axis().z()), 1e-12);
  EXPECT_LT((levelling_rotation(Eigen::Vector3d(0, 0, 9.8)) - Eigen::Matrix3d::Identity()).norm(), 1e-15);
}

TEST(GravityLevelling, OutputJacobianMatchesNumerical) {
  const LioState x = tilted_state();
  const LevelledOutput o0 = levelled_output(x);
  auto f = [&](const Eigen::VectorXd& dx) {
    const LevelledOutput o = levelled_output(boxplus(x, LioErrorVector(dx)));
    Eigen::VectorXd y(9);
    y.segment<3>(0) = so3_log(Eigen::Quaterniond(o.R_lp_b * o0.R_lp_b.transpose()));  // left angle in l'
    y.segment<3>(3) = o.p_lp_m;
    y.segment<3>(6) = o.v_lp_mps;
    return y;
  };
  const Eigen::MatrixXd J_num = test::numerical_jacobian(f, Eigen::VectorXd::Zero(kStateDim));
  EXPECT_LT((J_num - o0.J).cwiseAbs().maxCoeff(), 1e-6) << "numerical\n" << J_num << "\nanalytic\n" << o0.J;
}

}  // namespace
}  // namespace winta::est

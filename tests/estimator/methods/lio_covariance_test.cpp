// Closed forms of the two LIO covariances the methods use: the body-velocity covariance of the
// fused LIO update (the LIO's P block of v_l rotated to b, eigenvalues floored, correlation
// inflation), and the lio_only drift model (random walk in distance) on planted paths.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "estimator/methods/lio_drift_model.h"
#include "estimator/methods/lio_velocity_covariance.h"

namespace winta::est {
namespace {

Eigen::Matrix3d rot(double yaw, double pitch, double roll) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

TEST(LioVelocityCovariance, IsTheLioBlockRotatedToBodyWithEigenvaluesFloored) {
  // planted body-frame covariance: eigenvectors V (a rotation), eigenvalues 0.3^2, 0.01^2, 0.2^2
  const Eigen::Matrix3d V = rot(0.7, -0.2, 0.4);
  const Eigen::Vector3d lam(0.09, 1e-4, 0.04);
  const Eigen::Matrix3d P_b = V * lam.asDiagonal() * V.transpose();
  const Eigen::Matrix3d R_l_b = rot(2.1, 0.05, -0.03);
  OdometrySample s;
  s.q_l_b = Eigen::Quaterniond(R_l_b);
  s.cov_vel_l = R_l_b * P_b * R_l_b.transpose();  // what the LIO reports, in l
  const double floor = 0.05;
  const Eigen::Matrix3d expect = V * Eigen::Vector3d(0.09, floor * floor, 0.04).asDiagonal() * V.transpose();
  const Eigen::Matrix3d got = lio_body_velocity_covariance(s, floor);
  EXPECT_LT((got - expect).norm(), 1e-12) << got;
  // the correlation inflation multiplies the LIO's eigenvalues before the floor: 4 * 1e-4 < 0.05^2 stays floored
  const Eigen::Matrix3d expect4 = V * Eigen::Vector3d(0.36, floor * floor, 0.16).asDiagonal() * V.transpose();
  EXPECT_LT((lio_body_velocity_covariance(s, floor, 4.0) - expect4).norm(), 1e-12);
  const Eigen::Matrix3d expect40 = V * Eigen::Vector3d(3.6, 4e-3, 1.6).asDiagonal() * V.transpose();
  EXPECT_LT((lio_body_velocity_covariance(s, floor, 40.0) - expect40).norm(), 1e-12);
  // a floor below every eigenvalue leaves the rotated block unchanged
  EXPECT_LT((lio_body_velocity_covariance(s, 0.005) - P_b).norm(), 1e-12);
  // no reported covariance (a replayed TUM file): the floor alone
  OdometrySample none;
  none.q_l_b = s.q_l_b;
  EXPECT_LT((lio_body_velocity_covariance(none, floor) - Eigen::Matrix3d::Identity() * floor * floor).norm(), 1e-15);
}

TEST(LioVelocityCovariance, CorrelationInflationIsTheAr1LongWindowFactor) {
  const double dt = 0.1, tau = 1.0;
  const double rho = std::exp(-dt / tau);
  EXPECT_DOUBLE_EQ(correlated_noise_inflation(dt, tau), (1.0 + rho) / (1.0 - rho));
  EXPECT_NEAR(correlated_noise_inflation(dt, tau), 20.01666, 1e-4);  // 1.904837 / 0.095163
  // dt << tau: ~ 2 tau / dt (the number of updates per correlation time, doubled)
  EXPECT_NEAR(correlated_noise_inflation(1e-3, 1.0) / 2000.0, 1.0, 1e-6);
  // dt >> tau: independent updates, no inflation; tau = 0 is off
  EXPECT_NEAR(correlated_noise_inflation(10.0, 0.1), 1.0, 1e-12);
  EXPECT_EQ(correlated_noise_inflation(0.1, 0.0), 1.0);
  // Monte-Carlo: the variance of the mean of n AR(1) samples -> factor * sigma^2 / n
  // (checked in closed form: sum over lags of rho^|k|)
  const int n = 20000;
  double s = 0.0;
  for (int k = -(n - 1); k <= n - 1; ++k) s += (n - std::abs(k)) * std::pow(rho, std::abs(k));
  EXPECT_NEAR(s / n / correlated_noise_inflation(dt, tau), 1.0, 2e-3);
}

LioDriftModel model() {
  LioDriftModel m;
  m.yaw_rad2_per_m = 4e-8;
  m.pos_h_m2_per_m = 3e-6;
  m.pos_v_m2_per_m = 2e-5;
  m.degenerate_factor = 10.0;
  return m;
}

TEST(LioDriftModel, StraightDriveMatchesTheClosedForm) {
  const LioDriftModel m = model();
  LioDriftAccumulator acc(m);
  const Eigen::Vector3d p0(100.0, -50.0, 2.0);
  const double d = 250.0;
  for (int k = 0; k <= 500; ++k) acc.add(p0 + Eigen::Vector3d(d * k / 500.0, 0.0, 0.0), false);  // north
  // along-track q_h d; cross-track q_h d + q_psi d^3 / 3 (yaw walk through the lever); down q_v d
  const Eigen::Matrix3d expect =
      Eigen::Vector3d(m.pos_h_m2_per_m * d, m.pos_h_m2_per_m * d + m.yaw_rad2_per_m * d * d * d / 3.0,
                      m.pos_v_m2_per_m * d)
          .asDiagonal();
  EXPECT_LT((acc.position_covariance_m2() - expect).norm(), 1e-9 * expect.norm()) << acc.position_covariance_m2();
  EXPECT_NEAR(acc.yaw_variance_rad2(), m.yaw_rad2_per_m * d, 1e-15);
  EXPECT_NEAR(acc.effective_distance_m(), d, 1e-9);
}

// The distortion of a degenerate LIO: a constant linear map B (entries iid N(0, sigma_b^2)) on the
// displacement covered in degenerate scans gives e_h = B D, D their summed horizontal displacement:
// sigma_b^2 |D|^2 per horizontal axis on a straight degenerate leg, and nothing on a closed
// degenerate loop (D = 0: a linearly distorted closed loop still closes).
TEST(LioDriftModel, DegenerateDistortionFollowsTheDegenerateDisplacement) {
  LioDriftModel m;  // only the distortion term
  m.degenerate_scale_sigma = 0.2;
  LioDriftAccumulator straight(m);
  straight.add(Eigen::Vector3d::Zero(), false);
  straight.add(Eigen::Vector3d(30.0, 0.0, 0.0), false);  // 30 m good, then 50 m degenerate, north
  straight.add(Eigen::Vector3d(80.0, 0.0, 0.0), true);
  Eigen::Matrix3d expect = Eigen::Matrix3d::Zero();
  expect(0, 0) = expect(1, 1) = 0.2 * 0.2 * 50.0 * 50.0;
  EXPECT_LT((straight.position_covariance_m2() - expect).norm(), 1e-9) << straight.position_covariance_m2();
  LioDriftAccumulator loop(m);
  loop.add(Eigen::Vector3d::Zero(), false);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(40, 0, 0), Eigen::Vector3d(40, 40, 0), Eigen::Vector3d(0, 40, 0),
                                   Eigen::Vector3d(0, 0, 0)})
    loop.add(p, true);
  EXPECT_LT(loop.position_covariance_m2().norm(), 1e-9);
}

TEST(LioDriftModel, LShapedPathAndDegenerateDistance) {
  // 100 m east, then 60 m north; the north leg is flagged degenerate (counts kappa times)
  const LioDriftModel m = model();
  LioDriftAccumulator acc(m);
  acc.add(Eigen::Vector3d::Zero(), false);
  acc.add(Eigen::Vector3d(0, 100, 0), false);
  acc.add(Eigen::Vector3d(60, 100, 0), true);
  const double a = 100.0, b = 60.0, k = m.degenerate_factor;
  const double W0 = a + k * b;
  EXPECT_NEAR(acc.effective_distance_m(), W0, 1e-12);
  EXPECT_NEAR(acc.yaw_variance_rad2(), m.yaw_rad2_per_m * W0, 1e-15);
  // end point P = (b, a). Leg 1 u = (0, s): P - p = (b, a - s); leg 2 u = (t, a): P - p = (b - t, 0).
  // M = Int (P - p)(P - p)^T du: leg 1: [[b^2 a, b a^2/2], [b a^2/2, a^3/3]], leg 2 (weight k): [[k b^3/3, 0], [0, 0]].
  Eigen::Matrix2d M;
  M << b * b * a + k * b * b * b / 3.0, b * a * a / 2.0, b * a * a / 2.0, a * a * a / 3.0;
  Eigen::Matrix2d K;  // e_D x (x, y) = (-y, x)
  K << 0, -1, 1, 0;
  Eigen::Matrix3d expect = Eigen::Matrix3d::Zero();
  expect.topLeftCorner<2, 2>() = m.pos_h_m2_per_m * W0 * Eigen::Matrix2d::Identity() + m.yaw_rad2_per_m * K * M * K.transpose();
  expect(2, 2) = m.pos_v_m2_per_m * W0;
  EXPECT_LT((acc.position_covariance_m2() - expect).norm(), 1e-9 * expect.norm()) << acc.position_covariance_m2();
}

}  // namespace
}  // namespace winta::est

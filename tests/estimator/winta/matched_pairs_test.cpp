// Matched pairs (Eq. 6-8, 9-11) and the sensor buffers.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rotation.h"
#include "estimator/winta/matched_pairs.h"
#include "support/synthetic_drive.h"

namespace winta::est {
namespace {

TEST(ImuBuffer, RotationProratesPartialIncrementsAndInverts) {
  ImuBuffer b;
  const double w = 0.3;  // rad/s about down
  for (int k = 1; k <= 100; ++k) {
    ImuSample s;
    s.t_s = 0.01 * k;
    s.dt_s = 0.01;
    s.dtheta_b_rad = Eigen::Vector3d(0, 0, w * 0.01);
    b.add(s);
  }
  double covered = 0.0;
  const Eigen::Quaterniond q = b.rotation(0.123, 0.4567, Eigen::Vector3d::Zero(), &covered);
  EXPECT_NEAR(covered, 0.4567 - 0.123, 1e-12);
  EXPECT_NEAR(so3_log(q).z(), w * (0.4567 - 0.123), 1e-12);
  const Eigen::Quaterniond qb = b.rotation(0.4567, 0.123, Eigen::Vector3d::Zero());
  EXPECT_NEAR(so3_log(qb).z(), -w * (0.4567 - 0.123), 1e-12);
  // a bias equal to the rate cancels it (Eq. 6: omega - b_g)
  const Eigen::Quaterniond q0 = b.rotation(0.2, 0.8, Eigen::Vector3d(0, 0, w));
  EXPECT_NEAR(so3_log(q0).norm(), 0.0, 1e-12);
}

TEST(LioBuffer, NearestPicksClosestAndSkipsDegenerate) {
  LioBuffer b;
  for (int k = 0; k < 10; ++k) {
    OdometrySample s;
    s.t_s = 0.1 * k;
    s.degenerate = (k == 5);
    b.add(s);
  }
  EXPECT_NEAR(b.nearest(0.32, false)->t_s, 0.3, 1e-12);
  EXPECT_NEAR(b.nearest(0.37, false)->t_s, 0.4, 1e-12);
  EXPECT_NEAR(b.nearest(0.51, false)->t_s, 0.5, 1e-12);
  EXPECT_NEAR(b.nearest(0.51, true)->t_s, 0.6, 1e-12);
  EXPECT_NEAR(b.nearest(5.0, false)->t_s, 0.9, 1e-12);
  EXPECT_FALSE(LioBuffer().nearest(1.0, false).has_value());
}

// Circle of radius r at speed v, LIO 50 ms before each GNSS epoch, 1 m lever arm: nearest-time
// matching is off by the antenna's motion over 50 ms; IMU compensation leaves only the
// constant-velocity chord error |p(t+dt) - p(t) - v dt| = r sqrt((sin(w dt) - w dt)^2 + (1 - cos(w dt))^2).
TEST(MatchedPairs, ImuCompensationRemovesTimeOffsetOnATurn) {
  const double v = 10.0, r = 20.0, w = v / r, dt = 0.05;
  test::SyntheticDrive drive([v](double) { return v; }, [w](double) { return w; }, 12.0);
  Mounting m;
  m.p_b_antenna_m = Eigen::Vector3d(1.0, 0.5, -1.0);
  const double psi_ln = 0.7;
  const Eigen::Vector3d origin(3, -2, 0);
  ImuBuffer imu;
  for (const auto& s : drive.imu(100.0, 12.0)) imu.add(s);
  LioBuffer lio;
  for (const auto& s : drive.lio(10.0, 0.05, 12.0, psi_ln, origin)) lio.add(s);  // t = 0.05 + 0.1 k
  const auto fixes = drive.gnss(1.0, 1.0, 11.0, m, 0.01);                      // t = 1, 2, ...
  const Eigen::Matrix3d R_n_l = Eigen::AngleAxisd(psi_ln, Eigen::Vector3d::UnitZ()).toRotationMatrix();

  WintaOptions comp, nocomp;
  nocomp.imu_compensation = false;
  const double chord = r * std::hypot(std::sin(w * dt) - w * dt, 1.0 - std::cos(w * dt));
  for (const GnssSample& g : fixes) {
    const auto pc = match_pair(g, lio, imu, Eigen::Vector3d::Zero(), m, comp);
    const auto pn = match_pair(g, lio, imu, Eigen::Vector3d::Zero(), m, nocomp);
    ASSERT_TRUE(pc && pn);
    EXPECT_NEAR(std::abs(pc->t_lio_s - g.t_s), dt, 1e-9);
    const Eigen::Vector3d truth_l = R_n_l.transpose() * (drive.antenna_n(g.t_s, m) - origin);
    const double err_c = (pc->p_l_antenna_m - truth_l).norm();
    const double err_n = (pn->p_l_antenna_m - truth_l).norm();
    // nearest time: exactly the antenna displacement over dt
    const Eigen::Vector3d ant_j = R_n_l.transpose() * (drive.antenna_n(pn->t_lio_s, m) - origin);
    EXPECT_NEAR(err_n, (truth_l - ant_j).norm(), 1e-6);
    EXPECT_GT(err_n, 0.45);  // ~ v dt plus the lever arm's swing
    // compensated: only the constant-velocity chord error remains (attitude exact from the gyro)
    EXPECT_NEAR(err_c, chord, 2e-5);
    EXPECT_LT(err_c, 0.02 * err_n);  // 6 mm vs 0.49 m
    // compensated attitude is the true one at t_i
    const Eigen::Quaterniond q_true = Eigen::Quaterniond(R_n_l.transpose()) * drive.q_n_b(g.t_s);
    EXPECT_NEAR(q_true.angularDistance(pc->q_l_b), 0.0, 1e-6);
    EXPECT_NEAR(q_true.angularDistance(pn->q_l_b), w * dt, 1e-6);
  }
}

// A LIO source without velocity (TUM replay): the propagation uses a central difference of the
// neighbouring samples, whose error on the circle is O(w^2 dt_lio^2) of v: still far better
// than nearest-time matching.
TEST(MatchedPairs, ZeroLioVelocityFallsBackToFiniteDifference) {
  const double v = 10.0, w = 0.5;
  test::SyntheticDrive drive([v](double) { return v; }, [w](double) { return w; }, 6.0);
  Mounting m;
  ImuBuffer imu;
  for (const auto& s : drive.imu(100.0, 6.0)) imu.add(s);
  LioBuffer lio;
  for (auto s : drive.lio(10.0, 0.05, 6.0, 0.0, Eigen::Vector3d::Zero())) {
    s.v_l_mps.setZero();
    lio.add(s);
  }
  WintaOptions comp, nocomp;
  nocomp.imu_compensation = false;
  for (const GnssSample& g : drive.gnss(1.0, 1.0, 5.0, m, 0.01)) {
    const auto pc = match_pair(g, lio, imu, Eigen::Vector3d::Zero(), m, comp);
    const auto pn = match_pair(g, lio, imu, Eigen::Vector3d::Zero(), m, nocomp);
    ASSERT_TRUE(pc && pn);
    const Eigen::Vector3d truth = drive.antenna_n(g.t_s, m);
    const double err_n = (pn->p_l_antenna_m - truth).norm();
    EXPECT_NEAR(err_n, v * 0.05, 0.01);
    // central difference over +-0.1 s: speed error v (1 - sinc(w 0.1)) ~ 4e-3 m/s, plus the chord
    EXPECT_LT((pc->p_l_antenna_m - truth).norm(), 0.02 * err_n);
  }
}

TEST(MatchedPairs, WeightsFollowEq9To11) {
  LioBuffer lio;
  OdometrySample s;
  s.t_s = 1.0;
  s.cov_pose.setZero();
  s.cov_pose.block<3, 3>(3, 3) = Eigen::Matrix3d::Identity() * 0.01;  // Tr = 0.03
  lio.add(s);
  GnssSample g;
  g.t_s = 1.0;
  g.status = GnssStatus::Fix;
  g.sigma_ned_m = {0.02, 0.01, 0.02};  // sigma_k = 0.03
  WintaOptions o;
  const auto p = match_pair(g, lio, ImuBuffer(), Eigen::Vector3d::Zero(), Mounting(), o);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->q_g, 1.0 / 1.03, 1e-12);
  EXPECT_NEAR(p->q_l, 1.0 / 1.03, 1e-12);
  EXPECT_NEAR(p->weight, 1.0 / (1.03 * 1.03), 1e-12);
  // a huge LIO covariance hits the w_min floor
  s.t_s = 2.0;
  s.cov_pose.block<3, 3>(3, 3) = Eigen::Matrix3d::Identity() * 1e3;
  lio.add(s);
  g.t_s = 2.0;
  const auto q = match_pair(g, lio, ImuBuffer(), Eigen::Vector3d::Zero(), Mounting(), o);
  ASSERT_TRUE(q);
  EXPECT_NEAR(q->weight, o.w_min / 1.03, 1e-12);
  // too far in time: no pair
  g.t_s = 2.5;
  EXPECT_FALSE(match_pair(g, lio, ImuBuffer(), Eigen::Vector3d::Zero(), Mounting(), o).has_value());
}

}  // namespace
}  // namespace winta::est

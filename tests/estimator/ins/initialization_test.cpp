// Common initialization: static detection, levelling, gyro bias, lever arm, IMU splitting.
#include "estimator/ins/initialization.h"

#include <algorithm>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/geodesy.h"
#include "core/rotation.h"
#include "core/random.h"
#include "estimator/ins/test_drive.h"

namespace winta::est {
namespace {

TEST(Initialization, LevelFromSpecificForceInvertsTheStaticModel) {
  for (double roll : {-0.3, 0.0, 0.2}) {
    for (double pitch : {-0.2, 0.1}) {
      const Eigen::Quaterniond q = quat_from_euler(roll, pitch, 1.3);
      const Eigen::Vector3d f_b = q.conjugate() * Eigen::Vector3d(0, 0, -9.8);
      const auto [r, p] = level_from_specific_force(f_b);
      EXPECT_NEAR(r, roll, 1e-12);
      EXPECT_NEAR(p, pitch, 1e-12);
    }
  }
}

// A level body turning at a planted 0.1 rad/s at the equator (no vertical Earth rate): the prior
// carried forwards and backwards in time moves by exactly the turn; a prior without a time stays.
TEST(Initialization, HeadingPriorIsCarriedToAnotherEpochByTheGyro) {
  std::vector<ImuSample> imu;
  const double dt = 0.005, rate = 0.1;
  for (int k = 1; k <= 1000; ++k) {
    ImuSample s;
    s.t_s = k * dt;
    s.dt_s = dt;
    s.dtheta_b_rad = Eigen::Vector3d(0.0, 0.0, rate * dt);
    s.dvel_b_mps = Eigen::Vector3d(0.0, 0.0, -9.8 * dt);
    imu.push_back(s);
  }
  const InitialHeading prior{0.3, 0.05, 1.0};
  const InitialHeading later = heading_at(prior, imu, 3.0, 0.0);
  EXPECT_NEAR(later.yaw_rad, 0.3 + rate * 2.0, 1e-9);
  EXPECT_NEAR(*later.t_s, 3.0, 1e-12);
  EXPECT_EQ(later.sigma_rad, prior.sigma_rad);
  EXPECT_NEAR(heading_at(prior, imu, 0.5, 0.0).yaw_rad, 0.3 - rate * 0.5, 1e-9);
  EXPECT_EQ(heading_at(prior, imu, 1.0, 0.0).yaw_rad, 0.3);
  const InitialHeading untimed{0.3, 0.05, std::nullopt};
  EXPECT_EQ(heading_at(untimed, imu, 3.0, 0.0).yaw_rad, 0.3);
}

TEST(Initialization, DetectsStaticStartLevelsAndRemovesGyroBias) {
  test::DriveProfile prof;
  prof.static_s = 8.0;
  prof.total_s = 20.0;
  prof.roll0_rad = 0.03;
  prof.pitch0_rad = -0.02;
  test::SyntheticDrive d = test::make_drive(prof);
  const Eigen::Vector3d bg(2e-4, -1e-4, 3e-4);  // ~40 deg/h
  for (auto& s : d.imu) s.dtheta_b_rad += bg * s.dt_s;
  const Eigen::Vector3d l(0.5, 0.0, -1.2);
  const auto gnss = test::make_gnss<Rng>(d, l, 1.0, Eigen::Vector3d(0.01, 0.01, 0.02), nullptr);
  InitialHeading h{prof.yaw0_rad + 0.05, 0.1, std::nullopt};
  const Initialization init = initialize_navigation(LocalNedFrame(d.origin), d.imu, gnss, Mounting{l, {}, {}}, h,
                                                    InitOptions{}, EkfOptions{});
  ASSERT_TRUE(init.ok) << init.reason;
  EXPECT_TRUE(init.static_start.found);
  // the window containing the motion onset at 8 s is excluded: static ends within one window
  EXPECT_GT(init.static_start.t_end_s, 8.0 - 0.5 - 0.02);
  EXPECT_LE(init.static_start.t_end_s, 8.0 + 1e-9);
  const Eigen::Vector3d rpy = euler_from_quat(init.x0.q_n_b);
  EXPECT_NEAR(rpy.x(), 0.03, 1e-6);
  EXPECT_NEAR(rpy.y(), -0.02, 1e-6);
  EXPECT_NEAR(rpy.z(), h.yaw_rad, 1e-12);
  // with the prior 0.05 rad off, the Earth-rate removal leaves < 15 deg/h * 0.05 of error
  EXPECT_LT((init.errors0.gyro_bias_b_rad_s - bg).norm(), 7.3e-5 * 0.06);
  // position: antenna minus lever arm rotated with the initial attitude
  EXPECT_NEAR(init.x0.t_s, 0.0, 1e-12);
  EXPECT_LT((init.x0.p_n_m - (gnss.front().p_n_m - init.x0.q_n_b * l)).norm(), 1e-12);
  EXPECT_NEAR(std::sqrt(init.P0(PHI_ID + 2, PHI_ID + 2)), 0.1, 1e-12);
  // bias covariance of the static mean (math.md, Initialization 3): the prior's yaw error leaks
  // into the bias as db = -C_b_n [w_ie x] phi, exactly what P_bg,phi predicts (noise-free IMU here)
  const LocalNedFrame frame(d.origin);
  const Eigen::Matrix3d C = init.x0.q_n_b.toRotationMatrix();
  const Eigen::Matrix3d A = -C.transpose() * skew(earth_rate_n_rad_s(frame.origin().lat_rad));
  const Eigen::Vector3d phi(0.0, 0.0, -0.05);  // C_true = Exp(phi) C^: truth yaw is 0.05 below the prior
  EXPECT_LT(((bg - init.errors0.gyro_bias_b_rad_s) - A * phi).norm(), 2e-7);
  const double T = init.static_start.t_end_s - init.static_start.t_begin_s;
  const double arw = EkfOptions{}.gyro_arw_deg_sqrt_h * kDegToRad / 60.0;
  const Eigen::Matrix3d P_phi = init.P0.block<3, 3>(PHI_ID, PHI_ID);
  const Eigen::Matrix3d P_bb = A * P_phi * A.transpose() + arw * arw / T * Eigen::Matrix3d::Identity();
  EXPECT_LT((init.P0.block<3, 3>(BG_ID, BG_ID) - P_bb).norm(), 1e-20);
  EXPECT_LT((init.P0.block<3, 3>(BG_ID, PHI_ID) - A * P_phi).norm(), 1e-20);
  // far below the 50 deg/h turn-on prior it replaces
  EXPECT_LT(std::sqrt(init.P0(BG_ID + 2, BG_ID + 2)), 0.2 * 50.0 * kDegToRad / 3600.0);
}

// A standstill that ends before the first fix (seq003: the SUV stands 5 s, drives, and the first
// fix comes at 18 s): the gyro mean of the standstill holds the Earth rate as seen in the
// standstill's heading, not in the prior's heading at the fix. Here the drive turns ~36 deg between
// the motion onset (10 s) and the first fix (15 s); the bias must come out as planted, not rotated
// by the turn (the prior's heading would leave 2 |w_ie| cos(lat) sin(turn / 2) ~ 4e-5 rad/s).
TEST(Initialization, AStandstillBeforeTheFirstFixRemovesTheEarthRateInItsOwnHeading) {
  test::DriveProfile prof;
  prof.static_s = 5.0;
  prof.accel_s = 5.0;
  prof.total_s = 30.0;
  test::SyntheticDrive d = test::make_drive(prof);
  const Eigen::Vector3d bg(2e-5, -1e-5, 3e-5);  // a few deg/h
  for (auto& s : d.imu) s.dtheta_b_rad += bg * s.dt_s;
  auto gnss = test::make_gnss<Rng>(d, Eigen::Vector3d::Zero(), 1.0, Eigen::Vector3d(0.01, 0.01, 0.02), nullptr);
  const double t_fix = 15.0;
  gnss.erase(gnss.begin(), std::find_if(gnss.begin(), gnss.end(), [&](const GnssSample& g) { return g.t_s >= t_fix - 1e-9; }));
  const NavState& at_fix = d.truth[static_cast<std::size_t>(t_fix * prof.rate_hz)];
  const double turn = wrap_pi(yaw_from_quat(at_fix.q_n_b) - prof.yaw0_rad);
  ASSERT_GT(std::abs(turn), 0.35);  // the drive turns between standstill and fix
  const InitialHeading h{yaw_from_quat(at_fix.q_n_b), 0.01, std::nullopt};
  const Initialization init = initialize_navigation(LocalNedFrame(d.origin), d.imu, gnss, Mounting{}, h,
                                                    InitOptions{}, EkfOptions{});
  ASSERT_TRUE(init.ok) << init.reason;
  ASSERT_TRUE(init.static_start.found);
  ASSERT_TRUE(init.in_motion) << init.note;
  const Eigen::Vector3d w_ie = earth_rate_n_rad_s(LocalNedFrame(d.origin).origin().lat_rad);
  const Eigen::Matrix3d C_stand = quat_from_euler(0.0, 0.0, prof.yaw0_rad).toRotationMatrix();
  const Eigen::Matrix3d C_fix = quat_from_euler(0.0, 0.0, h.yaw_rad).toRotationMatrix();
  const double prior_heading_error = ((C_stand - C_fix).transpose() * w_ie).norm();
  const double error = (init.errors0.gyro_bias_b_rad_s - bg).norm();
  std::printf("gyro bias error %.2e rad/s (with the prior's heading it would be %.2e)\n", error, prior_heading_error);
  EXPECT_GT(prior_heading_error, 3e-5);
  EXPECT_LT(error, 1e-6);
  // the bias covariance is the static mean's, seen in the standstill's attitude
  const Eigen::Matrix3d A = -C_stand.transpose() * skew(w_ie);
  const Eigen::Matrix3d P_phi = init.P0.block<3, 3>(PHI_ID, PHI_ID);
  const double T = init.static_start.t_end_s - init.static_start.t_begin_s;
  const double arw = EkfOptions{}.gyro_arw_deg_sqrt_h * kDegToRad / 60.0;
  const Eigen::Matrix3d P_bb = A * P_phi * A.transpose() + arw * arw / T * Eigen::Matrix3d::Identity();
  EXPECT_LT((init.P0.block<3, 3>(BG_ID, BG_ID) - P_bb).norm(), 1e-6 * P_bb.norm());
}

// A start at speed on single-point fixes (sigma 15 m): too coarse for the in-motion levelling, so
// the velocity comes from the difference of the first two fixes, and its sigma is that difference's
// (sqrt(2) 15 m over 1 s per axis), not the 0.5 m/s of moving_velocity_sigma_mps.
TEST(Initialization, VelocityFromTwoCoarseFixesCarriesTheirNoise) {
  test::DriveProfile prof;
  prof.static_s = 0.0;
  prof.accel_s = 0.0;
  prof.v0_mps = 10.0;
  prof.total_s = 10.0;
  const test::SyntheticDrive d = test::make_drive(prof);
  const Eigen::Vector3d sigma(15.0, 15.0, 25.0);
  const auto gnss = test::make_gnss<Rng>(d, Eigen::Vector3d::Zero(), 1.0, sigma, nullptr);
  const InitialHeading h{prof.yaw0_rad, 0.1, std::nullopt};
  const Initialization init = initialize_navigation(LocalNedFrame(d.origin), d.imu, gnss, Mounting{}, h,
                                                    InitOptions{}, EkfOptions{});
  ASSERT_TRUE(init.ok) << init.reason;
  ASSERT_TRUE(init.in_motion);
  EXPECT_NE(init.note.find("no in-motion alignment"), std::string::npos) << init.note;
  const double expected = std::sqrt(2.0 * sigma.squaredNorm() / 3.0);  // per axis, dt = 1 s
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(std::sqrt(init.P0(V_ID + i, V_ID + i)), expected, 1e-9);
  // exact fixes give the exact speed (10 m/s forward)
  EXPECT_NEAR(init.x0.v_n_mps.head<2>().norm(), 10.0, 0.05);
}

TEST(Initialization, FailsCleanlyWithoutGnss) {
  test::DriveProfile prof;
  prof.total_s = 3.0;
  const test::SyntheticDrive d = test::make_drive(prof);
  const Initialization init = initialize_navigation(LocalNedFrame(d.origin), d.imu, {}, Mounting{}, InitialHeading{},
                                                    InitOptions{}, EkfOptions{});
  EXPECT_FALSE(init.ok);
  EXPECT_FALSE(init.reason.empty());
}

TEST(Initialization, SplitImuConservesIncrements) {
  ImuSample s;
  s.t_s = 1.0;
  s.dt_s = 0.01;
  s.dtheta_b_rad = Eigen::Vector3d(1, 2, 3) * 1e-3;
  s.dvel_b_mps = Eigen::Vector3d(4, 5, 6) * 1e-2;
  const auto [a, b] = split_imu(s, 0.9925);
  EXPECT_NEAR(a.dt_s, 0.0025, 1e-15);
  EXPECT_NEAR(a.t_s, 0.9925, 1e-15);
  EXPECT_NEAR(b.t_s, 1.0, 1e-15);
  EXPECT_LT((a.dtheta_b_rad + b.dtheta_b_rad - s.dtheta_b_rad).norm(), 1e-18);
  EXPECT_LT((a.dvel_b_mps - 0.25 * s.dvel_b_mps).norm(), 1e-15);
}

}  // namespace
}  // namespace winta::est

// In-motion alignment (motion_alignment.h) against known answers: the levelling identity, and
// planted attitudes recovered while accelerating, turning, and at speed.
#include "estimator/ins/motion_alignment.h"

#include <gtest/gtest.h>

#include "core/random.h"
#include "core/rotation.h"
#include "estimator/ins/initialization.h"
#include "estimator/ins/test_drive.h"

namespace winta::est {
namespace {

TEST(MotionAlignment, LevelInMotionInvertsTheSpecificForceModel) {
  const Eigen::Vector3d g(0, 0, 9.79);
  for (double roll : {-0.2, 0.05}) {
    for (double pitch : {-0.1, 0.15}) {
      for (const Eigen::Vector3d& a : {Eigen::Vector3d(2.0, -1.0, 0.1), Eigen::Vector3d(-3.0, 0.5, 0.0)}) {
        const double yaw = 2.1;
        const Eigen::Matrix3d C_b_n = quat_from_euler(roll, pitch, yaw).toRotationMatrix().transpose();
        const auto [r, p] = level_in_motion(C_b_n * (a - g), a, yaw);
        EXPECT_NEAR(r, roll, 1e-9);
        EXPECT_NEAR(p, pitch, 1e-9);
        // the static formula on the same force is off by about atan(|a| / g)
        const auto [r0, p0] = level_from_specific_force(C_b_n * (a - g));
        EXPECT_GT(std::hypot(r0 - roll, p0 - pitch), 0.05);
      }
    }
  }
}

struct Aligned {
  MotionAlignment al;
  NavState truth;
};

Aligned align(const test::DriveProfile& p, double gnss_sigma_m, const InitOptions& o = {}, double yaw_prior_error = 0.0) {
  const test::SyntheticDrive d = test::make_drive(p);
  Rng rng(11, RandomStream::Gnss);
  const auto gnss = test::make_gnss<Rng>(d, Eigen::Vector3d::Zero(), 1.0, Eigen::Vector3d::Constant(gnss_sigma_m),
                                         gnss_sigma_m > 0 ? &rng : nullptr);
  Aligned out;
  out.al = align_in_motion(LocalNedFrame(d.origin), d.imu, gnss, 0, p.yaw0_rad + yaw_prior_error, 0.1,
                           Eigen::Vector3d::Zero(), o);
  const double dt = d.imu.front().dt_s;
  out.truth = d.truth.at(static_cast<std::size_t>(std::lround(out.al.t_s / dt)));
  return out;
}

void expect_attitude_near(const Aligned& a, double tol_rad) {
  ASSERT_TRUE(a.al.ok) << a.al.reason;
  const Eigen::Vector3d e = so3_log(a.truth.q_n_b.conjugate() * a.al.q_n_b);
  EXPECT_LT(e.head<2>().norm(), tol_rad) << "roll/pitch error " << e.transpose() * kRadToDeg << " deg";
}

TEST(MotionAlignment, RecoversTiltWhileAcceleratingFromTheFirstSample) {
  test::DriveProfile p;
  p.static_s = 0.0;
  p.accel_mps2 = 1.5;          // the static formula would be ~8.7 deg off in pitch
  p.roll0_rad = 0.03;
  p.pitch0_rad = -0.02;
  const Aligned a = align(p, 0.0);
  expect_attitude_near(a, 0.02 * kDegToRad);  // noise-free: exact up to the discretization
  EXPECT_NEAR(a.al.t_s, 2.0, 1e-9);          // causal: the state belongs to the third epoch
  EXPECT_LT((a.al.v_n_mps - a.truth.v_n_mps).norm(), 1e-6);
}

TEST(MotionAlignment, RecoversTiltInATurnAtSpeedWithNoisyRtk) {
  test::DriveProfile p;
  p.static_s = 0.0;
  p.accel_s = 0.0;
  p.v0_mps = 10.0;             // an SUV started at speed, turning from the first second
  p.turn_period_s = 8.0;
  p.roll0_rad = -0.02;
  const Aligned a = align(p, 0.01);
  // 1 cm RTK noise -> ~0.03 m/s^2 on the second difference -> ~0.2 deg; well inside the 1 deg sigma
  expect_attitude_near(a, 0.5 * kDegToRad);
  // v12 + a T1 / 2 is exact for a constant acceleration only; the turn's jerk (10 m/s x 0.16
  // rad/s^2) leaves ~0.3 m/s, inside the 0.5 m/s sigma the filter starts with
  EXPECT_LT((a.al.v_n_mps - a.truth.v_n_mps).norm(), InitOptions{}.moving_velocity_sigma_mps);
}

TEST(MotionAlignment, AWrongPriorYawBecomesATiltErrorOfAboutAOverGTimesIt) {
  // one vector pair (f_b0, a - g) fixes the attitude only up to a rotation about a - g: a yaw
  // error d_psi leaves a lateral acceleration |a| d_psi that the levelling reads as a roll of
  // ~ |a| d_psi / g. That is why the yaw stays the prior's (math.md, Initialization 2).
  test::DriveProfile p;
  p.static_s = 0.0;
  p.accel_mps2 = 1.5;
  const double d_psi = 5.0 * kDegToRad;
  const Aligned a = align(p, 0.0, InitOptions{}, d_psi);
  ASSERT_TRUE(a.al.ok);
  const Eigen::Vector3d e = euler_from_quat(a.al.q_n_b) - euler_from_quat(a.truth.q_n_b);
  EXPECT_NEAR(wrap_pi(e.z()), d_psi, 0.01 * kDegToRad);
  const double tilt = a.al.a_n_mps2.head<2>().norm() * d_psi / 9.8;  // 1.5 m/s^2 throughout
  EXPECT_NEAR(std::abs(e.x()), tilt, 0.1 * tilt);
}

TEST(MotionAlignment, YawFromTheCourseWhenAsked) {
  test::DriveProfile p;
  p.static_s = 0.0;
  p.accel_s = 0.0;
  p.v0_mps = 8.0;
  InitOptions o;
  o.heading_from_course = true;
  const Aligned a = align(p, 0.0, o);
  ASSERT_TRUE(a.al.yaw_from_course);
  // within the course's stated sigma (the velocity at t2 carries the turn's jerk, ~1 deg here)
  EXPECT_NEAR(wrap_pi(yaw_from_quat(a.al.q_n_b) - yaw_from_quat(a.truth.q_n_b)), 0.0, o.course_yaw_sigma_deg * kDegToRad);
  EXPECT_NEAR(a.al.yaw_sigma_rad, o.course_yaw_sigma_deg * kDegToRad, 1e-12);
}

TEST(MotionAlignment, RefusesWithoutThreeCloseEpochs) {
  test::DriveProfile p;
  p.static_s = 0.0;
  p.total_s = 1.5;
  const test::SyntheticDrive d = test::make_drive(p);
  const auto gnss = test::make_gnss<Rng>(d, Eigen::Vector3d::Zero(), 1.0, Eigen::Vector3d::Constant(0.01), nullptr);
  const MotionAlignment al = align_in_motion(LocalNedFrame(d.origin), d.imu, gnss, 0, 0.0, 0.1,
                                             Eigen::Vector3d::Zero(), InitOptions{});
  EXPECT_FALSE(al.ok);
  EXPECT_FALSE(al.reason.empty());
}

}  // namespace
}  // namespace winta::est

// End-to-end LidarInertialOdometry on analytic worlds: static start -> levelled frame, drive in a
// structured room (drift bound), an open field (no NaN, degeneracy reported), options checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "core/random.h"
#include "core/rotation.h"
#include "estimator/lio/lidar_inertial_odometry.h"
#include "synthetic_scene.h"

namespace winta::est {
namespace {

using winta::test::PlanarMotion;

struct DriveResult {
  std::vector<OdometrySample> out;
  double distance_m = 0;
  double final_pos_err_m = 0;
  double final_yaw_err_deg = 0;
  double max_tilt_err_deg = 0;
  int degenerate = 0;
  bool all_finite = true;
  LioTimings timings;
};

// ADIS16465-class errors: constant biases plus white noise (ARW 0.15 deg/sqrt(h), VRW 0.04 m/s/sqrt(h)).
ImuSample noisy(const ImuSample& s, Rng* rng) {
  ImuSample n = s;
  const Eigen::Vector3d bg(2.0, -1.5, 2.0), ba(2e-4, -3e-4, 1e-4);  // deg/h, m/s^2
  const double arw = 0.15 * kDegToRad / 60.0, vrw = 0.04 / 60.0;
  for (int a = 0; a < 3; ++a) {
    n.dtheta_b_rad(a) += bg(a) * kDegToRad / 3600.0 * s.dt_s + arw * std::sqrt(s.dt_s) * rng->normal();
    n.dvel_b_mps(a) += ba(a) * s.dt_s + vrw * std::sqrt(s.dt_s) * rng->normal();
  }
  return n;
}

DriveResult drive(const winta::test::BoxWorld& world, const PlanarMotion& m, double t_end, double range_sigma) {
  LioOptions opt;
  const Mounting mt = winta::test::test_mounting();
  LidarInertialOdometry lio(opt, mt);
  winta::test::SpinningLidar lidar;
  lidar.range_sigma_m = range_sigma;
  const auto imu = winta::test::imu_stream(m, t_end + 0.2, 200.0);
  Rng rng(11);
  std::size_t k = 0;
  DriveResult r;
  for (double ts = 0.0; ts + lidar.period_s <= t_end; ts += lidar.period_s) {
    const LidarScan scan = winta::test::synth_scan(world, lidar, mt, m, ts, static_cast<unsigned>(1000 + k));
    while (k < imu.size() && imu[k].t_s <= scan.t_end_s + 1e-9) lio.add_imu(noisy(imu[k++], &rng));
    const auto o = lio.add_scan(scan);
    if (!o) continue;
    r.all_finite = r.all_finite && o->p_l_m.allFinite() && o->q_l_b.coeffs().allFinite() && o->cov_pose.allFinite() &&
                   o->v_l_mps.allFinite() && std::isfinite(o->degeneracy_min_eig);
    r.degenerate += o->degenerate;
    const Eigen::Vector3d e = euler_from_quat(Eigen::Quaterniond(m.R_l_b(o->t_s).transpose()) * o->q_l_b);
    r.max_tilt_err_deg = std::max(r.max_tilt_err_deg, std::max(std::abs(e(0)), std::abs(e(1))) * kRadToDeg);
    r.out.push_back(*o);
    if (std::getenv("LIO_TEST_VERBOSE")) {
      const Eigen::Vector3d dp = o->p_l_m - m.p_l_m(o->t_s);
      std::printf("t %.2f dp %+.3f %+.3f %+.3f yaw %+.4f tilt %+.4f %+.4f deg  ncorr %d it %d eig %.1f\n", o->t_s, dp.x(),
                  dp.y(), dp.z(), wrap_pi(yaw_from_quat(o->q_l_b) - m.yaw(o->t_s)) * kRadToDeg, e(0) * kRadToDeg,
                  e(1) * kRadToDeg, lio.last_update().correspondences, lio.last_update().iterations,
                  o->degeneracy_min_eig);
    }
  }
  if (r.out.empty()) throw std::runtime_error("the LIO never initialized");
  const OdometrySample& last = r.out.back();
  r.distance_m = m.distance(last.t_s);
  r.final_pos_err_m = (last.p_l_m - m.p_l_m(last.t_s)).norm();
  r.final_yaw_err_deg = wrap_pi(yaw_from_quat(last.q_l_b) - m.yaw(last.t_s)) * kRadToDeg;
  r.timings = lio.timings();
  return r;
}

PlanarMotion circle_in_room(double t_end) {
  PlanarMotion m;
  m.t_move_s = 1.5;  // static start of 1.5 s
  m.t_ramp_s = 2.0;
  m.v_max_mps = 4.0;
  m.curvature_1pm = 0.1;  // radius 10 m around (0, 10): clear of every block of structured_room()
  m.t_table_end_s = t_end + 1.0;
  m.build_table();
  return m;
}

TEST(LidarInertialOdometry, RejectsInvalidOptionsNamingTheField) {
  LioOptions opt;
  opt.scan_voxel_m = -1;
  opt.knn = 1;
  const auto bad = opt.validate();
  ASSERT_EQ(bad.size(), 2u);
  EXPECT_NE(bad[0].find("scan_voxel_m"), std::string::npos);
  EXPECT_NE(bad[1].find("knn"), std::string::npos);
  EXPECT_THROW(LidarInertialOdometry(opt, Mounting{}), std::runtime_error);
  EXPECT_TRUE(LioOptions{}.validate().empty());
}

TEST(LidarInertialOdometry, StructuredRoomDriveStaysWithinDriftBound) {
  const double t_end = 20.0;
  const auto m = circle_in_room(t_end);
  const DriveResult r = drive(winta::test::structured_room(), m, t_end, 0.02);
  ASSERT_GT(r.out.size(), 150u);
  EXPECT_TRUE(r.all_finite);
  // The first output is the levelled start pose: origin, yaw 0.
  EXPECT_LT(r.out.front().p_l_m.norm(), 1e-3);
  EXPECT_NEAR(yaw_from_quat(r.out.front().q_l_b), 0.0, 1e-4);
  std::printf("[room drive] %.1f m, final pos err %.3f m (%.3f %%), yaw err %.4f deg, tilt max %.4f deg, "
              "degenerate %d/%zu, %.3f ms/scan, %.0f pts/scan -> %.0f used\n",
              r.distance_m, r.final_pos_err_m, 100.0 * r.final_pos_err_m / r.distance_m, r.final_yaw_err_deg,
              r.max_tilt_err_deg, r.degenerate, r.out.size(), r.timings.ms_per_scan(),
              double(r.timings.raw_points) / r.timings.scans, double(r.timings.used_points) / r.timings.scans);
  EXPECT_LT(r.final_pos_err_m / r.distance_m, 0.003);  // target 0.5 % of distance; measured ~0.07 %
  EXPECT_LT(std::abs(r.final_yaw_err_deg), 0.1);
  EXPECT_LT(r.max_tilt_err_deg, 0.2);
  EXPECT_LT(r.degenerate, static_cast<int>(r.out.size()) / 2);
  // A seen standstill is no start in motion: no output is flagged settling.
  for (const auto& o : r.out) EXPECT_FALSE(o.settling) << "t = " << o.t_s;
  // The covariance is a proper 6x6 SPD matrix with a small, non-zero position part (Eq. (11) uses its trace).
  const auto& P = r.out.back().cov_pose;
  const double tr_pos = P.bottomRightCorner<3, 3>().trace();
  EXPECT_GT(tr_pos, 0.0);
  EXPECT_LT(tr_pos, 0.01);
  EXPECT_NEAR((P - P.transpose()).norm(), 0.0, 1e-12);
}

// A start in motion (the robot accelerates from the first sample): the initializer sees
// the motion, levels over the acceleration (a tilt of ~atan(a/g)) and starts with wide velocity
// and gravity priors; the gravity state finds the tilt against the map, and the re-levelled
// output converges to the true attitude, speed and heading change.
TEST(LidarInertialOdometry, MovingStartRecoversTiltThroughTheGravityState) {
  const double t_end = 15.0;
  PlanarMotion m;  // straight along +x, 40 m inside the room (a constant turn would never look quiet)
  m.t_move_s = 0.0;
  m.t_ramp_s = 3.0;
  m.v_max_mps = 3.0;  // peak 1.5 m/s^2
  m.t_table_end_s = t_end + 1.0;
  m.build_table();
  const DriveResult r = drive(winta::test::structured_room(), m, t_end, 0.02);
  ASSERT_GT(r.out.size(), 140u);
  EXPECT_TRUE(r.all_finite);
  auto tilt_deg = [&m](const OdometrySample& o) {
    const Eigen::Vector3d e = euler_from_quat(Eigen::Quaterniond(m.R_l_b(o.t_s).transpose()) * o.q_l_b);
    return std::max(std::abs(e(0)), std::abs(e(1))) * kRadToDeg;
  };
  const OdometrySample& first = r.out.front();
  double late_tilt = 0.0, late_speed_err = 0.0, late_yaw_err = 0.0;
  for (const auto& o : r.out) {
    if (o.t_s < t_end - 5.0) continue;
    late_tilt = std::max(late_tilt, tilt_deg(o));
    const Eigen::Vector3d v_b = o.q_l_b.conjugate() * o.v_l_mps;
    late_speed_err = std::max(late_speed_err, (v_b - Eigen::Vector3d(m.speed(o.t_s), 0, 0)).norm());
    const double dyaw_est = yaw_from_quat(o.q_l_b) - yaw_from_quat(first.q_l_b);
    late_yaw_err = std::max(late_yaw_err, std::abs(wrap_pi(dyaw_est - (m.yaw(o.t_s) - m.yaw(first.t_s)))) * kRadToDeg);
  }
  std::printf("[moving start] first output at %.2f s (speed %.2f m/s): tilt %.3f deg, velocity sigma %.2f m/s; "
              "last 5 s: tilt max %.4f deg, speed err max %.4f m/s, heading-change err max %.4f deg\n",
              first.t_s, m.speed(first.t_s), tilt_deg(first), std::sqrt(first.cov_vel_l(0, 0)), late_tilt,
              late_speed_err, late_yaw_err);
  EXPECT_GT(tilt_deg(first), 1.0);                   // the defect is exercised: levelled over motion
  EXPECT_GT(std::sqrt(first.cov_vel_l(0, 0)), 1.0);  // and the start is not taken for a standstill
  // The guessed start velocity's transient is flagged until the registrations agree with the
  // prediction for LioOptions::settle_scans scans, and then never again.
  EXPECT_TRUE(first.settling);
  std::size_t settled = 0;
  while (settled < r.out.size() && r.out[settled].settling) ++settled;
  ASSERT_LT(settled, r.out.size()) << "the LIO never settled";
  std::printf("[moving start] settled at %.2f s\n", r.out[settled].t_s);
  EXPECT_GE(static_cast<int>(settled), LioOptions{}.settle_scans - 1);
  EXPECT_LT(r.out[settled].t_s, 5.0);
  for (std::size_t i = settled; i < r.out.size(); ++i) EXPECT_FALSE(r.out[i].settling) << "t = " << r.out[i].t_s;
  EXPECT_LT(late_tilt, 0.3);
  EXPECT_LT(late_speed_err, 0.05);
  EXPECT_LT(late_yaw_err, 0.3);
}

// A constant acceleration from the first sample (street02's robot: a step to 0.48 m/s^2): the IMU
// sees a constant specific force and the initializer takes its first second for a standstill. The
// scans must refute it within the checks (LioOptions::standstill_check_scans), and the gravity state
// must then take the levelling's tilt (atan(0.48 / 9.81) = 2.8 deg). A test on the corrections against
// the prediction never refuted this start (each update teaches the filter some velocity, so the
// corrections shrink) and kept half the tilt, 1.45 deg, for the whole drive; the test against the
// standstill hypothesis refutes at the fourth check (1.5 s) and 0.53 deg remain in the last 5 s.
TEST(LidarInertialOdometry, ConstantAccelerationFromTheStartIsNoStandstill) {
  const double t_end = 15.0;
  PlanarMotion m;
  m.start_accel_mps2 = 0.48;
  m.v_max_mps = 1.44;  // 3 s of acceleration, then 1.44 m/s straight along +x
  m.t_table_end_s = t_end + 1.0;
  m.build_table();
  const DriveResult r = drive(winta::test::structured_room(), m, t_end, 0.02);
  ASSERT_GT(r.out.size(), 100u);
  EXPECT_TRUE(r.all_finite);
  EXPECT_FALSE(r.out.front().settling);  // the first scan became the map of an assumed standstill
  const int checks = LioOptions{}.standstill_check_scans;
  bool refuted = false;
  for (int k = 1; k <= checks && k < static_cast<int>(r.out.size()); ++k) refuted = refuted || r.out[k].settling;
  EXPECT_TRUE(refuted) << "no registration of the first " << checks << " refuted the assumed standstill";
  double late_tilt = 0.0, late_speed_err = 0.0;
  for (const auto& o : r.out) {
    if (o.t_s < t_end - 5.0) continue;
    const Eigen::Vector3d e = euler_from_quat(Eigen::Quaterniond(m.R_l_b(o.t_s).transpose()) * o.q_l_b);
    late_tilt = std::max(late_tilt, std::max(std::abs(e(0)), std::abs(e(1))) * kRadToDeg);
    const Eigen::Vector3d v_b = o.q_l_b.conjugate() * o.v_l_mps;
    late_speed_err = std::max(late_speed_err, (v_b - Eigen::Vector3d(m.speed(o.t_s), 0, 0)).norm());
  }
  std::printf("[constant-acceleration start] first output %.2f s, last 5 s: tilt max %.4f deg, speed err max %.4f m/s\n",
              r.out.front().t_s, late_tilt, late_speed_err);
  EXPECT_LT(late_tilt, 1.0);  // 2.8 deg if the levelling's tilt were kept, 1.45 deg if shared with the bias
  EXPECT_LT(late_speed_err, 0.05);
}

TEST(LidarInertialOdometry, OpenFieldReportsDegeneracyWithoutNaN) {
  const double t_end = 12.0;
  const auto m = circle_in_room(t_end);
  const DriveResult r = drive(winta::test::open_field(), m, t_end, 0.02);
  ASSERT_GT(r.out.size(), 80u);
  EXPECT_TRUE(r.all_finite);
  EXPECT_GT(r.degenerate, static_cast<int>(r.out.size()) / 2);
  std::printf("[open field] %.1f m, final pos err %.3f m (%.2f %%), yaw err %.3f deg, tilt max %.3f deg, degenerate %d/%zu\n",
              r.distance_m, r.final_pos_err_m, 100.0 * r.final_pos_err_m / r.distance_m, r.final_yaw_err_deg,
              r.max_tilt_err_deg, r.degenerate, r.out.size());
  // Only the ground: height and tilt stay bounded by it; horizontal drift is IMU dead reckoning.
  EXPECT_LT(std::abs(r.out.back().p_l_m.z() - m.p_l_m(r.out.back().t_s).z()), 0.05);
  EXPECT_LT(r.max_tilt_err_deg, 0.5);
}

// The velocity covariance the fused methods use (OdometrySample::cov_vel_l): in the open field the
// planes (ground only) leave the horizontal position unconstrained, the iterated update drops
// those directions and the IMU propagation decides there, so the horizontal velocity variance
// must grow; the vertical one stays held by the ground. In the room every direction is held.
TEST(LidarInertialOdometry, VelocityCovarianceGrowsAlongTheUnconstrainedAxes) {
  const double t_end = 12.0;
  const auto m = circle_in_room(t_end);
  const DriveResult field = drive(winta::test::open_field(), m, t_end, 0.02);
  const DriveResult room = drive(winta::test::structured_room(), m, t_end, 0.02);
  auto at = [](const DriveResult& r, double t) {
    for (const auto& o : r.out)
      if (o.t_s >= t) return o;
    return r.out.back();
  };
  const double t0 = 1.6;  // the static start ends at 1.5 s
  const OdometrySample f0 = at(field, t0), f1 = field.out.back(), r1 = room.out.back();
  auto horiz = [](const OdometrySample& o) { return o.cov_vel_l.topLeftCorner<2, 2>().trace() / 2.0; };
  // honesty: the horizontal velocity error of the open field's second half against its sigma
  double e2 = 0.0, s2 = 0.0;
  int n = 0;
  for (const auto& o : field.out) {
    if (o.t_s < 0.5 * t_end) continue;
    e2 += 0.5 * (o.v_l_mps - m.v_l_mps(o.t_s)).head<2>().squaredNorm();
    s2 += horiz(o);
    ++n;
  }
  std::printf("[velocity cov] open field, second half: rms horizontal velocity error %.4f m/s, rms sigma %.4f m/s\n",
              std::sqrt(e2 / n), std::sqrt(s2 / n));
  std::printf("[velocity cov] open field: horizontal sigma %.4f -> %.4f m/s (t %.1f -> %.1f s), vertical %.4f; "
              "room: horizontal %.4f, vertical %.4f m/s\n",
              std::sqrt(horiz(f0)), std::sqrt(horiz(f1)), f0.t_s, f1.t_s, std::sqrt(f1.cov_vel_l(2, 2)),
              std::sqrt(horiz(r1)), std::sqrt(r1.cov_vel_l(2, 2)));
  EXPECT_NEAR((f1.cov_vel_l - f1.cov_vel_l.transpose()).norm(), 0.0, 1e-12);
  // unconstrained horizontal: grows from the static start's 0.06 m/s (measured: 0.13 m/s at 12 s, not
  // monotonic: the tilt the ground holds takes some back), and stays honest (measured error 0.11 m/s
  // rms vs sigma 0.20 m/s over the second half)
  EXPECT_GT(horiz(f1), 2.0 * horiz(f0));
  EXPECT_LT(std::sqrt(e2 / n), 2.0 * std::sqrt(s2 / n));
  EXPECT_GT(horiz(f1), 10.0 * f1.cov_vel_l(2, 2));
  // a structured room holds it: far below the open field's
  EXPECT_LT(horiz(r1), 0.2 * horiz(f1));
}

}  // namespace
}  // namespace winta::est

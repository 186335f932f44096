// Scores against held-back fixes on a hand-made straight drive with closed-form answers.
#include <cmath>
#include <gtest/gtest.h>

#include "core/rotation.h"
#include "evaluation/fix_reference_metrics.h"

namespace winta::eval {
namespace {

// North at 10 m/s, yaw 0, one sample per 0.1 s over [0, 20] s.
Trajectory straight_north(double east_offset_m, double yaw_rad) {
  Trajectory t;
  for (int k = 0; k <= 200; ++k) {
    PoseSample p;
    p.t_s = 0.1 * k;
    p.p_n_m = {10.0 * p.t_s, east_offset_m, 0.0};
    p.q_n_b = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
    t.samples.push_back(p);
  }
  return t;
}

std::vector<GnssSample> fixes(double t0, double t1, double dt) {
  std::vector<GnssSample> out;
  for (double t = t0; t <= t1 + 1e-9; t += dt) {
    GnssSample g;
    g.t_s = t;
    g.p_n_m = {10.0 * t, 0.0, 0.0};
    g.status = GnssStatus::Fix;
    out.push_back(g);
  }
  return out;
}

TEST(FixReferenceMetrics, ConstantOffsetAndYawErrorGiveClosedFormScores) {
  // The antenna is 1 m ahead of the IMU, the estimate 0.5 m east of the fixes and yawed 2 deg.
  const double yaw = 2.0 * kDegToRad;
  const Eigen::Vector3d lever(1.0, 0.0, 0.0);
  const Trajectory est = straight_north(0.5, yaw);
  std::vector<GnssSample> all = fixes(0.0, 20.0, 0.25);
  for (auto& g : all) g.p_n_m.x() += 1.0;  // fixes are of the antenna
  std::vector<GnssSample> held, seen;
  const std::vector<TimeWindow> windows = {{5.0, 10.0}};
  for (const auto& g : all) (g.t_s >= 5.0 && g.t_s < 10.0 ? held : seen).push_back(g);
  held.push_back(all.back());
  held.back().t_s = 30.0;  // outside the estimate's span: counted as missing
  const FixReference ref{held, windows, seen, all, nullptr};
  const FixReferenceMetrics m = evaluate_against_fixes(est, lever, ref, {});

  // antenna = p + R(yaw) * lever: north error cos(yaw) - 1, east error 0.5 + sin(yaw)
  const double e_n = std::cos(yaw) - 1.0, e_e = 0.5 + std::sin(yaw);
  const double e = std::hypot(e_n, e_e);
  EXPECT_EQ(m.outage_reference_epochs, 20);
  EXPECT_EQ(m.outage_reference_missing, 1);
  EXPECT_NEAR(m.outage_max_drift_m, e, 1e-9);
  EXPECT_NEAR(m.outage_rms_drift_m, e, 1e-9);
  EXPECT_NEAR(m.outage_max_drift_horizontal_m, e, 1e-9);
  ASSERT_EQ(m.outage_max_drift_per_window_m.size(), 1u);
  EXPECT_NEAR(m.outage_max_drift_per_window_m[0], e, 1e-9);
  EXPECT_NEAR(m.gnss_residual_rms_m, e, 1e-9);
  // the course is exactly north, so yaw minus course is the 2 deg everywhere
  EXPECT_EQ(m.heading_vs_course_count, all.size());
  EXPECT_NEAR(m.heading_vs_course_rms_deg, 2.0, 1e-9);
  EXPECT_NEAR(m.heading_vs_course_median_deg, 2.0, 1e-9);
  EXPECT_FALSE(m.has_truth);
}

TEST(FixReferenceMetrics, NoFixesOrSlowEpochsGiveNaNNotZero) {
  const Trajectory est = straight_north(0.0, 0.0);
  const std::vector<GnssSample> none;
  const std::vector<TimeWindow> windows;
  FixReferenceOptions o;
  o.heading_min_speed_mps = 50.0;  // faster than the drive: no heading epoch qualifies
  const std::vector<GnssSample> all = fixes(0.0, 20.0, 0.5);
  const FixReference ref{none, windows, none, all, nullptr};
  const FixReferenceMetrics m = evaluate_against_fixes(est, Eigen::Vector3d::Zero(), ref, o);
  EXPECT_EQ(m.outage_reference_epochs, 0);
  EXPECT_TRUE(std::isnan(m.outage_max_drift_m));
  EXPECT_TRUE(std::isnan(m.gnss_residual_rms_m));
  EXPECT_EQ(m.heading_vs_course_count, 0u);
  EXPECT_TRUE(std::isnan(m.heading_vs_course_median_deg));
}

TEST(FixReferenceMetrics, CourseOverGroundIsTheCentralDifference) {
  std::vector<GnssSample> g = fixes(0.0, 2.0, 0.25);
  for (auto& s : g) s.p_n_m = {3.0 * s.t_s, 4.0 * s.t_s, 0.0};  // 5 m/s, course atan2(4, 3)
  double course = 0, speed = 0;
  ASSERT_TRUE(course_over_ground(g, 4, 0.5, course, speed));
  EXPECT_NEAR(speed, 5.0, 1e-12);
  EXPECT_NEAR(course, std::atan2(4.0, 3.0), 1e-12);
  const std::vector<GnssSample> one(g.begin(), g.begin() + 1);
  EXPECT_FALSE(course_over_ground(one, 0, 0.5, course, speed));
}

}  // namespace
}  // namespace winta::eval

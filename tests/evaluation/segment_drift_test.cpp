// KITTI segment drift against a planted 1 % scale error and a planted yaw-rate error.
#include "evaluation/segment_drift.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rotation.h"

namespace winta::eval {
namespace {

// Truth straight north-east at 1 m/s (yaw 45 deg), 150.5 s at 100 Hz (1 cm between poses, so a
// segment overshoots its length by at most 1 cm: 0.1 % of the shortest, 10 m).
std::vector<MatchedPose> straight(double scale, double yaw_rate_error_rad_s) {
  std::vector<MatchedPose> poses;
  const double yaw = 45.0 * kDegToRad;
  const Eigen::Vector3d dir(std::cos(yaw), std::sin(yaw), 0.0), p0_m(5.0, -3.0, 0.0);
  for (int k = 0; k <= 15050; ++k) {
    MatchedPose m;
    m.t_s = 0.01 * k;
    m.p_true_n_m = p0_m + dir * m.t_s;
    m.p_est_n_m = p0_m + scale * dir * m.t_s;
    m.q_true_n_b = quat_from_euler(0.0, 0.0, yaw);
    m.q_est_n_b = quat_from_euler(0.0, 0.0, yaw + yaw_rate_error_rad_s * m.t_s);
    m.has_attitude = true;
    poses.push_back(m);
  }
  return poses;
}

TEST(SegmentDrift, PerfectTrajectoryHasNoDrift) {
  const SegmentDrift d = segment_drift(straight(1.0, 0.0));
  EXPECT_GT(d.segments, 100);
  EXPECT_NEAR(d.translation_pct, 0.0, 1e-9);
  EXPECT_NEAR(d.rotation_deg_per_100m, 0.0, 1e-9);
}

TEST(SegmentDrift, OnePercentScaleErrorIsOnePercent) {
  const SegmentDrift d = segment_drift(straight(1.01, 0.0));
  // starts every 1 s over 150.5 m of path: L fits from the starts at s <= 150 - L [m]
  EXPECT_EQ(d.segments, 141 + 131 + 101 + 51);
  EXPECT_NEAR(d.translation_pct, 1.0, 2e-3);  // 1 % of the segment's true length (>= L by < 1 cm)
  EXPECT_GE(d.translation_pct, 1.0 - 1e-9);
  EXPECT_NEAR(d.rotation_deg_per_100m, 0.0, 1e-9);
}

TEST(SegmentDrift, YawRateErrorGivesItsRatePer100m) {
  // 0.01 deg/s at 1 m/s is 1 deg per 100 m of path
  const SegmentDrift d = segment_drift(straight(1.0, 0.01 * kDegToRad));
  EXPECT_NEAR(d.rotation_deg_per_100m, 1.0, 2e-3);
  EXPECT_GT(d.translation_pct, 0.0);  // the turned frame sees the truth's motion sideways
}

TEST(SegmentDrift, LengthsAndStepAreOptions) {
  SegmentDriftOptions o;
  o.lengths_m = {100.0};
  o.step_s = 10.0;
  const SegmentDrift d = segment_drift(straight(1.01, 0.0), o);
  EXPECT_EQ(d.segments, 6);  // starts at 0, 10, ..., 50 s
  EXPECT_NEAR(d.translation_pct, 1.0, 2e-4);
}

TEST(SegmentDrift, TooShortOrWithoutAttitudeIsNaN) {
  SegmentDriftOptions o;
  o.lengths_m = {500.0};
  const SegmentDrift d = segment_drift(straight(1.01, 0.0), o);
  EXPECT_EQ(d.segments, 0);
  EXPECT_TRUE(std::isnan(d.translation_pct));
  auto poses = straight(1.01, 0.0);
  for (auto& m : poses) m.has_attitude = false;
  EXPECT_TRUE(std::isnan(segment_drift(poses).rotation_deg_per_100m));
}

}  // namespace
}  // namespace winta::eval

// RPE against a planted constant yaw-rate error (closed form per delta) and evo's pairing.
#include "evaluation/relative_pose_error.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rotation.h"
#include "planted_trajectory.h"

namespace winta::eval {
namespace {

constexpr double kV_mps = 1.0;
constexpr double kH_s = 0.1;
constexpr double kOmega_rad_s = 1.0 * kDegToRad;  // planted yaw-rate error

// Truth: straight north at 1 m/s, level, yaw 0, 100 s at 10 Hz. Estimate: the same body
// velocity integrated with a yaw that drifts at omega: yaw = omega t, position on the circle of
// radius r = v / omega, p = r (sin(omega t), 1 - cos(omega t), 0).
std::vector<MatchedPose> yaw_drift(double omega_rad_s) {
  std::vector<MatchedPose> poses;
  const double r_m = kV_mps / omega_rad_s;
  for (int k = 0; k <= 1000; ++k) {
    MatchedPose m;
    m.t_s = k * kH_s;
    const double a = omega_rad_s * m.t_s;
    m.p_true_n_m = Eigen::Vector3d(kV_mps * m.t_s, 0.0, 0.0);
    m.p_est_n_m = r_m * Eigen::Vector3d(std::sin(a), 1.0 - std::cos(a), 0.0);
    m.q_est_n_b = quat_from_euler(0.0, 0.0, a);
    m.has_attitude = true;
    poses.push_back(m);
  }
  return poses;
}

// Over dt the estimate turns by theta = omega dt and moves along the chord r (sin theta,
// 1 - cos theta) of its own frame, the truth by (v dt, 0): E's translation is the difference.
PairError closed_form(double dt_s) {
  const double theta = kOmega_rad_s * dt_s, r_m = kV_mps / kOmega_rad_s;
  return {std::hypot(r_m * std::sin(theta) - kV_mps * dt_s, r_m * (1.0 - std::cos(theta))), theta};
}

TEST(RelativePoseError, PerfectTrajectoryHasZeroError) {
  const auto poses = fixtures::wiggly_truth();
  for (const RpeDelta d : {RpeDelta{10.0, DeltaUnit::Meters}, RpeDelta{1.0, DeltaUnit::Seconds}}) {
    const RelativePoseError rpe = relative_pose_error(poses, d);
    EXPECT_GT(rpe.translation_m.n, 3u);
    EXPECT_LT(rpe.translation_m.max, 1e-9);
    EXPECT_LT(rpe.rotation_deg.max, 1e-6);
  }
}

TEST(RelativePoseError, ConstantYawRateErrorPerTimeDelta) {
  const auto poses = yaw_drift(kOmega_rad_s);
  for (double dt_s : {1.0, 5.0}) {
    const RelativePoseError rpe = relative_pose_error(poses, {dt_s, DeltaUnit::Seconds});
    const PairError e = closed_form(dt_s);
    EXPECT_EQ(rpe.translation_m.n, static_cast<std::size_t>(std::lround(100.0 / dt_s)));
    EXPECT_NEAR(rpe.translation_m.rmse, e.translation_m, 1e-9);
    EXPECT_NEAR(rpe.translation_m.max, e.translation_m, 1e-9);
    EXPECT_NEAR(rpe.rotation_deg.rmse, e.rotation_rad * kRadToDeg, 1e-9);
    EXPECT_NEAR(rpe.rotation_deg.mean, e.rotation_rad * kRadToDeg, 1e-9);
  }
  // 1 s: 1 deg and 8.7 mm (mostly the sideways chord r (1 - cos theta))
  EXPECT_NEAR(closed_form(1.0).translation_m, 0.008727, 1e-6);
}

TEST(RelativePoseError, ConstantYawRateErrorPerDistanceDelta) {
  // The estimate's path is its chords, 2 r sin(omega h / 2) = 0.1 m less 1.3e-8 m each: a
  // 9.95 m delta takes every 100th pose (10 s), away from the rounding at exactly 10 m.
  const auto poses = yaw_drift(kOmega_rad_s);
  const auto pairs = rpe_pairs(poses, {9.95, DeltaUnit::Meters});
  ASSERT_EQ(pairs.size(), 9u);  // poses 100, 200, ..., 1000
  EXPECT_EQ(pairs.front(), PosePairIndices(100, 200));
  EXPECT_EQ(pairs.back(), PosePairIndices(900, 1000));
  const RelativePoseError rpe = relative_pose_error(poses, {9.95, DeltaUnit::Meters});
  const PairError e = closed_form(10.0);
  EXPECT_NEAR(rpe.translation_m.rmse, e.translation_m, 1e-9);
  EXPECT_NEAR(rpe.rotation_deg.rmse, 10.0, 1e-9);
  EXPECT_NEAR(e.translation_m, 0.8719, 1e-4);
}

TEST(RelativePoseError, PathPairsAreEvosConsecutivePairs) {
  // 1 m per pose: evo's filter_pairs_by_path takes a pose each time the path since the last one
  // reaches 2.5 m, the first 2.5 m from the start, and pairs neighbours
  std::vector<MatchedPose> poses(11);
  for (int k = 0; k <= 10; ++k) poses[k].p_est_n_m = Eigen::Vector3d(k, 0.0, 0.0);
  const auto pairs = rpe_pairs(poses, {2.5, DeltaUnit::Meters});
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0], PosePairIndices(3, 6));
  EXPECT_EQ(pairs[1], PosePairIndices(6, 9));
}

TEST(RelativePoseError, TimePairsFollowTheTimestamps) {
  // irregular stamps: each pair ends at the first pose at least 1 s after its start
  std::vector<MatchedPose> poses;
  for (double t : {0.0, 0.4, 1.0, 1.7, 2.1, 2.9, 3.2}) {
    MatchedPose m;
    m.t_s = t;
    poses.push_back(m);
  }
  const auto pairs = rpe_pairs(poses, {1.0, DeltaUnit::Seconds});
  ASSERT_EQ(pairs.size(), 3u);
  EXPECT_EQ(pairs[0], PosePairIndices(0, 2));
  EXPECT_EQ(pairs[1], PosePairIndices(2, 4));
  EXPECT_EQ(pairs[2], PosePairIndices(4, 6));
}

TEST(RelativePoseError, WithoutAttitudeOrPairsItIsNaN) {
  auto poses = yaw_drift(kOmega_rad_s);
  EXPECT_TRUE(std::isnan(relative_pose_error(poses, {500.0, DeltaUnit::Meters}).translation_m.rmse));
  for (auto& m : poses) m.has_attitude = false;
  const RelativePoseError rpe = relative_pose_error(poses, {1.0, DeltaUnit::Seconds});
  EXPECT_EQ(rpe.translation_m.n, 0u);
  EXPECT_TRUE(std::isnan(rpe.rotation_deg.rmse));
}

}  // namespace
}  // namespace winta::eval

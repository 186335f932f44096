// Matching the estimate to the truth, and the time grid shared by RPE and the KITTI segments.
#include "evaluation/matched_poses.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace winta::eval {
namespace {

TruthTrajectory line_truth() {
  TruthTrajectory t;
  for (int k = 0; k <= 100; ++k) {
    TruthSample s;
    s.t_s = 0.1 * k;
    s.p_n_m = Eigen::Vector3d(s.t_s, 0.0, 0.0);
    t.samples.push_back(s);
  }
  return t;
}

TEST(MatchedPoses, TruthIsInterpolatedAtTheEstimateTimesInsideItsSpanOnly) {
  Trajectory est;
  for (double t : {-1.0, 0.05, 2.25, 9.95, 10.5}) {
    PoseSample s;
    s.t_s = t;
    s.p_n_m = Eigen::Vector3d(t + 1.0, 0.0, 0.0);
    est.samples.push_back(s);
  }
  const auto poses = match_poses(est, line_truth());
  ASSERT_EQ(poses.size(), 3u);
  EXPECT_NEAR(poses[1].p_true_n_m.x(), 2.25, 1e-12);
  EXPECT_NEAR(poses[1].p_est_n_m.x(), 3.25, 1e-12);
  EXPECT_TRUE(all_have_attitude(poses));
}

TEST(MatchedPoses, NonFiniteSamplesAreLeftOut) {
  Trajectory est;
  for (int k = 0; k < 5; ++k) {
    PoseSample s;
    s.t_s = k;
    est.samples.push_back(s);
  }
  est.samples[1].p_n_m.x() = std::numeric_limits<double>::quiet_NaN();
  est.samples[3].q_n_b.coeffs()(0) = std::numeric_limits<double>::infinity();
  est.samples[4].t_s = std::numeric_limits<double>::quiet_NaN();
  const auto poses = match_poses(est, line_truth());
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_EQ(poses[1].t_s, 2.0);
  est.samples[0].has_attitude = false;
  EXPECT_FALSE(all_have_attitude(match_poses(est, line_truth())));
  EXPECT_FALSE(all_have_attitude({}));
}

TEST(MatchedPoses, IndicesEveryStepOnAGridAndOffIt) {
  std::vector<MatchedPose> grid(31);
  for (int k = 0; k <= 30; ++k) grid[k].t_s = 0.1 * k;  // 0.1 * k is not exact in binary
  EXPECT_EQ(indices_every(grid, 1.0), (std::vector<std::size_t>{0, 10, 20, 30}));
  std::vector<MatchedPose> odd(4);
  odd[1].t_s = 0.6;
  odd[2].t_s = 1.1;
  odd[3].t_s = 1.5;
  EXPECT_EQ(indices_every(odd, 0.5), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_TRUE(indices_every({}, 1.0).empty());
}

}  // namespace
}  // namespace winta::eval

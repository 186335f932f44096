// APE (translation part) against planted errors with closed-form answers.
#include "evaluation/absolute_pose_error.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planted_trajectory.h"

namespace winta::eval {
namespace {

using fixtures::planted;
using fixtures::rot;
using fixtures::wiggly_truth;

constexpr Alignment kAll[] = {Alignment::None, Alignment::SE3, Alignment::Sim3, Alignment::PositionYaw};

// rms over the poses of |p_true - mean(p_true)|
double rms_spread_m(const std::vector<MatchedPose>& poses) {
  const Eigen::Matrix3Xd p = true_positions(poses);
  return std::sqrt((p.colwise() - p.rowwise().mean()).squaredNorm() / static_cast<double>(p.cols()));
}

TEST(AbsolutePoseError, PerfectEstimateHasNoErrorUnderAnyAlignment) {
  const auto poses = wiggly_truth();
  for (Alignment a : kAll) {
    const AbsolutePoseError ape = absolute_pose_error(poses, a);
    EXPECT_EQ(ape.translation_m.n, poses.size());
    EXPECT_LT(ape.translation_m.max, 1e-9);
  }
}

TEST(AbsolutePoseError, WithoutAlignmentAConstantOffsetIsItsLength) {
  const Eigen::Vector3d d_m(3.0, -4.0, 12.0);  // |d| = 13
  const auto poses = planted(wiggly_truth(), 1.0, Eigen::Matrix3d::Identity(), d_m);
  const AbsolutePoseError ape = absolute_pose_error(poses, Alignment::None);
  EXPECT_NEAR(ape.translation_m.rmse, 13.0, 1e-9);
  EXPECT_NEAR(ape.translation_m.mean, 13.0, 1e-9);
  EXPECT_NEAR(ape.translation_m.median, 13.0, 1e-9);
  EXPECT_NEAR(ape.translation_m.max, 13.0, 1e-9);
  // every alignment removes a pure offset
  for (Alignment a : {Alignment::SE3, Alignment::Sim3, Alignment::PositionYaw})
    EXPECT_LT(absolute_pose_error(poses, a).translation_m.max, 1e-9);
}

TEST(AbsolutePoseError, Se3AndSim3RemoveAPlantedRigidTransform) {
  const Eigen::Matrix3d R = rot(0.2, -0.1, 0.7);
  const Eigen::Vector3d t_m(12.0, -7.0, 3.0);
  const auto poses = planted(wiggly_truth(), 1.0, R, t_m);
  EXPECT_LT(absolute_pose_error(poses, Alignment::SE3).translation_m.rmse, 1e-9);
  const AbsolutePoseError sim3 = absolute_pose_error(poses, Alignment::Sim3);
  EXPECT_LT(sim3.translation_m.rmse, 1e-9);
  EXPECT_NEAR(sim3.alignment.scale, 1.0, 1e-12);
  // unaligned: the error of pose i is |R p_i + t - p_i|
  double sum_sq = 0.0;
  for (const auto& m : poses) sum_sq += (R * m.p_true_n_m + t_m - m.p_true_n_m).squaredNorm();
  EXPECT_NEAR(absolute_pose_error(poses, Alignment::None).translation_m.rmse,
              std::sqrt(sum_sq / static_cast<double>(poses.size())), 1e-9);
}

TEST(AbsolutePoseError, Sim3RemovesAPlantedScaleThatSe3Leaves) {
  const auto poses = planted(wiggly_truth(), 1.05, rot(0.0, 0.0, 0.4), Eigen::Vector3d(5.0, 1.0, -2.0));
  const AbsolutePoseError sim3 = absolute_pose_error(poses, Alignment::Sim3);
  EXPECT_NEAR(sim3.alignment.scale, 1.0 / 1.05, 1e-9);
  EXPECT_LT(sim3.translation_m.rmse, 1e-9);
  // SE(3): the best rotation undoes R (sum y^T R x is largest there for y = x / 1.05 centred), so
  // each centred position keeps 5 % of its length: rmse = 0.05 * rms spread
  const AbsolutePoseError se3 = absolute_pose_error(poses, Alignment::SE3);
  EXPECT_NEAR(se3.translation_m.rmse, 0.05 * rms_spread_m(poses), 1e-9);
}

TEST(AbsolutePoseError, FourDofRemovesYawAndTranslationButNotRollOrPitch) {
  const Eigen::Vector3d t_m(-8.0, 6.0, 1.5);
  const auto yawed = planted(wiggly_truth(), 1.0, rot(0.0, 0.0, 1.2), t_m);
  EXPECT_LT(absolute_pose_error(yawed, Alignment::PositionYaw).translation_m.rmse, 1e-9);
  const auto tilted = planted(wiggly_truth(), 1.0, rot(0.05, 0.08, 1.2), t_m);
  EXPECT_GT(absolute_pose_error(tilted, Alignment::PositionYaw).translation_m.rmse, 0.1);
  EXPECT_LT(absolute_pose_error(tilted, Alignment::SE3).translation_m.rmse, 1e-9);
}

TEST(AbsolutePoseError, FourDofResidualOfARollOnAStraightLineIsClosedForm) {
  // truth along east, e_k in [-50, 50] m; estimate rolled by phi about north: (0, e cos phi, e sin phi).
  // The horizontal cross-covariance has B = 0, so yaw = 0 and t = 0; each pose keeps
  // |e| |(0, cos phi - 1, sin phi)| = 2 |e| sin(phi / 2).
  const double phi = 0.1;
  std::vector<MatchedPose> poses;
  double sum_sq = 0.0;
  for (int k = -500; k <= 500; ++k) {
    MatchedPose m;
    m.t_s = 0.1 * (k + 500);
    const double e = 0.1 * k;
    m.p_true_n_m = Eigen::Vector3d(0.0, e, 0.0);
    m.p_est_n_m = Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()) * m.p_true_n_m;
    sum_sq += e * e;
    poses.push_back(m);
  }
  const double rms_e = std::sqrt(sum_sq / static_cast<double>(poses.size()));
  const AbsolutePoseError ape = absolute_pose_error(poses, Alignment::PositionYaw);
  EXPECT_NEAR(ape.translation_m.rmse, 2.0 * std::sin(phi / 2.0) * rms_e, 1e-9);
  EXPECT_NEAR(ape.translation_m.max, 2.0 * std::sin(phi / 2.0) * 50.0, 1e-9);
}

TEST(AbsolutePoseError, UndeterminedAlignmentGivesNaN) {
  const auto two = wiggly_truth(2);
  EXPECT_TRUE(std::isnan(absolute_pose_error(two, Alignment::SE3).translation_m.rmse));
  EXPECT_EQ(absolute_pose_error(two, Alignment::SE3).translation_m.n, 0u);
  EXPECT_EQ(absolute_pose_error(two, Alignment::None).translation_m.n, 2u);
  EXPECT_TRUE(std::isnan(absolute_pose_error({}, Alignment::None).translation_m.rmse));
}

}  // namespace
}  // namespace winta::eval

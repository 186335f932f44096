// Alignment against planted transforms: the fit must return the inverse of what was planted.
#include "evaluation/trajectory_alignment.h"

#include <gtest/gtest.h>

#include "planted_trajectory.h"

namespace winta::eval {
namespace {

using fixtures::planted;
using fixtures::rot;
using fixtures::wiggly_truth;

const Eigen::Matrix3d kR = rot(0.2, -0.1, 0.7);
const Eigen::Vector3d kT_m(12.0, -7.0, 3.0);

TEST(TrajectoryAlignment, Se3ReturnsTheInverseOfAPlantedRigidTransform) {
  const auto poses = planted(wiggly_truth(), 1.0, kR, kT_m);
  const AlignmentTransform T = align_trajectory(estimated_positions(poses), true_positions(poses), Alignment::SE3);
  ASSERT_TRUE(T.valid);
  // p_true = R^T (p_est - t)
  EXPECT_LT((T.R_n_e - kR.transpose()).norm(), 1e-9);
  EXPECT_LT((T.t_n_m + kR.transpose() * kT_m).norm(), 1e-9);
  EXPECT_DOUBLE_EQ(T.scale, 1.0);
}

TEST(TrajectoryAlignment, Sim3FindsAPlantedScale) {
  const auto poses = planted(wiggly_truth(), 1.05, kR, kT_m);
  const AlignmentTransform T = align_trajectory(estimated_positions(poses), true_positions(poses), Alignment::Sim3);
  ASSERT_TRUE(T.valid);
  EXPECT_NEAR(T.scale, 1.0 / 1.05, 1e-9);  // evo's "scale correction"
  EXPECT_LT((T.R_n_e - kR.transpose()).norm(), 1e-9);
  EXPECT_LT((T.t_n_m + kR.transpose() * kT_m / 1.05).norm(), 1e-9);
}

TEST(TrajectoryAlignment, PositionYawFindsAPlantedYawAndTranslation) {
  const auto poses = planted(wiggly_truth(), 1.0, rot(0.0, 0.0, -2.5), kT_m);
  const AlignmentTransform T =
      align_trajectory(estimated_positions(poses), true_positions(poses), Alignment::PositionYaw);
  ASSERT_TRUE(T.valid);
  EXPECT_LT((T.R_n_e - rot(0.0, 0.0, 2.5)).norm(), 1e-9);  // about the vertical axis only
  EXPECT_LT((T.t_n_m + rot(0.0, 0.0, 2.5) * kT_m).norm(), 1e-9);
  EXPECT_DOUBLE_EQ(T.scale, 1.0);
}

TEST(TrajectoryAlignment, PositionYawNeverTiltsEvenWhenATiltWasPlanted) {
  const auto poses = planted(wiggly_truth(), 1.0, rot(0.1, 0.05, 0.3), kT_m);
  const AlignmentTransform T =
      align_trajectory(estimated_positions(poses), true_positions(poses), Alignment::PositionYaw);
  ASSERT_TRUE(T.valid);
  EXPECT_NEAR(T.R_n_e(2, 2), 1.0, 1e-12);
  EXPECT_NEAR(T.R_n_e.col(2).head<2>().norm(), 0.0, 1e-12);
}

TEST(TrajectoryAlignment, NoneIsTheIdentity) {
  const auto poses = planted(wiggly_truth(), 1.05, kR, kT_m);
  const AlignmentTransform T = align_trajectory(estimated_positions(poses), true_positions(poses), Alignment::None);
  EXPECT_TRUE(T.valid);
  EXPECT_EQ(T.R_n_e, Eigen::Matrix3d::Identity());
  EXPECT_EQ(T.t_n_m, Eigen::Vector3d::Zero());
  EXPECT_EQ(T.scale, 1.0);
}

TEST(TrajectoryAlignment, UndeterminedFitsAreInvalid) {
  const auto two = wiggly_truth(2);
  for (Alignment a : {Alignment::SE3, Alignment::Sim3, Alignment::PositionYaw})
    EXPECT_FALSE(align_trajectory(estimated_positions(two), true_positions(two), a).valid);
  // standing still: the positions do not determine a rotation
  auto still = wiggly_truth(50);
  for (auto& m : still) m.p_est_n_m = m.p_true_n_m = Eigen::Vector3d(1.0, 2.0, 3.0);
  for (Alignment a : {Alignment::SE3, Alignment::Sim3, Alignment::PositionYaw})
    EXPECT_FALSE(align_trajectory(estimated_positions(still), true_positions(still), a).valid);
  // one straight line: the rotation about it is free (evo: "Degenerate covariance rank"); the
  // yaw of a horizontal line is not
  auto line = wiggly_truth(50);
  for (auto& m : line) m.p_est_n_m = m.p_true_n_m = Eigen::Vector3d(m.t_s, 2.0 * m.t_s, 0.0);
  EXPECT_FALSE(align_trajectory(estimated_positions(line), true_positions(line), Alignment::SE3).valid);
  EXPECT_FALSE(align_trajectory(estimated_positions(line), true_positions(line), Alignment::Sim3).valid);
  EXPECT_TRUE(align_trajectory(estimated_positions(line), true_positions(line), Alignment::PositionYaw).valid);
}

}  // namespace
}  // namespace winta::eval

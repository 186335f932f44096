// The evo-style keys as evaluate_trajectory registers them beside the unaligned metrics.
#include "evaluation/trajectory_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rotation.h"
#include "evaluation/metrics.h"

namespace winta::eval {
namespace {

// Truth: 1 m/s north for 100 s at 8 Hz, level; the estimate 2 m east of it and 1.05 times as far
// north (both about the start).
struct PlantedRun {
  TruthTrajectory truth;
  Trajectory est;
};
PlantedRun offset_run(bool attitude) {
  PlantedRun r;
  for (int k = 0; k <= 800; ++k) {
    TruthSample g;
    g.t_s = 0.125 * k;
    g.p_n_m = Eigen::Vector3d(g.t_s, 0.0, 0.0);
    r.truth.samples.push_back(g);
    PoseSample s;
    s.t_s = g.t_s;
    s.p_n_m = Eigen::Vector3d(1.05 * g.t_s, 2.0, 0.0);
    s.has_attitude = attitude;
    r.est.samples.push_back(s);
  }
  return r;
}

const char* const kApeKeys[] = {"ape_none_rmse_m", "ape_none_mean_m", "ape_none_median_m", "ape_none_max_m",
                                "ape_se3_rmse_m",  "ape_se3_mean_m",  "ape_se3_median_m",  "ape_se3_max_m",
                                "ape_sim3_rmse_m", "ape_sim3_mean_m", "ape_sim3_median_m", "ape_sim3_max_m",
                                "ape_4dof_rmse_m", "ape_4dof_mean_m", "ape_4dof_median_m", "ape_4dof_max_m",
                                "ape_sim3_scale"};
const char* const kAttitudeKeys[] = {"rpe_10m_trans_rmse_m", "rpe_10m_trans_mean_m", "rpe_10m_rot_rmse_deg",
                                     "rpe_10m_rot_mean_deg", "rpe_1s_trans_rmse_m",  "rpe_1s_trans_mean_m",
                                     "rpe_1s_rot_rmse_deg",  "rpe_1s_rot_mean_deg",  "kitti_drift_pct",
                                     "kitti_rot_deg_per_100m"};

TEST(TrajectoryMetrics, KeysOfAnAttitudeMethodAndTheirValues) {
  const PlantedRun r = offset_run(true);
  const MethodMetrics m = evaluate_trajectory(r.est, r.truth, {});
  for (const char* k : kApeKeys) EXPECT_EQ(m.values.count(k), 1u) << k;
  for (const char* k : kAttitudeKeys) EXPECT_EQ(m.values.count(k), 1u) << k;
  // no alignment: the same errors as the unaligned position RMSE
  EXPECT_NEAR(m.values.at("ape_none_rmse_m"), m.values.at("position_rmse_m"), 1e-9);
  EXPECT_NEAR(m.values.at("ape_none_max_m"), m.values.at("max_position_error_m"), 1e-12);
  // one straight line: the rotation about it is free, evo refuses the Umeyama fit and so does this
  EXPECT_TRUE(std::isnan(m.values.at("ape_se3_rmse_m")));
  EXPECT_TRUE(std::isnan(m.values.at("ape_sim3_scale")));
  // 4-DoF is determined (the line's horizontal direction) and keeps 5 % of each |x_k - x_mean|,
  // x_k = h k (k = 0..N-1, N = 801, h = 0.125 m) with variance h^2 (N^2 - 1) / 12
  EXPECT_NEAR(m.values.at("ape_4dof_rmse_m"), 0.05 * 0.125 * std::sqrt((801.0 * 801.0 - 1.0) / 12.0), 1e-9);
  EXPECT_NEAR(m.values.at("kitti_drift_pct"), 5.0, 0.1);
  EXPECT_NEAR(m.values.at("rpe_1s_trans_rmse_m"), 0.05, 1e-9);  // 1 m/s, 5 % too far, level, yaw 0
  EXPECT_NEAR(m.values.at("rpe_1s_rot_rmse_deg"), 0.0, 1e-9);
}

TEST(TrajectoryMetrics, AlignedKeysOfATurningRun) {
  // L-shaped truth (50 m north, then 50 m east); the estimate 1.05 times as large and shifted
  PlantedRun r = offset_run(true);
  for (std::size_t k = 0; k < r.truth.samples.size(); ++k) {
    const double s_m = r.truth.samples[k].t_s;
    const Eigen::Vector3d p = s_m <= 50.0 ? Eigen::Vector3d(s_m, 0.0, 0.0) : Eigen::Vector3d(50.0, s_m - 50.0, 0.0);
    r.truth.samples[k].p_n_m = p;
    r.est.samples[k].p_n_m = 1.05 * p + Eigen::Vector3d(0.0, 2.0, 0.0);
  }
  const MethodMetrics m = evaluate_trajectory(r.est, r.truth, {});
  EXPECT_NEAR(m.values.at("ape_sim3_scale"), 1.0 / 1.05, 1e-9);
  EXPECT_LT(m.values.at("ape_sim3_rmse_m"), 1e-9);
  // SE(3) and 4-DoF keep 5 % of each |p_i - p_mean|
  double sum_sq = 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& g : r.truth.samples) mean += g.p_n_m / static_cast<double>(r.truth.samples.size());
  for (const auto& g : r.truth.samples) sum_sq += (g.p_n_m - mean).squaredNorm();
  const double rms_spread_m = std::sqrt(sum_sq / static_cast<double>(r.truth.samples.size()));
  EXPECT_NEAR(m.values.at("ape_se3_rmse_m"), 0.05 * rms_spread_m, 1e-9);
  EXPECT_NEAR(m.values.at("ape_4dof_rmse_m"), 0.05 * rms_spread_m, 1e-9);
}

TEST(TrajectoryMetrics, PositionOnlyMethodsHaveApeButNoRelativeKeys) {
  const PlantedRun r = offset_run(false);
  const MethodMetrics m = evaluate_trajectory(r.est, r.truth, {});
  for (const char* k : kApeKeys) EXPECT_EQ(m.values.count(k), 1u) << k;
  for (const char* k : kAttitudeKeys) EXPECT_EQ(m.values.count(k), 0u) << k;
}

TEST(TrajectoryMetrics, RpeKeyPrefixes) {
  EXPECT_EQ(rpe_key_prefix({10.0, DeltaUnit::Meters}), "rpe_10m_");
  EXPECT_EQ(rpe_key_prefix({100.0, DeltaUnit::Meters}), "rpe_100m_");
  EXPECT_EQ(rpe_key_prefix({1.0, DeltaUnit::Seconds}), "rpe_1s_");
  EXPECT_EQ(rpe_key_prefix({0.5, DeltaUnit::Seconds}), "rpe_0p5s_");
}

TEST(TrajectoryMetrics, OptionsAreValidated) {
  TrajectoryMetricsOptions o;
  EXPECT_TRUE(o.validate().empty());
  o.rpe_deltas.push_back({0.0, DeltaUnit::Seconds});
  o.segments.step_s = -1.0;
  EXPECT_EQ(o.validate().size(), 2u);
  EvaluationOptions e;
  e.trajectory = o;
  EXPECT_EQ(e.validate().size(), 2u);
}

}  // namespace
}  // namespace winta::eval

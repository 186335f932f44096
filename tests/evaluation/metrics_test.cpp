// Metrics against hand-computed values on a synthetic straight drive (no simulator needed).
#include "evaluation/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "core/rotation.h"

namespace winta::eval {
namespace {

constexpr double kDt = 0.125;  // exact in binary, so window boundaries fall on samples exactly
constexpr int kN = 801;        // 0 .. 100 s

// Truth: 1 m/s north, yaw = yaw0.
TruthTrajectory make_truth(double yaw0_rad = 0.0) {
  TruthTrajectory t;
  for (int i = 0; i < kN; ++i) {
    TruthSample s;
    s.t_s = i * kDt;
    s.p_n_m = Eigen::Vector3d(s.t_s, 0.0, 0.0);
    s.v_n_mps = Eigen::Vector3d(1.0, 0.0, 0.0);
    s.q_n_b = quat_from_euler(0.0, 0.0, yaw0_rad);
    t.samples.push_back(s);
  }
  return t;
}

// Estimate = truth + position offset(t) and heading error(t) [deg].
Trajectory make_est(const TruthTrajectory& truth, const std::function<Eigen::Vector3d(double)>& dp,
                    const std::function<double(double)>& dyaw_deg, bool attitude = true) {
  Trajectory e;
  e.method = "test";
  for (const TruthSample& g : truth.samples) {
    PoseSample s;
    s.t_s = g.t_s;
    s.p_n_m = g.p_n_m + dp(g.t_s);
    const double yaw = yaw_from_quat(g.q_n_b) + dyaw_deg(g.t_s) * kDegToRad;
    s.q_n_b = quat_from_euler(0.0, 0.0, yaw);
    s.has_attitude = attitude;
    e.samples.push_back(s);
  }
  return e;
}

const auto kZeroP = [](double) { return Eigen::Vector3d::Zero().eval(); };
const auto kZeroYaw = [](double) { return 0.0; };

TEST(Metrics, HeadingErrorWrapsAroundPlusMinus180) {
  // truth 179.9 deg, estimate -179.9 deg: the error is 0.2 deg, not 359.8 deg
  const TruthTrajectory truth = make_truth(179.9 * kDegToRad);
  const Trajectory est = make_est(truth, kZeroP, [](double) { return 0.2; });
  // the estimate's yaw went through +180 and came out at -179.9
  EXPECT_NEAR(yaw_from_quat(est.samples[0].q_n_b) * kRadToDeg, -179.9, 1e-9);
  const MethodMetrics m = evaluate_trajectory(est, truth, {});
  EXPECT_NEAR(m.values.at("heading_rmse_deg"), 0.2, 1e-9);
  EXPECT_NEAR(m.values.at("max_heading_error_deg"), 0.2, 1e-9);
  EXPECT_NEAR(m.values.at("roll_rmse_deg"), 0.0, 1e-9);
  EXPECT_FALSE(m.failed);
}

TEST(Metrics, PositionRmse3dAnd2d) {
  const TruthTrajectory truth = make_truth();
  const Trajectory est = make_est(truth, [](double) { return Eigen::Vector3d(3.0, 4.0, 12.0); }, kZeroYaw);
  const MethodMetrics m = evaluate_trajectory(est, truth, {});
  EXPECT_NEAR(m.values.at("position_rmse_m"), 13.0, 1e-9);
  EXPECT_NEAR(m.values.at("position_rmse_2d_m"), 5.0, 1e-9);
  EXPECT_NEAR(m.values.at("max_position_error_m"), 13.0, 1e-9);
  EXPECT_EQ(m.values.at("num_samples"), kN);
  EXPECT_EQ(m.values.at("failed"), 0.0);
}

TEST(Metrics, ConvergenceTimesPerThreshold) {
  const TruthTrajectory truth = make_truth();
  // 2 deg before 5 s, 0.3 deg until 10 s, 0.05 deg afterwards
  const auto err = [](double t) { return t < 5.0 ? 2.0 : (t < 10.0 ? 0.3 : 0.05); };
  EvaluationContext ctx;
  ctx.motion_onset_s = 1.0;
  const MethodMetrics m = evaluate_trajectory(make_est(truth, kZeroP, err), truth, ctx);
  EXPECT_NEAR(m.values.at("convergence_time_1_s"), 4.0, 1e-12);    // 5 - onset
  EXPECT_NEAR(m.values.at("convergence_time_0p5_s"), 4.0, 1e-12);
  EXPECT_NEAR(m.values.at("convergence_time_s"), 9.0, 1e-12);      // 10 - onset
  EXPECT_EQ(m.values.at("converged"), 1.0);

  // one late spike above 0.1 deg at t = 20 s moves the 0.1 deg time behind it
  const auto spike = [&](double t) { return t == 20.0 ? 0.2 : err(t); };
  const MethodMetrics s = evaluate_trajectory(make_est(truth, kZeroP, spike), truth, ctx);
  EXPECT_NEAR(s.values.at("convergence_time_s"), 20.125 - 1.0, 1e-12);
  EXPECT_NEAR(s.values.at("convergence_time_1_s"), 4.0, 1e-12);

  // still above 0.1 deg at the end: never converged
  const auto late = [&](double t) { return t >= 99.0 ? 0.2 : err(t); };
  const MethodMetrics n = evaluate_trajectory(make_est(truth, kZeroP, late), truth, ctx);
  EXPECT_TRUE(std::isnan(n.values.at("convergence_time_s")));
  EXPECT_EQ(n.values.at("converged"), 0.0);
  EXPECT_EQ(n.values.at("converged_0p5"), 1.0);
}

TEST(Metrics, ConvergenceStopsAtFirstOutage) {
  const TruthTrajectory truth = make_truth();
  // converged at 10 s, drifts above 0.1 deg inside the outage from 50 s: still converged
  const auto err = [](double t) { return t < 10.0 ? 1.0 : (t < 50.0 ? 0.0 : 0.5); };
  EvaluationContext ctx;
  ctx.gnss_outages_s = {{50.0, 60.0}};
  const MethodMetrics m = evaluate_trajectory(make_est(truth, kZeroP, err), truth, ctx);
  EXPECT_NEAR(m.values.at("convergence_time_s"), 10.0, 1e-12);
}

TEST(Metrics, StartupWindow) {
  const TruthTrajectory truth = make_truth();
  EvaluationContext ctx;
  ctx.motion_onset_s = 10.0;  // startup = [10, 30)
  const auto err = [](double t) { return t >= 10.0 && t < 30.0 ? 1.0 : 0.0; };
  const auto dp = [](double t) { return Eigen::Vector3d(t >= 10.0 && t < 30.0 ? 0.5 : 0.0, 0.0, 0.0); };
  const MethodMetrics m = evaluate_trajectory(make_est(truth, dp, err), truth, ctx);
  EXPECT_NEAR(m.values.at("startup_heading_rmse_deg"), 1.0, 1e-9);
  EXPECT_NEAR(m.values.at("startup_position_rmse_m"), 0.5, 1e-12);
  // whole run: 160 of 801 samples at 1 deg
  EXPECT_NEAR(m.values.at("heading_rmse_deg"), std::sqrt(160.0 / 801.0), 1e-9);
}

TEST(Metrics, RecoveryWindowsDriftAndJump) {
  const TruthTrajectory truth = make_truth();
  EvaluationContext ctx;
  ctx.gnss_outages_s = {{30.0, 40.0}, {70.0, 80.0}};
  // heading error 1 deg in the first 10 s after the first recovery; 2 m north offset during
  // the first outage that vanishes at the first GNSS epoch (a 2 m jump)
  const auto err = [](double t) { return t >= 40.0 && t < 50.0 ? 1.0 : 0.0; };
  const auto dp = [](double t) { return Eigen::Vector3d(t >= 30.0 && t < 40.0 ? 2.0 : 0.0, 0.0, 0.0); };
  const MethodMetrics m = evaluate_trajectory(make_est(truth, dp, err), truth, ctx);
  const auto& v = m.values;
  // window 1 = [40, 70): 240 samples, 80 at 1 deg; window 2 = [80, 100]: 161 samples at 0
  EXPECT_NEAR(v.at("recovery_1_heading_rmse_deg"), std::sqrt(80.0 / 240.0), 1e-9);
  EXPECT_NEAR(v.at("recovery_2_heading_rmse_deg"), 0.0, 1e-9);
  EXPECT_NEAR(v.at("recovery_heading_rmse_deg"), std::sqrt(80.0 / 401.0), 1e-9);
  EXPECT_NEAR(v.at("recovery_position_rmse_m"), 0.0, 1e-12);
  // drift: 80 samples at 2 m inside [30, 40), 80 at 0 inside [70, 80)
  EXPECT_NEAR(v.at("outage_max_drift_m"), 2.0, 1e-12);
  EXPECT_NEAR(v.at("outage_rms_drift_m"), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(v.at("recovery_1_position_jump_m"), 2.0, 1e-9);
  EXPECT_NEAR(v.at("recovery_2_position_jump_m"), 0.0, 1e-9);
  EXPECT_NEAR(v.at("recovery_position_jump_m"), 2.0, 1e-9);
}

TEST(Metrics, RecoveryWindowClippedByNextOutage) {
  const TruthTrajectory truth = make_truth();
  EvaluationContext ctx;
  ctx.gnss_outages_s = {{50.0, 60.0}, {30.0, 40.0}};  // unsorted on purpose; window 1 = [40, 50) only
  const auto err = [](double t) { return t >= 50.0 && t < 70.0 ? 3.0 : 0.0; };
  const MethodMetrics m = evaluate_trajectory(make_est(truth, kZeroP, err), truth, ctx);
  EXPECT_NEAR(m.values.at("recovery_1_heading_rmse_deg"), 0.0, 1e-12);
  // window 2 = [60, 90): 80 of 240 samples at 3 deg
  EXPECT_NEAR(m.values.at("recovery_2_heading_rmse_deg"), 3.0 * std::sqrt(80.0 / 240.0), 1e-9);
}

TEST(Metrics, NeesFromCovariances) {
  const TruthTrajectory truth = make_truth();
  Trajectory est = make_est(truth, [](double) { return Eigen::Vector3d(2.0, 2.0, 2.0); }, [](double) { return 0.5; });
  for (auto& s : est.samples) {
    s.has_covariance = true;
    s.cov_attitude_rad2 = Eigen::Vector3d(1e-4, 1e-4, std::pow(0.5 * kDegToRad, 2)).asDiagonal();
    s.cov_position_m2 = 4.0 * Eigen::Matrix3d::Identity();
  }
  const MethodMetrics m = evaluate_trajectory(est, truth, {});
  EXPECT_NEAR(m.values.at("heading_nees_mean"), 1.0, 1e-9);
  EXPECT_NEAR(m.values.at("position_nees_mean"), 3.0, 1e-12);
  // without covariances the NEES keys are absent
  const MethodMetrics n = evaluate_trajectory(make_est(truth, kZeroP, kZeroYaw), truth, {});
  EXPECT_EQ(n.values.count("heading_nees_mean"), 0u);
  EXPECT_EQ(n.values.count("position_nees_mean"), 0u);
}

TEST(Metrics, PositionOnlyMethodHasNoAttitudeKeys) {
  const TruthTrajectory truth = make_truth();
  EvaluationContext ctx;
  ctx.gnss_outages_s = {{30.0, 40.0}};
  const MethodMetrics m = evaluate_trajectory(make_est(truth, kZeroP, kZeroYaw, false), truth, ctx);
  for (const char* key : {"heading_rmse_deg", "roll_rmse_deg", "pitch_rmse_deg", "startup_heading_rmse_deg",
                          "recovery_heading_rmse_deg", "convergence_time_s", "converged", "max_heading_error_deg"}) {
    EXPECT_EQ(m.values.count(key), 0u) << key;
  }
  EXPECT_EQ(m.values.count("position_rmse_m"), 1u);
  EXPECT_EQ(m.values.count("recovery_position_rmse_m"), 1u);
  EXPECT_FALSE(m.failed);
}

TEST(Metrics, FailureOnNanAndDivergence) {
  const TruthTrajectory truth = make_truth();
  Trajectory nan_est = make_est(truth, kZeroP, kZeroYaw);
  nan_est.samples[100].p_n_m.x() = std::numeric_limits<double>::quiet_NaN();
  const MethodMetrics a = evaluate_trajectory(nan_est, truth, {});
  EXPECT_TRUE(a.failed);
  EXPECT_EQ(a.failure_reason.rfind("nan:", 0), 0u) << a.failure_reason;
  EXPECT_EQ(a.values.at("failed"), 1.0);

  const auto far = [](double t) { return Eigen::Vector3d(t > 50.0 ? 1500.0 : 0.0, 0.0, 0.0); };
  const MethodMetrics b = evaluate_trajectory(make_est(truth, far, kZeroYaw), truth, {});
  EXPECT_TRUE(b.failed);
  EXPECT_EQ(b.failure_reason.rfind("diverged:", 0), 0u) << b.failure_reason;

  Trajectory nan_q = make_est(truth, kZeroP, kZeroYaw);
  nan_q.samples[5].q_n_b.w() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(evaluate_trajectory(nan_q, truth, {}).failed);

  const MethodMetrics empty = evaluate_trajectory(Trajectory{}, truth, {});
  EXPECT_TRUE(empty.failed);
}

TEST(Metrics, SamplesOutsideTruthSpanAreIgnored) {
  const TruthTrajectory truth = make_truth();
  Trajectory est = make_est(truth, kZeroP, kZeroYaw);
  PoseSample late = est.samples.back();
  late.t_s = 200.0;
  late.p_n_m = Eigen::Vector3d(1e6, 0, 0);  // would be a huge error if truth were clamped
  est.samples.push_back(late);
  const MethodMetrics m = evaluate_trajectory(est, truth, {});
  EXPECT_FALSE(m.failed);
  EXPECT_EQ(m.values.at("num_samples"), kN);
}

TEST(Metrics, OptionsValidateNamesBadFields) {
  EvaluationOptions o;
  EXPECT_TRUE(o.validate().empty());
  o.startup_window_s = 0.0;
  o.divergence_position_m = -1.0;
  const auto bad = o.validate();
  ASSERT_EQ(bad.size(), 2u);
  EXPECT_NE(bad[0].find("startup_window_s"), std::string::npos);
  EXPECT_NE(bad[1].find("divergence_position_m"), std::string::npos);
}

}  // namespace
}  // namespace winta::eval

#include "evaluation/run_evaluation.h"

namespace winta::eval {
namespace {

TEST(RunEvaluation, ADivergedMethodMakesTheRunFailedAndKeepsEveryMethodsMetrics) {
  // What `winta mc` writes (app::to_run_record is run_record over the run's methods).
  const TruthTrajectory truth = make_truth();
  const MethodMetrics good = evaluate_trajectory(make_est(truth, kZeroP, kZeroYaw), truth, {});
  const MethodMetrics bad =
      evaluate_trajectory(make_est(truth, [](double) { return Eigen::Vector3d(5000.0, 0.0, 0.0); }, kZeroYaw), truth, {});
  ASSERT_FALSE(good.failed);
  ASSERT_TRUE(bad.failed);
  const RunRecord r = run_record(4, 99, {{"winta_gil", good}, {"gnss_ins", bad}});
  EXPECT_EQ(r.run, 4u);
  EXPECT_EQ(r.seed, 99u);
  EXPECT_EQ(r.status, "failed");
  EXPECT_EQ(r.reason.rfind("methods failed: gnss_ins: diverged:", 0), 0u) << r.reason;
  EXPECT_EQ(r.methods.at("winta_gil").at("failed"), 0.0);
  EXPECT_EQ(r.methods.at("gnss_ins").at("failed"), 1.0);
  EXPECT_EQ(r.methods.at("gnss_ins").at("position_rmse_m"), bad.values.at("position_rmse_m"));

  const RunRecord ok = run_record(1, 2, {{"winta_gil", good}});
  EXPECT_EQ(ok.status, "ok");
  EXPECT_EQ(ok.reason, "");
  EXPECT_THROW(run_record(0, 0, {{"winta_gil", good}, {"winta_gil", good}}), std::runtime_error);
  EXPECT_THROW(run_record(0, 0, {{"", good}}), std::runtime_error);
}

TEST(RunEvaluation, AMethodThatThrewIsFailedEvenWithFiniteMetrics) {
  // The runner marks a method that threw as failed after its (finite) evaluation: the record must
  // say failed = 1 from MethodMetrics::failed, not the evaluation's own 0.
  const TruthTrajectory truth = make_truth();
  MethodMetrics threw = evaluate_trajectory(make_est(truth, kZeroP, kZeroYaw), truth, {});
  ASSERT_EQ(threw.values.at("failed"), 0.0);
  threw.failed = true;
  threw.failure_reason = "ekf: covariance not finite";
  const RunRecord r = run_record(0, 7, {{"baseline", threw}});
  EXPECT_EQ(r.status, "failed");
  EXPECT_EQ(r.reason, "methods failed: baseline: ekf: covariance not finite");
  EXPECT_EQ(r.methods.at("baseline").at("failed"), 1.0);
}

TEST(RunEvaluation, ARunFailureKeepsItsReasonAndTheMethodsItProduced) {
  const TruthTrajectory truth = make_truth();
  const MethodMetrics bad =
      evaluate_trajectory(make_est(truth, [](double) { return Eigen::Vector3d(5000.0, 0.0, 0.0); }, kZeroYaw), truth, {});
  const RunRecord r = run_record(3, 5, {{"gnss_ins", bad}}, std::string("simulation: mujoco unstable"));
  EXPECT_EQ(r.status, "failed");
  EXPECT_EQ(r.reason, "simulation: mujoco unstable");
  EXPECT_EQ(r.methods.at("gnss_ins").at("failed"), 1.0);
  const RunRecord f = failed_run(5, 1, "scenario draw: bad value");
  EXPECT_EQ(f.status, "failed");
  EXPECT_EQ(f.reason, "scenario draw: bad value");
  EXPECT_TRUE(f.methods.empty());
}

}  // namespace
}  // namespace winta::eval

namespace winta::eval {
namespace {

TEST(Metrics, RecoveryFromTheFirstEpochBackAndFromTheFirstFix) {
  // GNSS lost at 20 s; a FLOAT solution is back at 30 s, FIX at 40 s. Heading error 2 deg while
  // FLOAT ([30, 40)), 0 after: the FIX recovery window [40, 70) sees none of it, the first-epoch
  // window [30, 60) sees 10 of its 30 s.
  const TruthTrajectory truth = make_truth();
  EvaluationContext ctx;
  ctx.opts.recovery_window_s = 30.0;
  ctx.gnss_outages_s = {{20.0, 40.0}};
  ctx.gnss_gaps_any_s = {{20.0, 30.0}};
  const auto err = [](double t) { return t >= 30.0 && t < 40.0 ? 2.0 : 0.0; };
  const MethodMetrics m = evaluate_trajectory(make_est(truth, kZeroP, err), truth, ctx);
  EXPECT_NEAR(m.values.at("recovery_heading_rmse_deg"), 0.0, 1e-9);
  EXPECT_NEAR(m.values.at("recovery_first_epoch_heading_rmse_deg"), 2.0 * std::sqrt(80.0 / 240.0), 1e-9);
  // not derived: absent
  ctx.gnss_gaps_any_s.clear();
  EXPECT_EQ(evaluate_trajectory(make_est(truth, kZeroP, err), truth, ctx).values.count("recovery_first_epoch_heading_rmse_deg"), 0u);
}

}  // namespace
}  // namespace winta::eval

namespace winta::eval {
namespace {

// Onset 5 s, a FIX outage [30, 50) with a FLOAT solution back from 45 s. Heading error 3 deg
// before 15 s, 1 deg in [15, 25), 2 deg in [50, 60), 0.4 deg in [60, 70), 0 elsewhere.
EvaluationContext acting_context() {
  EvaluationContext ctx;
  ctx.motion_onset_s = 5.0;
  ctx.opts.startup_window_s = 20.0;
  ctx.opts.recovery_window_s = 30.0;
  ctx.opts.acting_delay_s = 10.0;
  ctx.gnss_outages_s = {{30.0, 50.0}};
  ctx.gnss_gaps_any_s = {{30.0, 45.0}};
  return ctx;
}
double acting_error_deg(double t) {
  if (t < 15.0) return 3.0;
  if (t < 25.0) return 1.0;
  if (t >= 50.0 && t < 60.0) return 2.0;
  if (t >= 60.0 && t < 70.0) return 0.4;
  return 0.0;
}

TEST(Metrics, ActingWindowsStartTheStatedDelayAfterOnsetAndAfterEachReturn) {
  const TruthTrajectory truth = make_truth();
  const EvaluationContext ctx = acting_context();
  const MethodMetrics m = evaluate_trajectory(make_est(truth, kZeroP, acting_error_deg), truth, ctx);
  // startup [5, 25): 80 samples at 3 deg, 80 at 1 deg; acting startup [15, 35) cut at the
  // outage start 30: 80 samples at 1 deg out of 120
  EXPECT_NEAR(m.values.at("startup_heading_rmse_deg"), std::sqrt((80 * 9.0 + 80 * 1.0) / 160.0), 1e-9);
  EXPECT_NEAR(m.values.at("startup_acting_heading_rmse_deg"), std::sqrt(80.0 / 120.0), 1e-9);
  EXPECT_NEAR(m.values.at("startup_acting_position_rmse_m"), 0.0, 1e-9);
  // first FIX back at 50: recovery [50, 80), acting [60, 90) = 80 samples at 0.4 deg of 240
  EXPECT_NEAR(m.values.at("recovery_heading_rmse_deg"), std::sqrt((80 * 4.0 + 80 * 0.16) / 240.0), 1e-9);
  EXPECT_NEAR(m.values.at("recovery_acting_heading_rmse_deg"), 0.4 * std::sqrt(80.0 / 240.0), 1e-9);
  // first epoch back at 45: acting [55, 85) = 40 samples at 2 deg, 80 at 0.4 deg, of 240
  EXPECT_NEAR(m.values.at("recovery_first_epoch_acting_heading_rmse_deg"),
              std::sqrt((40 * 4.0 + 80 * 0.16) / 240.0), 1e-9);
  // delay 0: the acting windows are the plain ones (startup is then also cut at the outage,
  // which [5, 25) never reaches)
  EvaluationContext zero = ctx;
  zero.opts.acting_delay_s = 0.0;
  const MethodMetrics z = evaluate_trajectory(make_est(truth, kZeroP, acting_error_deg), truth, zero);
  EXPECT_EQ(z.values.at("startup_acting_heading_rmse_deg"), z.values.at("startup_heading_rmse_deg"));
  EXPECT_EQ(z.values.at("recovery_acting_heading_rmse_deg"), z.values.at("recovery_heading_rmse_deg"));
  EXPECT_EQ(z.values.at("recovery_first_epoch_acting_heading_rmse_deg"),
            z.values.at("recovery_first_epoch_heading_rmse_deg"));
}

TEST(Metrics, RecoveryConvergenceFromTheFirstFixAndFromTheFirstEpochBack) {
  const TruthTrajectory truth = make_truth();
  const EvaluationContext ctx = acting_context();
  const MethodMetrics m = evaluate_trajectory(make_est(truth, kZeroP, acting_error_deg), truth, ctx);
  // the last sample >= 1 deg and >= 0.5 deg is 59.875, >= 0.1 deg is 69.875
  EXPECT_NEAR(m.values.at("recovery_convergence_time_1_s"), 60.0 - 50.0, 1e-12);
  EXPECT_NEAR(m.values.at("recovery_convergence_time_0p5_s"), 60.0 - 50.0, 1e-12);
  EXPECT_NEAR(m.values.at("recovery_convergence_time_s"), 70.0 - 50.0, 1e-12);
  EXPECT_EQ(m.values.at("recovery_converged"), 1.0);
  EXPECT_NEAR(m.values.at("recovery_first_epoch_convergence_time_1_s"), 60.0 - 45.0, 1e-12);
  EXPECT_NEAR(m.values.at("recovery_first_epoch_convergence_time_s"), 70.0 - 45.0, 1e-12);
  // the startup convergence is unchanged by all this: settled at 25 s, before the outage
  EXPECT_NEAR(m.values.at("convergence_time_s"), 25.0 - 5.0, 1e-12);

  // 0.2 deg from 95 s to the end: never settles below 0.1 deg, still below 0.5 deg
  const auto late = [](double t) { return t >= 95.0 ? 0.2 : acting_error_deg(t); };
  const MethodMetrics n = evaluate_trajectory(make_est(truth, kZeroP, late), truth, ctx);
  EXPECT_TRUE(std::isnan(n.values.at("recovery_convergence_time_s")));
  EXPECT_EQ(n.values.at("recovery_converged"), 0.0);
  EXPECT_EQ(n.values.at("recovery_converged_0p5"), 1.0);
  EXPECT_NEAR(n.values.at("recovery_convergence_time_0p5_s"), 10.0, 1e-12);

  // no outage: absent
  EvaluationContext none;
  none.motion_onset_s = 5.0;
  const MethodMetrics a = evaluate_trajectory(make_est(truth, kZeroP, acting_error_deg), truth, none);
  EXPECT_EQ(a.values.count("recovery_convergence_time_s"), 0u);
  EXPECT_EQ(a.values.count("recovery_acting_heading_rmse_deg"), 0u);
  EXPECT_EQ(a.values.count("recovery_first_epoch_convergence_time_s"), 0u);
}

TEST(Metrics, RecoveryConvergenceIsTheSlowestRecoveryAndStopsAtTheNextOutage) {
  const TruthTrajectory truth = make_truth();
  EvaluationContext ctx;
  ctx.gnss_outages_s = {{60.0, 70.0}, {20.0, 30.0}};  // any order
  // 1.5 deg for 5 s after the first return, 5 deg inside the second outage (not part of the
  // first recovery), 1.5 deg for 12 s after the second return
  const auto err = [](double t) {
    if (t >= 30.0 && t < 35.0) return 1.5;
    if (t >= 60.0 && t < 70.0) return 5.0;
    if (t >= 70.0 && t < 82.0) return 1.5;
    return 0.0;
  };
  const MethodMetrics m = evaluate_trajectory(make_est(truth, kZeroP, err), truth, ctx);
  EXPECT_NEAR(m.values.at("recovery_convergence_time_1_s"), 12.0, 1e-12);
  EXPECT_NEAR(m.values.at("recovery_convergence_time_s"), 12.0, 1e-12);
  // only the first recovery: 5 s
  ctx.gnss_outages_s = {{20.0, 30.0}, {60.0, std::numeric_limits<double>::infinity()}};
  const MethodMetrics f = evaluate_trajectory(make_est(truth, kZeroP, err), truth, ctx);
  EXPECT_NEAR(f.values.at("recovery_convergence_time_1_s"), 5.0, 1e-12);
}

TEST(Metrics, ActingDelayOutsideItsRangeIsNamed) {
  EvaluationOptions o;
  o.acting_delay_s = -1.0;
  const std::vector<std::string> bad = o.validate();
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_NE(bad[0].find("acting_delay_s"), std::string::npos);
  o.acting_delay_s = 0.0;
  EXPECT_TRUE(o.validate().empty());
}

}  // namespace
}  // namespace winta::eval

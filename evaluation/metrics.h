#pragma once
// Scalar metrics of one method in one run. Keys (fixed, the summary and the tables use them):
//   heading_rmse_deg, roll_rmse_deg, pitch_rmse_deg, max_heading_error_deg    (attitude methods only)
//   position_rmse_m (3-D), position_rmse_2d_m, max_position_error_m
//   startup_heading_rmse_deg, startup_position_rmse_m   (first startup_window_s after motion onset)
//   recovery_heading_rmse_deg, recovery_position_rmse_m (all recovery windows pooled)
//   recovery_<i>_heading_rmse_deg, recovery_<i>_position_rmse_m, recovery_<i>_position_jump_m (i = 1..)
//   recovery_position_jump_m  (largest jump over all recoveries)
//   recovery_first_epoch_heading_rmse_deg, recovery_first_epoch_position_rmse_m (the recovery
//     windows from the first usable epoch of any status back; the recovery_* above start at the
//     first epoch at evaluation.outage_min_status, FIX by default)
//   startup_acting_heading_rmse_deg, startup_acting_position_rmse_m, recovery_acting_*,
//     recovery_first_epoch_acting_*: the same windows started acting_delay_s later (the span a
//     method needs before it can act), same lengths, still cut at the next outage
//   convergence_time_s / _0p5_s / _1_s and converged / converged_0p5 / converged_1 (0/1):
//     from motion onset until the first outage begins
//   recovery_convergence_time_s / _0p5_s / _1_s, recovery_converged / _0p5 / _1 (0/1), and the
//     recovery_first_epoch_ twins: from GNSS return (first FIX / first epoch back) until the next
//     outage begins or the estimate ends; the slowest recovery of the run, NaN (converged 0) if
//     any recovery never settled
//   heading_nees_mean, position_nees_mean (only if the trajectory carries covariances)
//   outage_max_drift_m, outage_rms_drift_m (3-D position error during outages)
//   diverged, heading_diverged, position_diverged (0/1) and heading_diverged_at_s,
//     position_diverged_at_s (present when diverged): lost track beyond a bound and beyond the
//     method's own sigma for a stated time (divergence.h); the run stays "ok" and its metrics count
//   ape_*, rpe_*, kitti_*: evo-style aligned and relative trajectory metrics (trajectory_metrics.h)
//   num_samples, failed (0/1)
// A key is absent when it does not apply (no attitude, no outage, no covariance); it is NaN
// when it applies but cannot be computed (e.g. a window without samples, never converged).
#include <map>
#include <string>
#include <vector>

#include "core/trajectory.h"
#include "core/truth.h"
#include "evaluation/error_series.h"
#include "evaluation/evaluation_context.h"

namespace winta::eval {

struct MethodMetrics {
  std::map<std::string, double> values;  // metric key -> value (see above)
  bool failed = false;                   // NaN in the estimate, divergence, or nothing to evaluate
  std::string failure_reason;            // e.g. "diverged: position error 1520.3 m at t=41.20 s"
};

MethodMetrics evaluate_trajectory(const Trajectory& est, const TruthTrajectory& truth,
                                  const EvaluationContext& ctx);

// Same, from precomputed errors (lets the caller write the error series and reuse them).
MethodMetrics evaluate_errors(const std::vector<ErrorSample>& errors, const Trajectory& est,
                              const TruthTrajectory& truth, const EvaluationContext& ctx);

// Time (relative to onset_s) from which |heading error| stays below threshold_rad up to
// (excluding) end_s: the time of the first sample after the last one at or above the bound
// (a non-finite sample counts as above). 0 if always below; NaN if the last sample before end_s
// is still above or there is no attitude sample in [onset_s, end_s).
double convergence_time_s(const std::vector<ErrorSample>& errors, double onset_s, double end_s,
                          double threshold_rad);

}  // namespace winta::eval

#include "app/evaluate_methods.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "evaluation/heading_observations.h"
#include "evaluation/odometry_drift.h"

namespace winta::app {
namespace {

// What WinTA-GIL decided (counts per reason, zeros included) and how good its injections were.
void add_winta_decision_metrics(const est::WintaDecisions& d, const TruthTrajectory& truth,
                                const eval::EvaluationContext& ctx, std::map<std::string, double>& v) {
  v["winta_windows"] = d.windows;
  v["winta_injections"] = d.injections;
  int rejected = 0;
  for (const auto& reason : est::winta_rejection_reasons()) {
    const auto it = d.rejections.find(reason);
    const int n = it == d.rejections.end() ? 0 : it->second;
    v["winta_rejections_" + reason] = n;
    rejected += n;
  }
  for (const auto& [reason, n] : d.rejections)  // a reason the list does not know still counts
    if (!v.count("winta_rejections_" + reason)) { v["winta_rejections_" + reason] = n; rejected += n; }
  v["winta_rejections"] = rejected;
  std::vector<eval::HeadingObservationRecord> obs;
  for (const auto& i : d.injected) obs.push_back({i.t_s, i.yaw_rad, i.sigma_rad, i.crb_sigma_rad});
  eval::add_heading_observation_metrics(obs, truth, ctx, v);
}

// The odometry's own health, so that runs.jsonl says when the LIO was degenerate and how far it
// drifted (frame tied to the truth once, at its first output; evaluation/odometry_drift.h).
void add_odometry_health(const TruthTrajectory& truth, const std::vector<OdometrySample>& lio,
                         std::map<std::string, double>& v) {
  const eval::OdometryDrift d = eval::odometry_drift(truth, lio);
  v["lio_degenerate_fraction"] = static_cast<double>(d.degenerate_samples) / std::max(1, d.samples);
  v["lio_final_drift_pct"] = d.final_position_error_pct;
  v["lio_segment_drift_pct"] = d.segment_translation_drift_pct;
  v["lio_max_abs_yaw_error_deg"] = d.max_abs_yaw_error_deg;
  // what the lio_only drift model is calibrated from (math.md, "lio_only drift model")
  v["lio_distance_m"] = d.distance_m;
  v["lio_final_position_error_m"] = d.final_position_error_m;
  v["lio_final_yaw_error_deg"] = d.final_yaw_error_deg;
  v["lio_segment_yaw_drift_deg_per_100m"] = d.segment_yaw_drift_deg_per_100m;
  // when the odometry stopped flagging its outputs `settling` after a start in motion, from its
  // first output (0: never flagged; NaN: still settling at the end)
  const std::optional<std::size_t> settled = first_settled_index(lio);
  v["lio_settling_s"] = !settled ? std::nan("") : *settled == 0 ? 0.0 : lio[*settled].t_s - lio.front().t_s;
}

void evaluate_against_truth(const Reference& ref, const SensorStreams& streams, const eval::EvaluationContext& ctx,
                            MethodRun& m) {
  m.metrics = eval::evaluate_trajectory(m.result.trajectory, ref.truth, ctx);
  if (m.result.failed) {
    m.metrics.failed = true;
    m.metrics.failure_reason = m.result.failure_reason;
  }
  if (m.result.winta) add_winta_decision_metrics(*m.result.winta, ref.truth, ctx, m.metrics.values);
  if (m.id == est::MethodId::LioOnly && !streams.lio.empty()) add_odometry_health(ref.truth, streams.lio, m.metrics.values);
}

}  // namespace

eval::EvaluationContext evaluation_context(const Reference& ref, const eval::EvaluationOptions& opts) {
  eval::EvaluationContext ctx;
  ctx.motion_onset_s = ref.motion_onset_s;
  ctx.opts = opts;
  ctx.gnss_outages_s = ref.gnss_outages_s;
  ctx.gnss_gaps_any_s = ref.gnss_gaps_any_s;
  return ctx;
}

void evaluate(const Reference& ref, const SensorStreams& streams, const EvaluationSettings& settings,
              std::vector<MethodRun>& methods) {
  const eval::EvaluationContext ctx = evaluation_context(ref, settings.truth);
  const eval::FixReference fixes{ref.held_back, ref.gnss_outages_s, streams.gnss, ref.all_gnss,
                                 ref.has_truth ? &ref.truth : nullptr};
  for (MethodRun& m : methods) {
    if (!m.applicable) continue;
    if (ref.kind == ReferenceKind::Truth)
      evaluate_against_truth(ref, streams, ctx, m);
    else
      m.fix_metrics = eval::evaluate_against_fixes(m.result.trajectory, streams.mounting.p_b_antenna_m, fixes,
                                                   settings.fixes);
  }
}

}  // namespace winta::app

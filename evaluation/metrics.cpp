#include "evaluation/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/rotation.h"
#include "evaluation/gnss_outages.h"
#include "evaluation/matched_poses.h"
#include "evaluation/trajectory_metrics.h"

namespace winta::eval {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Root-mean-square accumulator; NaN when empty.
struct Rms {
  double sum_sq = 0.0;
  std::size_t n = 0;
  void add(double x) { sum_sq += x * x; ++n; }
  double value() const { return n ? std::sqrt(sum_sq / static_cast<double>(n)) : kNaN; }
};

bool in_window(double t, double a, double b) { return t >= a && t < b; }

struct WindowRms {
  Rms heading_deg, position_m;
};

WindowRms window_rms(const std::vector<ErrorSample>& errors, double a, double b) {
  WindowRms w;
  for (const ErrorSample& e : errors) {
    if (!e.finite || !in_window(e.t_s, a, b)) continue;
    w.position_m.add(e.e_p_n_m.norm());
    if (e.has_attitude) w.heading_deg.add(e.heading_err_rad * kRadToDeg);
  }
  return w;
}

template <typename A, typename B>
std::string fmt(const char* f, A a, B b) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), f, a, b);
  return buf;
}

// Position jump across the first GNSS epoch after an outage (estimate change minus truth change).
double recovery_jump_m(const Trajectory& est, const TruthTrajectory& truth, double t_return_s,
                       double max_gap_s) {
  const auto& s = est.samples;
  const auto after = std::lower_bound(s.begin(), s.end(), t_return_s,
                                      [](const PoseSample& p, double t) { return p.t_s < t; });
  if (after == s.begin() || after == s.end()) return kNaN;
  const auto before = after - 1;
  if (t_return_s - before->t_s > max_gap_s || after->t_s - t_return_s > max_gap_s) return kNaN;
  const Eigen::Vector3d d_est = after->p_n_m - before->p_n_m;
  const Eigen::Vector3d d_gt = truth.interpolate(after->t_s).p_n_m - truth.interpolate(before->t_s).p_n_m;
  return (d_est - d_gt).norm();
}

// The three heading bounds of the convergence metrics and their key suffixes.
struct ConvergenceLevel {
  double deg;
  const char* time_key;  // appended to a prefix ("" for the startup, "recovery_" ...)
  const char* flag_key;
};
constexpr ConvergenceLevel kConvergenceLevels[] = {{0.1, "convergence_time_s", "converged"},
                                                   {0.5, "convergence_time_0p5_s", "converged_0p5"},
                                                   {1.0, "convergence_time_1_s", "converged_1"}};

bool has_attitude_in(const std::vector<ErrorSample>& errors, double a, double b) {
  return std::any_of(errors.begin(), errors.end(),
                     [&](const ErrorSample& e) { return e.has_attitude && in_window(e.t_s, a, b); });
}

// Start of the first outage after t (+inf if none): where a window that began at t must stop.
double next_outage_start(const std::vector<TimeWindow>& gaps, double t) {
  for (const auto& w : gaps) {
    if (w.first > t) return w.first;
  }
  return kInf;
}

// Window RMS pooled over the recoveries of one family of gaps (sorted, disjoint): each window is
// [return + delay_s, return + delay_s + length_s), cut at the next gap.
WindowRms pooled_recovery_rms(const std::vector<ErrorSample>& errors, const std::vector<TimeWindow>& gaps,
                              double delay_s, double length_s) {
  WindowRms pooled;
  for (std::size_t k = 0; k < gaps.size(); ++k) {
    if (!std::isfinite(gaps[k].second)) continue;
    const double a = gaps[k].second + delay_s;
    double b = a + length_s;
    if (k + 1 < gaps.size()) b = std::min(b, gaps[k + 1].first);
    if (!(b > a)) continue;
    const WindowRms w = window_rms(errors, a, b);
    pooled.position_m.sum_sq += w.position_m.sum_sq;
    pooled.position_m.n += w.position_m.n;
    pooled.heading_deg.sum_sq += w.heading_deg.sum_sq;
    pooled.heading_deg.n += w.heading_deg.n;
  }
  return pooled;
}

void put_window(std::map<std::string, double>& v, const std::string& prefix, const WindowRms& w,
                bool has_attitude) {
  if (w.position_m.n == 0) return;
  v[prefix + "position_rmse_m"] = w.position_m.value();
  if (has_attitude) v[prefix + "heading_rmse_deg"] = w.heading_deg.value();
}

// Convergence after each return of one family of gaps, until the next gap or the end: the
// slowest recovery per bound, NaN (flag 0) when any recovery never settled. Absent when no
// recovery has attitude samples.
void put_recovery_convergence(std::map<std::string, double>& v, const std::string& prefix,
                              const std::vector<ErrorSample>& errors, const std::vector<TimeWindow>& gaps) {
  for (const ConvergenceLevel& l : kConvergenceLevels) {
    double slowest = 0.0;
    bool any = false;
    for (std::size_t k = 0; k < gaps.size(); ++k) {
      const double t_return = gaps[k].second;
      if (!std::isfinite(t_return)) continue;
      const double end = k + 1 < gaps.size() ? gaps[k + 1].first : kInf;
      if (!has_attitude_in(errors, t_return, end)) continue;
      any = true;
      const double t = convergence_time_s(errors, t_return, end, l.deg * kDegToRad);
      slowest = std::isnan(t) || std::isnan(slowest) ? kNaN : std::max(slowest, t);
    }
    if (!any) return;
    v[prefix + l.time_key] = slowest;
    v[prefix + l.flag_key] = std::isnan(slowest) ? 0.0 : 1.0;
  }
}

// The windows a method can act in (acting_delay_s after onset / return) and the convergence
// after each GNSS return (see metrics.h).
void put_acting_metrics(std::map<std::string, double>& v, const std::vector<ErrorSample>& errors,
                        const EvaluationContext& ctx, const std::vector<TimeWindow>& outages,
                        bool has_attitude) {
  const EvaluationOptions& o = ctx.opts;
  const double a = ctx.motion_onset_s + o.acting_delay_s;
  const double b = std::min(a + o.startup_window_s, next_outage_start(outages, ctx.motion_onset_s));
  if (b > a) put_window(v, "startup_acting_", window_rms(errors, a, b), has_attitude);
  if (!outages.empty()) {
    put_window(v, "recovery_acting_", pooled_recovery_rms(errors, outages, o.acting_delay_s, o.recovery_window_s),
               has_attitude);
    if (has_attitude) put_recovery_convergence(v, "recovery_", errors, outages);
  }
  if (!ctx.gnss_gaps_any_s.empty()) {
    const std::vector<TimeWindow> gaps = merge_windows(ctx.gnss_gaps_any_s);
    put_window(v, "recovery_first_epoch_acting_",
               pooled_recovery_rms(errors, gaps, o.acting_delay_s, o.recovery_window_s), has_attitude);
    if (has_attitude) put_recovery_convergence(v, "recovery_first_epoch_", errors, gaps);
  }
}
}  // namespace

std::vector<std::string> EvaluationOptions::validate() const {
  std::vector<std::string> bad;
  if (!(startup_window_s > 0.0)) bad.push_back("startup_window_s must be > 0");
  if (!(recovery_window_s > 0.0)) bad.push_back("recovery_window_s must be > 0");
  if (!(divergence_position_m > 0.0)) bad.push_back("divergence_position_m must be > 0");
  if (!(max_jump_gap_s > 0.0)) bad.push_back("max_jump_gap_s must be > 0");
  if (!(truth_tolerance_s >= 0.0)) bad.push_back("truth_tolerance_s must be >= 0");
  if (!(std::isfinite(acting_delay_s) && acting_delay_s >= 0.0)) bad.push_back("acting_delay_s must be finite and >= 0");
  if (!(divergence.heading_bound_deg > 0.0)) bad.push_back("divergence.heading_bound_deg must be > 0");
  if (!(divergence.position_bound_m > 0.0)) bad.push_back("divergence.position_bound_m must be > 0");
  if (!(divergence.sigma_factor > 0.0)) bad.push_back("divergence.sigma_factor must be > 0");
  if (!(divergence.min_duration_s >= 0.0)) bad.push_back("divergence.min_duration_s must be >= 0");
  for (const auto& s : trajectory.validate()) bad.push_back(s);
  return bad;
}

double convergence_time_s(const std::vector<ErrorSample>& errors, double onset_s, double end_s,
                          double threshold_rad) {
  double first_t = kNaN;
  double settle_t = kNaN;  // time of the first sample after the last violation
  bool last_violates = false;
  bool any = false;
  for (const ErrorSample& e : errors) {
    if (!e.has_attitude || !in_window(e.t_s, onset_s, end_s)) continue;
    if (!any) first_t = e.t_s;
    any = true;
    const bool violates = !e.finite || !(std::abs(e.heading_err_rad) < threshold_rad);
    if (violates) {
      last_violates = true;
    } else if (last_violates || std::isnan(settle_t)) {
      settle_t = e.t_s;
      last_violates = false;
    }
  }
  if (!any || last_violates) return kNaN;
  return std::max(0.0, (std::isnan(settle_t) ? first_t : settle_t) - onset_s);
}

MethodMetrics evaluate_trajectory(const Trajectory& est, const TruthTrajectory& truth,
                                  const EvaluationContext& ctx) {
  return evaluate_errors(compute_errors(est, truth, ctx.opts.truth_tolerance_s), est, truth, ctx);
}

MethodMetrics evaluate_errors(const std::vector<ErrorSample>& errors, const Trajectory& est,
                              const TruthTrajectory& truth, const EvaluationContext& ctx) {
  MethodMetrics m;
  auto& v = m.values;
  const EvaluationOptions& o = ctx.opts;
  // sorted, disjoint outages whatever the caller passed (recovery windows rely on the order)
  const std::vector<TimeWindow> outages = merge_windows(ctx.gnss_outages_s);
  const bool has_attitude = std::any_of(est.samples.begin(), est.samples.end(),
                                        [](const PoseSample& s) { return s.has_attitude; });

  // failure checks first: a NaN anywhere or a diverged position flags the run
  for (const ErrorSample& e : errors) {
    if (!e.finite || !std::isfinite(e.t_s)) {
      m.failed = true;
      m.failure_reason = fmt("nan: non-finite estimate at t=%.3f s%s", e.t_s, "");
      break;
    }
    const double err_m = e.e_p_n_m.norm();
    if (err_m > o.divergence_position_m) {
      m.failed = true;
      m.failure_reason = fmt("diverged: position error %.1f m at t=%.3f s", err_m, e.t_s);
      break;
    }
  }
  if (errors.empty()) {
    m.failed = true;
    m.failure_reason = "no estimate samples inside the truth span";
  }

  // whole-run errors
  Rms pos3, pos2, roll, pitch, heading;
  double max_pos = kNaN, max_heading = kNaN;
  double nees_h_sum = 0.0, nees_p_sum = 0.0;
  std::size_t nees_h_n = 0, nees_p_n = 0;
  for (const ErrorSample& e : errors) {
    if (!e.finite) continue;
    const double ep = e.e_p_n_m.norm();
    pos3.add(ep);
    pos2.add(e.e_p_n_m.head<2>().norm());
    max_pos = std::isnan(max_pos) ? ep : std::max(max_pos, ep);
    if (e.has_attitude) {
      roll.add(e.roll_err_rad * kRadToDeg);
      pitch.add(e.pitch_err_rad * kRadToDeg);
      heading.add(e.heading_err_rad * kRadToDeg);
      const double eh = std::abs(e.heading_err_rad) * kRadToDeg;
      max_heading = std::isnan(max_heading) ? eh : std::max(max_heading, eh);
    }
    if (std::isfinite(e.nees_heading)) { nees_h_sum += e.nees_heading; ++nees_h_n; }
    if (std::isfinite(e.nees_position)) { nees_p_sum += e.nees_position; ++nees_p_n; }
  }
  v["num_samples"] = static_cast<double>(errors.size());
  v["position_rmse_m"] = pos3.value();
  v["position_rmse_2d_m"] = pos2.value();
  v["max_position_error_m"] = max_pos;
  if (has_attitude) {
    v["heading_rmse_deg"] = heading.value();
    v["roll_rmse_deg"] = roll.value();
    v["pitch_rmse_deg"] = pitch.value();
    v["max_heading_error_deg"] = max_heading;
  }
  if (nees_h_n) v["heading_nees_mean"] = nees_h_sum / static_cast<double>(nees_h_n);
  if (nees_p_n) v["position_nees_mean"] = nees_p_sum / static_cast<double>(nees_p_n);

  // startup phase
  const double onset = ctx.motion_onset_s;
  const WindowRms startup = window_rms(errors, onset, onset + o.startup_window_s);
  v["startup_position_rmse_m"] = startup.position_m.value();
  if (has_attitude) v["startup_heading_rmse_deg"] = startup.heading_deg.value();

  // convergence: evaluated from onset until the first outage begins (drift inside an outage is
  // measured by the outage metrics, not counted as "not converged")
  if (has_attitude) {
    double conv_end = kInf;
    for (const auto& w : outages) {
      if (w.first > onset) { conv_end = w.first; break; }
    }
    for (const ConvergenceLevel& l : kConvergenceLevels) {
      const double t = convergence_time_s(errors, onset, conv_end, l.deg * kDegToRad);
      v[l.time_key] = t;
      v[l.flag_key] = std::isnan(t) ? 0.0 : 1.0;
    }
  }

  // outages and recoveries
  if (!outages.empty()) {
    Rms drift;
    double max_drift = kNaN;
    for (const ErrorSample& e : errors) {
      if (!e.finite) continue;
      for (const auto& w : outages) {
        if (!in_window(e.t_s, w.first, w.second)) continue;
        const double ep = e.e_p_n_m.norm();
        drift.add(ep);
        max_drift = std::isnan(max_drift) ? ep : std::max(max_drift, ep);
        break;
      }
    }
    v["outage_rms_drift_m"] = drift.value();
    v["outage_max_drift_m"] = max_drift;

    Rms rec_heading, rec_pos;
    double max_jump = kNaN;
    int index = 0;
    for (std::size_t k = 0; k < outages.size(); ++k) {
      const double t_return = outages[k].second;
      if (!std::isfinite(t_return)) continue;
      double t_stop = t_return + o.recovery_window_s;
      if (k + 1 < outages.size()) t_stop = std::min(t_stop, outages[k + 1].first);
      const WindowRms w = window_rms(errors, t_return, t_stop);
      if (w.position_m.n == 0) continue;  // GNSS returned after the estimate ended
      ++index;
      rec_pos.sum_sq += w.position_m.sum_sq;
      rec_pos.n += w.position_m.n;
      rec_heading.sum_sq += w.heading_deg.sum_sq;
      rec_heading.n += w.heading_deg.n;
      const double jump = recovery_jump_m(est, truth, t_return, o.max_jump_gap_s);
      if (std::isfinite(jump)) max_jump = std::isnan(max_jump) ? jump : std::max(max_jump, jump);
      if (o.per_recovery_metrics) {
        const std::string p = "recovery_" + std::to_string(index) + "_";
        v[p + "position_rmse_m"] = w.position_m.value();
        v[p + "position_jump_m"] = jump;
        if (has_attitude) v[p + "heading_rmse_deg"] = w.heading_deg.value();
      }
    }
    if (index > 0) {
      v["recovery_position_rmse_m"] = rec_pos.value();
      v["recovery_position_jump_m"] = max_jump;
      if (has_attitude) v["recovery_heading_rmse_deg"] = rec_heading.value();
    }
  }

  // recovery from the first epoch of any status back (the default recovery is from the first FIX)
  if (!ctx.gnss_gaps_any_s.empty()) {
    Rms rec_heading, rec_pos;
    const std::vector<TimeWindow> gaps = merge_windows(ctx.gnss_gaps_any_s);
    for (std::size_t k = 0; k < gaps.size(); ++k) {
      if (!std::isfinite(gaps[k].second)) continue;
      double t_stop = gaps[k].second + o.recovery_window_s;
      if (k + 1 < gaps.size()) t_stop = std::min(t_stop, gaps[k + 1].first);
      const WindowRms w = window_rms(errors, gaps[k].second, t_stop);
      rec_pos.sum_sq += w.position_m.sum_sq;
      rec_pos.n += w.position_m.n;
      rec_heading.sum_sq += w.heading_deg.sum_sq;
      rec_heading.n += w.heading_deg.n;
    }
    if (rec_pos.n > 0) {
      v["recovery_first_epoch_position_rmse_m"] = rec_pos.value();
      if (has_attitude) v["recovery_first_epoch_heading_rmse_deg"] = rec_heading.value();
    }
  }

  put_acting_metrics(v, errors, ctx, outages, has_attitude);

  // divergence: lost track without knowing it (divergence.h); the run's metrics stay as they are
  {
    const Divergence dp = position_divergence(errors, onset, o.divergence);
    v["position_diverged"] = dp.diverged ? 1.0 : 0.0;
    if (dp.diverged) v["position_diverged_at_s"] = dp.t_begin_s;
    bool any = dp.diverged;
    if (has_attitude) {
      const Divergence dh = heading_divergence(errors, onset, o.divergence);
      v["heading_diverged"] = dh.diverged ? 1.0 : 0.0;
      if (dh.diverged) v["heading_diverged_at_s"] = dh.t_begin_s;
      any = any || dh.diverged;
    }
    v["diverged"] = any ? 1.0 : 0.0;
  }

  // evo-style aligned and relative metrics (trajectory_metrics.h), beside the unaligned ones
  add_trajectory_metrics(match_poses(est, truth, o.truth_tolerance_s), has_attitude, o.trajectory, v);

  // a NaN heading over the whole run is a failure too
  if (!m.failed && has_attitude && std::isnan(v["heading_rmse_deg"])) {
    m.failed = true;
    m.failure_reason = "nan: heading";
  }
  v["failed"] = m.failed ? 1.0 : 0.0;
  return m;
}

}  // namespace winta::eval

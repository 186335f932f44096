#include "estimator/winta/winta_gil.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/rotation.h"
#include "estimator/winta/adaptive_trigger.h"
#include "estimator/winta/gnss_quality.h"
#include "estimator/winta/heading_update.h"
#include "estimator/winta/matched_pairs.h"
#include "estimator/winta/reliability_check.h"
#include "estimator/winta/yaw_aligner.h"

namespace winta::est {

const char* to_string(TriggerState s) {
  switch (s) {
    case TriggerState::Startup: return "startup";
    case TriggerState::Steady: return "steady";
    case TriggerState::Outage: return "outage";
    case TriggerState::Recovery: return "recovery";
  }
  return "startup";
}

WintaGil::WintaGil(const WintaOptions& options, const Mounting& mounting) : options_(options), mounting_(mounting) {
  const std::vector<std::string> bad = options_.validate();
  if (!bad.empty()) {
    std::string msg = "WintaOptions invalid:";
    for (const std::string& b : bad) msg += " " + b + ";";
    throw std::runtime_error(msg);
  }
}

void WintaGil::add_imu(const ImuSample& imu) {
  imu_.add(imu);
  prune_buffers(imu.t_s);
}

void WintaGil::add_lio(const OdometrySample& lio) {
  lio_.add(lio);
  prune_buffers(lio.t_s);
}

void WintaGil::prune_buffers(double t_now_s) {
  // Keep what the window's pairs can still need (nearest LIO within max_match_dt_s, gyro from
  // there); without a window keep a few seconds so the next epoch can be matched.
  const double margin_s = options_.max_match_dt_s + 0.5;
  const double keep_from = window_.empty() ? t_now_s - 5.0 : window_.front().t_s - margin_s;
  imu_.drop_before(keep_from);
  lio_.drop_before(keep_from);
}

void WintaGil::log_event(EventLog* log, double t_s, const std::string& kind, std::map<std::string, double> values,
                         const std::string& note) const {
  if (!log) return;
  Event e;
  e.t_s = t_s;
  e.method = options_.method;
  e.kind = kind;
  e.values = std::move(values);
  e.note = note;
  log->push_back(std::move(e));
}

void WintaGil::set_state(TriggerState s, double t_s, EventLog* log) {
  if (s == state_) return;
  log_event(log, t_s, "trigger", {{"state", static_cast<double>(static_cast<int>(s))}},
            std::string("state ") + to_string(state_) + " -> " + to_string(s));
  state_ = s;
}

std::optional<HeadingObservation> WintaGil::add_gnss(const GnssSample& gnss, const FilterFeedback& feedback,
                                                     EventLog* log) {
  const bool usable = gnss_epoch_usable(gnss, options_);
  const bool gap = has_usable_ && gnss.t_s - last_usable_t_s_ > options_.outage_gap_s;
  // An outage is a dropped (non-FIX / large sigma) epoch or a gap in the usable epochs; the
  // window must then restart so that the recovery window holds post-outage epochs only.
  if (!usable || gap) {
    window_.clear();
    if (state_ == TriggerState::Steady || state_ == TriggerState::Recovery) set_state(TriggerState::Outage, gnss.t_s, log);
  }
  if (!usable) return std::nullopt;
  if (state_ == TriggerState::Outage) set_state(TriggerState::Recovery, gnss.t_s, log);
  has_usable_ = true;
  last_usable_t_s_ = gnss.t_s;
  window_.push_back(gnss);
  while (static_cast<int>(window_.size()) > options_.window_size) window_.pop_front();
  prune_buffers(gnss.t_s);

  const bool periodic = state_ == TriggerState::Steady && options_.periodic_retrigger_s > 0.0 &&
                        gnss.t_s - last_injection_t_s_ >= options_.periodic_retrigger_s;
  const bool wanted = state_ == TriggerState::Startup || state_ == TriggerState::Recovery || periodic;
  if (!wanted || static_cast<int>(window_.size()) < options_.window_size) return std::nullopt;
  return evaluate_window(feedback, log);
}

std::optional<HeadingObservation> WintaGil::evaluate_window(const FilterFeedback& feedback, EventLog* log) {
  const double t_s = window_.back().t_s;
  const std::string cause = state_ == TriggerState::Steady ? "periodic" : to_string(state_);
  const double state_value = static_cast<double>(static_cast<int>(state_));
  ++decisions_.windows;

  // matched pairs (Eq. 6-8) for every epoch; LIO after the older epochs is available by now
  std::vector<MatchedPair> pairs;
  for (const GnssSample& g : window_) {
    std::optional<MatchedPair> m = match_pair(g, lio_, imu_, feedback.gyro_bias_b_rad_s, mounting_, options_);
    if (!m) {
      log_event(log, t_s, "trigger", {{"accept", 0.0}, {"state", state_value}, {"t_unmatched_s", g.t_s}},
                cause + ": reject lio_missing");
      count_rejection("lio_missing");
      return std::nullopt;
    }
    pairs.push_back(*m);
  }

  // adaptive trigger (Eq. 1-5)
  std::vector<double> sigma_k;
  std::vector<Eigen::Vector3d> p_g, p_l;
  for (const MatchedPair& m : pairs) {
    sigma_k.push_back(m.sigma_k_m);
    p_g.push_back(m.p_n_gnss_m);
    p_l.push_back(m.p_l_antenna_m);
  }
  const TriggerDecision d = evaluate_trigger(sigma_k, p_g, p_l, options_);
  log_event(log, t_s, "trigger",
            {{"accept", d.accept ? 1.0 : 0.0},
             {"state", state_value},
             {"sigma_bar_m", d.sigma_bar_m},
             {"eta", d.eta},
             {"eta_degenerate", d.eta_degenerate ? 1.0 : 0.0},
             {"distance_m", d.distance_m},
             {"mean_disp_lio_m", d.mean_lio_m},
             {"mean_disp_gnss_m", d.mean_gnss_m}},
            cause + ": " + (d.accept ? std::string("accept") : "reject " + d.reason));
  if (!d.accept) {
    count_rejection(d.reason);
    return std::nullopt;
  }

  // windowed alignment (Eq. 8-11)
  // Per-axis horizontal noise of each pair, for the predicted yaw sigma: GNSS plus the LIO error
  // RELATIVE to the window. A LIO's covariance is absolute (it grows with the distance since its
  // start); its common part is absorbed by t and psi, so only the growth across the window counts.
  // (The weights of Eq. 11 keep the paper's absolute Tr Sigma_k.)
  auto h_trace = [](const MatchedPair& m) { return m.cov_l_antenna_m2(0, 0) + m.cov_l_antenna_m2(1, 1); };
  double h_min = h_trace(pairs.front());
  for (const MatchedPair& m : pairs) h_min = std::min(h_min, h_trace(m));
  std::vector<AlignPoint> points;
  for (const MatchedPair& m : pairs) {
    AlignPoint p;
    p.p_n_m = m.p_n_gnss_m;
    p.p_l_m = m.p_l_antenna_m;
    p.weight = m.weight;
    const double lio_h2 = 0.5 * (h_trace(m) - h_min);
    p.sigma_m = std::sqrt(m.sigma_h_m * m.sigma_h_m + lio_h2);
    points.push_back(p);
  }
  const AlignmentResult a = align_window(points, options_.ceres_max_iterations);
  log_event(log, t_s, "align",
            {{"ok", a.ok ? 1.0 : 0.0},
             {"psi_deg", a.yaw_rad * kRadToDeg},
             {"delta_p_m", a.residual_rms_m},
             {"delta_p_h_m", a.residual_rms_h_m},
             {"iterations", static_cast<double>(a.iterations)},
             {"pairs", static_cast<double>(a.pairs)},
             {"cost", a.cost},
             {"t_n_m", a.t_n_m.x()},
             {"t_e_m", a.t_n_m.y()},
             {"t_d_m", a.t_n_m.z()},
             {"yaw_sigma_pred_deg", a.yaw_sigma_pred_rad * kRadToDeg}},
            a.message);
  if (!a.ok) {
    log_event(log, t_s, "reject", {{"state", state_value}}, "align_failed: " + a.message);
    count_rejection("align_failed");
    return std::nullopt;
  }

  // reliability from the heading variation within the window
  const ReliabilityResult r = check_reliability(points, a, options_);
  if (!r.ok) {
    log_event(log, t_s, "reject",
              {{"state", state_value},
               {"yaw_first_deg", r.yaw_first_rad * kRadToDeg},
               {"yaw_second_deg", r.yaw_second_rad * kRadToDeg},
               {"yaw_diff_deg", r.yaw_diff_rad * kRadToDeg},
               {"threshold_deg", r.threshold_rad * kRadToDeg},
               {"delta_p_m", a.residual_rms_m}},
              r.reason);
    count_rejection(r.reason);
    return std::nullopt;
  }

  // heading update (Eq. 12). The geometric floor uses the residual-based noise when it exceeds
  // the reported one: sigma_hat^2 = sum |e_h|^2 / (2N - 3) (2N horizontal equations, 3 unknowns).
  const double n = static_cast<double>(points.size());
  double sigma_rep2 = 0.0;
  for (const AlignPoint& p : points) sigma_rep2 += p.sigma_m * p.sigma_m / n;
  const double sigma_hat = a.residual_rms_h_m * std::sqrt(n / (2.0 * n - 3.0));
  const double scale = sigma_rep2 > 0.0 ? std::max(1.0, sigma_hat / std::sqrt(sigma_rep2)) : 1.0;
  const HeadingSigma hs = heading_sigma(a.residual_rms_m, a.yaw_sigma_pred_rad * scale, options_);
  // re-used GNSS information: inject only what the filter lacks (math.md)
  const InjectionDecision dec = decide_injection(hs.injected_rad, feedback.yaw_sigma_rad, options_);
  if (!dec.inject) {
    // the filter already knows the yaw at least as well as this window: the startup/recovery
    // objective is met, so leave startup/recovery without pulling the filter by the window's noise
    log_event(log, t_s, "reject",
              {{"state", state_value},
               {"sigma_deg", hs.injected_rad * kRadToDeg},
               {"filter_sigma_deg", feedback.yaw_sigma_rad * kRadToDeg},
               {"sigma_ratio", dec.sigma_ratio},
               {"psi_deg", a.yaw_rad * kRadToDeg}},
              "not_informative");
    count_rejection("not_informative");
    set_state(TriggerState::Steady, t_s, log);
    return std::nullopt;
  }
  HeadingObservation obs;
  obs.t_s = t_s;
  obs.yaw_rad = body_yaw_rad(a.yaw_rad, pairs.back().q_l_b);  // LIO attitude compensated to t_i
  obs.sigma_rad = dec.sigma_rad;
  log_event(log, t_s, "heading_obs",
            {{"state", state_value},
             {"sigma_window_deg", hs.injected_rad * kRadToDeg},
             {"filter_sigma_deg", feedback.yaw_sigma_rad * kRadToDeg},
             {"yaw_deg", obs.yaw_rad * kRadToDeg},
             {"sigma_deg", obs.sigma_rad * kRadToDeg},
             {"sigma_psi_deg", hs.sigma_psi_rad * kRadToDeg},
             {"sigma_eq12_deg", hs.eq12_rad * kRadToDeg},
             {"sigma_geom_deg", a.yaw_sigma_pred_rad * scale * kRadToDeg},
             {"injection_weight", options_.injection_weight},
             {"psi_deg", a.yaw_rad * kRadToDeg},
             {"yaw_diff_halves_deg", r.yaw_diff_rad * kRadToDeg}},
            cause);
  last_injection_t_s_ = t_s;
  ++decisions_.injections;
  decisions_.injected.push_back({obs.t_s, obs.yaw_rad, obs.sigma_rad, yaw_crb_sigma_rad(points), static_cast<int>(state_)});
  set_state(TriggerState::Steady, t_s, log);
  return obs;
}

}  // namespace winta::est

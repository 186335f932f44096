#include "evaluation/heading_observations.h"

#include <cmath>
#include <limits>

#include "core/rotation.h"
#include "evaluation/gnss_outages.h"

namespace winta::eval {

void add_heading_observation_metrics(const std::vector<HeadingObservationRecord>& obs, const TruthTrajectory& truth,
                                     const EvaluationContext& ctx, std::map<std::string, double>& v) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double first_after_onset = kNaN;
  for (const auto& o : obs)
    if (o.t_s >= ctx.motion_onset_s) { first_after_onset = o.t_s - ctx.motion_onset_s; break; }
  v["winta_first_injection_after_onset_s"] = first_after_onset;
  const std::vector<TimeWindow> outages = merge_windows(ctx.gnss_outages_s);
  for (const auto& w : outages) {
    if (!std::isfinite(w.second)) continue;
    double first = kNaN;
    for (const auto& o : obs)
      if (o.t_s >= w.second) { first = o.t_s - w.second; break; }
    v["winta_first_injection_after_recovery_s"] = first;
    break;  // the first recovery
  }
  double sum_e2 = 0.0, sum_z2 = 0.0, sum_crb2 = 0.0;
  std::size_t n = 0;
  for (const auto& o : obs) {
    if (o.t_s < truth.t_begin() || o.t_s > truth.t_end()) continue;
    const double e = wrap_pi(o.yaw_rad - yaw_from_quat(truth.interpolate(o.t_s).q_n_b));
    sum_e2 += e * e;
    if (o.sigma_rad > 0) sum_z2 += (e / o.sigma_rad) * (e / o.sigma_rad);
    sum_crb2 += o.crb_sigma_rad * o.crb_sigma_rad;
    ++n;
  }
  const double N = static_cast<double>(n);
  v["winta_window_yaw_error_rms_deg"] = n ? std::sqrt(sum_e2 / N) * kRadToDeg : kNaN;
  v["winta_sigma_calibration"] = n ? std::sqrt(sum_z2 / N) : kNaN;
  v["winta_crb_efficiency"] = n && sum_e2 > 0 ? std::sqrt(sum_crb2 / sum_e2) : kNaN;
}

}  // namespace winta::eval

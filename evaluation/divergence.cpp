#include "evaluation/divergence.h"

#include <cmath>
#include <functional>

#include "core/rotation.h"

namespace winta::eval {
namespace {

// error(e) in the bound's unit, nees(e) the matching NEES (NaN if none).
Divergence find_span(const std::vector<ErrorSample>& errors, double onset_s, double bound, double k,
                     double min_duration_s, const std::function<double(const ErrorSample&)>& error,
                     const std::function<double(const ErrorSample&)>& nees) {
  Divergence d;
  bool converged = false, in_span = false;
  double span_begin = 0.0, span_max = 0.0;
  for (const ErrorSample& e : errors) {
    if (e.t_s < onset_s || !e.finite) continue;
    const double err = error(e);
    if (!std::isfinite(err)) continue;
    if (!converged) { converged = err < bound; continue; }
    const double n = nees(e);
    const bool beyond = err > bound && (!std::isfinite(n) || n > k * k);
    if (!beyond) { in_span = false; continue; }
    if (!in_span) { in_span = true; span_begin = e.t_s; span_max = 0.0; }
    span_max = std::max(span_max, err);
    if (e.t_s - span_begin >= min_duration_s) {
      d.diverged = true;
      d.t_begin_s = span_begin;
      d.max_error = span_max;
      return d;
    }
  }
  return d;
}

}  // namespace

Divergence heading_divergence(const std::vector<ErrorSample>& errors, double onset_s, const DivergenceOptions& o) {
  return find_span(
      errors, onset_s, o.heading_bound_deg, o.sigma_factor, o.min_duration_s,
      [](const ErrorSample& e) { return e.has_attitude ? std::abs(e.heading_err_rad) * kRadToDeg : NAN; },
      [](const ErrorSample& e) { return e.nees_heading; });
}

Divergence position_divergence(const std::vector<ErrorSample>& errors, double onset_s, const DivergenceOptions& o) {
  return find_span(
      errors, onset_s, o.position_bound_m, o.sigma_factor, o.min_duration_s,
      [](const ErrorSample& e) { return e.e_p_n_m.norm(); }, [](const ErrorSample& e) { return e.nees_position; });
}

}  // namespace winta::eval

#include "sim/gnss/gnss_options.h"

#include <cmath>

namespace winta::sim {

double GnssStateError::total_h_m() const { return std::hypot(white_h_m, gm_h_m); }
double GnssStateError::total_v_m() const { return std::hypot(white_v_m, gm_v_m); }

const GnssStateError& GnssOptions::error_of(GnssStatus s) const {
  switch (s) {
    case GnssStatus::Fix: return fix;
    case GnssStatus::Float: return flt;
    case GnssStatus::Dgps: return dgps;
    default: return single;
  }
}

std::vector<std::string> GnssOptions::validate() const {
  std::vector<std::string> e;
  auto nonneg = [&e](double v, const std::string& name) {
    if (!(v >= 0.0) || !std::isfinite(v)) e.push_back(name + " must be finite and >= 0");
  };
  if (!(rate_hz > 0.0) || rate_hz > 100.0) e.push_back("rate_hz must be in (0, 100]");
  for (std::size_t i = 0; i < outages.size(); ++i) {
    if (!(outages[i].duration_s >= 0.0)) e.push_back("outages[" + std::to_string(i) + "].duration_s must be >= 0");
    if (!std::isfinite(outages[i].start_s)) e.push_back("outages[" + std::to_string(i) + "].start_s must be finite");
  }
  const std::pair<const GnssStateError*, const char*> states[] = {
      {&fix, "fix"}, {&flt, "float"}, {&dgps, "dgps"}, {&single, "single"}};
  for (const auto& [st, name] : states) {
    const std::string n(name);
    nonneg(st->white_h_m, n + ".white_h_m");
    nonneg(st->white_v_m, n + ".white_v_m");
    nonneg(st->gm_h_m, n + ".gm_h_m");
    nonneg(st->gm_v_m, n + ".gm_v_m");
    nonneg(st->ppm, n + ".ppm");
    if (!(st->gm_tau_s > 0.0)) e.push_back(n + ".gm_tau_s must be > 0");
    if (!(st->total_h_m() > 0.0)) e.push_back(n + ": horizontal sigma (white_h_m, gm_h_m) must not both be 0");
    if (!(st->total_v_m() > 0.0)) e.push_back(n + ": vertical sigma (white_v_m, gm_v_m) must not both be 0");
  }
  if (!(pdop_nominal > 0.0)) e.push_back("pdop_nominal must be > 0");
  const std::pair<const GnssStateRequirement*, const char*> reqs[] = {
      {&req_fix, "req_fix"}, {&req_float, "req_float"}, {&req_dgps, "req_dgps"}, {&req_single, "req_single"}};
  for (const auto& [r, name] : reqs) {
    if (r->min_sats < 4) e.push_back(std::string(name) + ".min_sats must be >= 4 (a position needs 4)");
    if (!(r->max_pdop > 0.0)) e.push_back(std::string(name) + ".max_pdop must be > 0");
  }
  nonneg(dwell_single_s, "dwell_single_s");
  nonneg(dwell_dgps_s, "dwell_dgps_s");
  nonneg(dwell_float_s, "dwell_float_s");
  if (!(dwell_jitter >= 0.0 && dwell_jitter < 1.0)) e.push_back("dwell_jitter must be in [0, 1)");
  if (!(sigma_optimism > 0.0)) e.push_back("sigma_optimism must be > 0");
  nonneg(multipath_rate_per_min, "multipath_rate_per_min");
  nonneg(multipath_occlusion_gain, "multipath_occlusion_gain");
  nonneg(multipath_duration_min_s, "multipath_duration_min_s");
  if (!(multipath_duration_max_s >= multipath_duration_min_s))
    e.push_back("multipath_duration_max_s must be >= multipath_duration_min_s");
  nonneg(multipath_bias_h_m, "multipath_bias_h_m");
  nonneg(multipath_bias_v_m, "multipath_bias_v_m");
  for (std::size_t i = 0; i < multipath_scheduled.size(); ++i)
    if (!(multipath_scheduled[i].duration_s >= 0.0))
      e.push_back("multipath_scheduled[" + std::to_string(i) + "].duration_s must be >= 0");
  if (!(false_fix_rate_per_hour >= 0.0 && false_fix_rate_per_hour <= 1e6))
    e.push_back("false_fix_rate_per_hour must be in [0, 1e6]");
  if (!(false_fix_error_m >= 0.0 && false_fix_error_m <= 100.0)) e.push_back("false_fix_error_m must be in [0, 100]");
  if (!(false_fix_duration_s > 0.0 && false_fix_duration_s <= 86400.0))
    e.push_back("false_fix_duration_s must be in (0, 86400]");
  if (num_satellites < 4 || num_satellites > 200) e.push_back("num_satellites must be in [4, 200]");
  if (!(elevation_mask_deg >= 0.0 && elevation_mask_deg < 90.0)) e.push_back("elevation_mask_deg must be in [0, 90)");
  if (!(sat_period_s > 3600.0)) e.push_back("sat_period_s must be > 3600 (orbit above the Earth)");
  if (num_orbit_planes < 1 || num_orbit_planes > num_satellites) e.push_back("num_orbit_planes must be in [1, num_satellites]");
  if (!(orbit_inclination_deg >= 0.0 && orbit_inclination_deg <= 180.0)) e.push_back("orbit_inclination_deg must be in [0, 180]");
  return e;
}

}  // namespace winta::sim

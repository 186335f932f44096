#include "estimator/methods/estimator_options.h"

#include <cmath>

namespace winta::est {

std::vector<std::string> EstimatorOptions::validate() const {
  std::vector<std::string> bad;
  for (const auto& e : ekf.validate()) bad.push_back("ekf." + e);
  for (const auto& e : init.validate()) bad.push_back("init." + e);
  for (const auto& e : winta.validate()) bad.push_back("winta." + e);
  auto positive = [&](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) bad.push_back(std::string(name) + " must be > 0");
  };
  positive(output_rate_hz, "output_rate_hz");
  positive(sigma_scale_fix, "sigma_scale_fix");
  positive(sigma_scale_float, "sigma_scale_float");
  positive(sigma_scale_dgps, "sigma_scale_dgps");
  positive(sigma_scale_single, "sigma_scale_single");
  positive(gnss_sigma_floor_m, "gnss_sigma_floor_m");
  if (!(gnss_nis_gate >= 0.0)) bad.push_back("gnss_nis_gate must be >= 0 (0 = off)");
  positive(zupt_sigma_mps, "zupt_sigma_mps");
  positive(zupt_rate_hz, "zupt_rate_hz");
  if (!(nhc_sigma_mps >= 0.0) || !std::isfinite(nhc_sigma_mps)) bad.push_back("nhc_sigma_mps must be >= 0");
  positive(lio_velocity_sigma_mps, "lio_velocity_sigma_mps");
  positive(lio_update_rate_hz, "lio_update_rate_hz");
  positive(lio_pose.anchor_yaw_sigma_rad, "lio_pose.anchor_yaw_sigma_rad");
  positive(lio_pose.position_sigma_floor_m, "lio_pose.position_sigma_floor_m");
  positive(lio_pose.yaw_sigma_floor_rad, "lio_pose.yaw_sigma_floor_rad");
  auto nonneg = [&](double v, const char* name) {
    if (!(v >= 0.0) || !std::isfinite(v)) bad.push_back(std::string(name) + " must be >= 0");
  };
  nonneg(lio_velocity_correlation_s, "lio_velocity_correlation_s");
  nonneg(lio_velocity_nis_gate, "lio_velocity_nis_gate");
  nonneg(lio_drift_yaw_rad2_per_m, "lio_drift_yaw_rad2_per_m");
  nonneg(lio_drift_pos_h_m2_per_m, "lio_drift_pos_h_m2_per_m");
  nonneg(lio_drift_pos_v_m2_per_m, "lio_drift_pos_v_m2_per_m");
  nonneg(lio_drift_degenerate_scale_sigma, "lio_drift_degenerate_scale_sigma");
  if (!(lio_drift_degenerate_factor >= 1.0) || !std::isfinite(lio_drift_degenerate_factor))
    bad.push_back("lio_drift_degenerate_factor must be >= 1");
  if (!(course_min_speed_mps >= 0.0)) bad.push_back("course_min_speed_mps must be >= 0");
  return bad;
}

}  // namespace winta::est

#include "estimator/winta/winta_options.h"

#include <cmath>

namespace winta::est {

std::vector<std::string> WintaOptions::validate() const {
  std::vector<std::string> bad;
  auto need = [&bad](bool ok, const char* what) {
    if (!ok) bad.emplace_back(what);
  };
  auto pos = [](double v) { return std::isfinite(v) && v > 0.0; };
  auto nonneg = [](double v) { return std::isfinite(v) && v >= 0.0; };
  need(window_size >= 3, "window_size: must be >= 3 (a yaw + 3-D translation fit needs 3 epochs)");
  need(pos(tau_sigma_m), "tau_sigma_m: must be > 0 [m]");
  need(std::isfinite(tau_eta) && tau_eta >= -1.0 && tau_eta < 1.0, "tau_eta: must be in [-1, 1)");
  need(nonneg(pcc_min_std_m), "pcc_min_std_m: must be >= 0 [m]");
  need(nonneg(pcc_noise_factor), "pcc_noise_factor: must be >= 0");
  need(pos(max_speed_mismatch_rel), "max_speed_mismatch_rel: must be > 0");
  need(nonneg(max_speed_mismatch_abs_m), "max_speed_mismatch_abs_m: must be >= 0 [m]");
  need(nonneg(min_window_distance_m), "min_window_distance_m: must be >= 0 [m]");
  need(nonneg(periodic_retrigger_s), "periodic_retrigger_s: must be >= 0 [s] (0 = off)");
  need(pos(outage_gap_s), "outage_gap_s: must be > 0 [s]");
  need(min_status != GnssStatus::None, "min_status: must be better than none");
  need(pos(max_epoch_sigma_m), "max_epoch_sigma_m: must be > 0 [m]");
  need(pos(max_match_dt_s), "max_match_dt_s: must be > 0 [s]");
  need(nonneg(lio_velocity_sigma_mps), "lio_velocity_sigma_mps: must be >= 0 [m/s]");
  need(std::isfinite(w_min) && w_min > 0.0 && w_min <= 1.0, "w_min: must be in (0, 1]");
  need(ceres_max_iterations >= 0, "ceres_max_iterations: must be >= 0");
  need(pos(reliability_max_yaw_diff_rad), "reliability_max_yaw_diff_rad: must be > 0 [rad]");
  need(nonneg(reliability_sigma_factor), "reliability_sigma_factor: must be >= 0");
  need(pos(reliability_max_residual_m), "reliability_max_residual_m: must be > 0 [m]");
  need(pos(sigma0_rad_per_m), "sigma0_rad_per_m: must be > 0 [rad/m]");
  need(pos(sigma_psi_min_rad), "sigma_psi_min_rad: must be > 0 [rad]");
  need(std::isfinite(injection_weight) && injection_weight > 0.0 && injection_weight <= 1.0,
       "injection_weight: must be in (0, 1]");
  need(std::isfinite(informative_sigma_ratio) && informative_sigma_ratio >= 0.0,
       "informative_sigma_ratio: must be >= 0 (0 = no gate) [-]");
  need(!method.empty(), "method: must not be empty");
  return bad;
}

}  // namespace winta::est

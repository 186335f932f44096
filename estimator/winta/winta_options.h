#pragma once
// Options of the WinTA-GIL pipeline (paper Section III, Eq. 1-12). Plain struct with defaults;
// the lead maps the scenario's `estimator` JSON block onto it. Units are SI (m, s, rad).
#include <string>
#include <vector>

#include "core/gnss_sample.h"

namespace winta::est {

struct WintaOptions {
  // --- Adaptive trigger (Eq. 1-5) ---
  int window_size = 10;                 // N: GNSS epochs per sliding window [-], >= 3. Default 10.
  double tau_sigma_m = 0.10;            // tau_sigma: max mean composite sigma of the window (Eq. 2) [m]. Default 0.10.
  double tau_eta = 0.90;                // tau_eta: min Pearson correlation of displacement magnitudes (Eq. 4) [-]. Default 0.90.
  double pcc_min_std_m = 0.05;          // std-dev floor of the per-epoch displacement magnitudes below which the PCC is
                                        // treated as undefined (constant speed) [m]. Default 0.05.
  double pcc_noise_factor = 3.0;        // the floor is also at least pcc_noise_factor*sqrt(2)*sigma_bar_G (GNSS noise on a
                                        // displacement) [-]. Default 3.
  double max_speed_mismatch_rel = 0.25; // LIO vs GNSS mean displacement magnitudes must agree within this fraction of the
                                        // GNSS one (always checked; the only shape check when the PCC is undefined) [-]. Default 0.25.
  double max_speed_mismatch_abs_m = 0.05;  // ... or within this absolute amount per epoch [m]. Default 0.05.
  double min_window_distance_m = 3.0;   // min GNSS path length in the window: yaw is unobservable when static; also the
                                        // motion-onset detector at startup [m]. Default 3.0.
  double periodic_retrigger_s = 0.0;    // in steady state, re-run the alignment this long after the last injection [s];
                                        // 0 = off (the paper re-triggers only at startup and after GNSS recovery). Default 0.
  double outage_gap_s = 1.5;            // time since the last usable GNSS epoch that counts as an outage [s]. Default 1.5.

  // --- GNSS quality filter (Section III-C) ---
  bool quality_filter = true;           // drop epochs failing the two thresholds below; false = `no_quality_filter` ablation
                                        // (every epoch with a position, FLOAT/SINGLE included, is used). Default true.
  GnssStatus min_status = GnssStatus::Fix;  // worst accepted solution status. Default Fix.
  double max_epoch_sigma_m = 0.10;      // max composite sigma_k (Eq. 1) of one epoch [m]. Default 0.10.

  // --- Matched pairs (Eq. 6-8) ---
  bool imu_compensation = true;         // propagate the LIO pose to the GNSS time with gyro + LIO velocity (Eq. 6-7,
                                        // evident intent); false = `no_imu_comp` ablation (nearest-time sample). Default true.
  double max_match_dt_s = 0.2;          // max |t_gnss - t_lio| of a pair; farther epochs have no pair [s]. Default 0.2.
  double lio_velocity_sigma_mps = 0.05; // 1-sigma LIO velocity error used to inflate Sigma_k by (sigma_v*dt)^2 [m/s]. Default 0.05.
  bool skip_degenerate_lio = true;      // never match a LIO sample flagged degenerate. Default true.

  // --- Windowed alignment (Eq. 9-11) ---
  double w_min = 0.05;                  // lower bound of each quality factor in w_k (Eq. 9) [-]. Default 0.05.
  int ceres_max_iterations = 20;        // Ceres refinement iterations after the closed-form start [-]. Default 20.

  // --- Reliability check (heading variation within the window) ---
  double reliability_max_yaw_diff_rad = 0.0087;  // accept if the two half-window yaws differ by less than this [rad] ...
                                                 // Default 0.0087 (0.5 deg).
  double reliability_sigma_factor = 4.0;         // ... or less than this many predicted sigmas of the difference [-]. Default 4.
  double reliability_max_residual_m = 0.20;      // reject if the residual RMS Delta P exceeds this [m]. Default 0.20.

  // --- Heading update (Eq. 12) ---
  double sigma0_rad_per_m = 0.2;        // sigma_0 of Eq. 12: sigma_psi = sigma_0 * Delta P [rad/m]. Default 0.2 (1 cm -> 0.11 deg).
  double sigma_psi_min_rad = 0.001;     // floor of sigma_psi so that Delta P ~ 0 never gives a zero variance [rad]. Default 0.001.
  bool geometric_sigma_floor = false;   // also floor sigma_psi at the weighted-LS yaw sigma of the window geometry.
                                        // Default false (paper); winta_gil_consistent sets it (WintaConsistency).
  double injection_weight = 1.0;        // w in (0, 1]: injected information scaled by w, sigma = sigma_psi/sqrt(w);
                                        // 0.5 = `half_weight` ablation. Default 1.0.
  // The window re-uses GNSS epochs the EKF has already fused, so the window yaw and the filter yaw
  // are correlated (math.md, "Re-used GNSS information"). The paper injects an independent Eq. 12
  // observation, always: both off here (winta_gil and its ablations); winta_gil_consistent turns
  // them on from EstimatorOptions::winta_consistent, the one place they are configured.
  bool discount_reused_gnss = false;    // inject only the information the filter lacks: 1/s'^2 = 1/s^2 - 1/P_yaw
                                        // (shared part assumed maximal); never inject when s >= sqrt(P_yaw). Default false.
  double informative_sigma_ratio = 0.0; // inject only when sigma (after the weight) <= this * the filter's yaw sigma;
                                        // 0 = no gate [-]. Default 0.

  // --- Logging ---
  std::string method = "winta_gil";     // method name written into every Event (set by the runner for ablations).

  // Names every field that is out of range (empty = valid).
  std::vector<std::string> validate() const;
};

}  // namespace winta::est

#pragma once
// What WinTA-GIL decided over a run, as plain counts and the injected observations, so that a
// run record can say how often it injected, why it refused, and (against truth, in evaluation)
// how good each injected window was.
#include <map>
#include <string>
#include <vector>

namespace winta::est {

struct WintaInjection {
  double t_s = 0.0;             // time of the observation (newest epoch of the window) [s]
  double yaw_rad = 0.0;         // injected body yaw [rad]
  double sigma_rad = 0.0;       // sigma used in the EKF update [rad]
  double crb_sigma_rad = 0.0;   // Cramer-Rao yaw sigma of the window's geometry and reported GNSS sigma [rad]
  int trigger_state = 0;        // TriggerState at the decision (0 startup, 1 steady, 3 recovery)
};

// Every reason WintaGil counts a refusal under (trigger: adaptive_trigger.h; reliability:
// reliability_check.h; "not_informative": the consistent variant's gate), so that a run record
// can list all of them, zeros included.
inline const std::vector<std::string>& winta_rejection_reasons() {
  static const std::vector<std::string> reasons = {
      "lio_missing",  "too_few_epochs",     "sigma_bar_above_tau",    "not_moving",
      "speed_mismatch", "eta_below_tau",    "align_failed",           "residual_too_large",
      "half_window_unsolvable", "yaw_variation", "not_informative"};
  return reasons;
}

struct WintaDecisions {
  int windows = 0;                          // full windows evaluated
  int injections = 0;                       // observations handed to the filter
  std::map<std::string, int> rejections;    // reason -> count (trigger, alignment, reliability, gate)
  std::vector<WintaInjection> injected;     // in time order
};

}  // namespace winta::est

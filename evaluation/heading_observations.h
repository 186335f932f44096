#pragma once
// How good the heading observations a method injected were, against truth, and when they came
// (estimator/docs/math.md, "Cramer-Rao bound of a window"). Keys added to a method's metrics:
//   winta_first_injection_after_onset_s      first observation - motion onset (NaN if none)
//   winta_first_injection_after_recovery_s   first observation after the first GNSS return - that
//                                            return (NaN if none, absent without a recovery)
//   winta_window_yaw_error_rms_deg           RMS of (injected yaw - true yaw)
//   winta_sigma_calibration                  RMS of (error / injected sigma): 1 = honest sigma
//   winta_crb_efficiency                     RMS Cramer-Rao sigma / RMS error: <= 1 up to noise;
//                                            1 = the window extracts all the geometry offers
#include <map>
#include <string>
#include <vector>

#include "core/truth.h"
#include "evaluation/evaluation_context.h"

namespace winta::eval {

struct HeadingObservationRecord {
  double t_s = 0.0;
  double yaw_rad = 0.0;        // injected body yaw in n
  double sigma_rad = 0.0;      // sigma used in the update
  double crb_sigma_rad = 0.0;  // Cramer-Rao sigma of the window
};

void add_heading_observation_metrics(const std::vector<HeadingObservationRecord>& observations,
                                     const TruthTrajectory& truth, const EvaluationContext& ctx,
                                     std::map<std::string, double>& values);

}  // namespace winta::eval

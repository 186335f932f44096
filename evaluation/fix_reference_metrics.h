#pragma once
// Scores of a trajectory when there is no truth: against RTK fixes held back inside simulated
// GNSS outages, against the GNSS course over ground, and (exported runs) against a .nav truth.
//
// Metrics (metrics.json, methods.<name>.* of `winta replay`):
//   outage_max_drift_m / outage_rms_drift_m   3-D distance between the method's antenna position
//       (p_n_b + R_n_b l_b, interpolated to the epoch) and the held-back Q=1 fixes inside the
//       outage windows; *_horizontal_m the same in N/E only; outage_<i>_max_drift_m per window.
//       gnss_only has no output inside an outage, so its figure is the linear interpolation
//       across the gap (what "hold the RTK track" gives).
//   heading_vs_course_rms_deg / _median_deg / _median_abs_deg / _count: body yaw minus the
//       course over ground from the reference positions (central difference over
//       course_window_s), wrapped, at Q=1 epochs faster than heading_min_speed_mps. Includes
//       sideslip (a car's true yaw differs from its course by ~1 deg in turns).
//   gnss_residual_rms_m: antenna residual at the GNSS epochs the estimators did see.
//   truth_position_rms_m / truth_yaw_rms_deg: only when a truth is given.
// Every figure without samples is NaN.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "core/gnss_sample.h"
#include "core/time_window.h"
#include "core/trajectory.h"
#include "core/truth.h"

namespace winta::eval {

struct FixReferenceOptions {
  double heading_min_speed_mps = 5.0;  // [m/s] heading agreement with the course above this speed (default 5)
  double course_window_s = 0.5;        // [s] course from positions +- half this window (default 0.5)
};

struct FixReferenceMetrics {
  int outage_reference_epochs = 0;       // held-back fixes inside the method's span
  int outage_reference_missing = 0;      // held-back fixes outside it
  double outage_max_drift_m = 0.0, outage_rms_drift_m = 0.0;                        // [m]
  double outage_max_drift_horizontal_m = 0.0, outage_rms_drift_horizontal_m = 0.0;  // [m]
  std::vector<double> outage_max_drift_per_window_m;  // [m] one per outage window
  double gnss_residual_rms_m = 0.0;      // [m]
  double heading_vs_course_rms_deg = 0.0, heading_vs_course_median_deg = 0.0, heading_vs_course_median_abs_deg = 0.0;
  std::size_t heading_vs_course_count = 0;
  bool has_truth = false;                // the truth_* figures below are set
  double truth_position_rms_m = 0.0, truth_yaw_rms_deg = 0.0;
};

// What a method is scored against. held_back: the withheld Q=1 fixes; windows: the outage
// windows [start, end) they came from; seen: the epochs the estimators were given; all_epochs:
// every epoch of the log (the course reference); truth: null when there is none.
struct FixReference {
  const std::vector<GnssSample>& held_back;
  const std::vector<TimeWindow>& windows;
  const std::vector<GnssSample>& seen;
  const std::vector<GnssSample>& all_epochs;
  const TruthTrajectory* truth;
};

FixReferenceMetrics evaluate_against_fixes(const Trajectory& est, const Eigen::Vector3d& p_b_antenna_m,
                                           const FixReference& ref, const FixReferenceOptions& opts);

// Horizontal course and speed over ground at epoch i from the positions of `g` (central
// difference over +- window_s / 2); false when the window holds one epoch only.
bool course_over_ground(const std::vector<GnssSample>& g, std::size_t i, double window_s, double& course_rad,
                        double& speed_mps);

}  // namespace winta::eval

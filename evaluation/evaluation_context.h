#pragma once
// What the metrics need to know about a run besides the two trajectories: when the vehicle
// started moving, when GNSS was unavailable, and the evaluation windows.
#include <string>
#include <utility>
#include <vector>

#include "evaluation/divergence.h"
#include "evaluation/trajectory_metrics.h"

namespace winta::eval {

struct EvaluationOptions {
  double startup_window_s = 20.0;        // [s] length of the startup phase after motion onset (default 20)
  double recovery_window_s = 30.0;       // [s] length of each recovery window after GNSS returns (default 30)
  double divergence_position_m = 1000.0; // [m] position error above which a run counts as diverged (default 1 km)
  double max_jump_gap_s = 2.0;           // [s] recovery jump is only measured if the estimate has samples
                                         //     this close on both sides of the first GNSS epoch (default 2)
  double truth_tolerance_s = 1e-6;       // [s] estimate samples further than this outside the truth span
                                         //     are ignored (truth is never extrapolated) (default 1e-6)
  bool per_recovery_metrics = true;      // also emit recovery_<i>_* keys, i = 1.. (default true)
  // [s] the *_acting_* windows start this long after motion onset / GNSS return and last
  // startup_window_s / recovery_window_s: they leave out the span before a method's first window
  // can act. 10 s = N / rate of the paper's N = 10 at 1 Hz, the time N FIX epochs take after GNSS
  // returns; at startup a window may hold standstill epochs and act sooner (the runs' own
  // winta_first_injection_after_onset_s says when). The startup_* / recovery_* windows (delay 0)
  // stay as they are. (default 10)
  double acting_delay_s = 10.0;
  DivergenceOptions divergence;          // when a method counts as diverged (divergence.h)
  TrajectoryMetricsOptions trajectory;   // RPE deltas and KITTI segments of the evo-style metrics
                                         //     (trajectory_metrics.h; not a scenario key)

  // Names every bad field; empty when valid.
  std::vector<std::string> validate() const;
};

struct EvaluationContext {
  double motion_onset_s = 0.0;  // [s] time the vehicle starts moving (start of startup/convergence)
  // [start, end] [s] intervals when GNSS was unavailable (sorted, disjoint; see gnss_outages.h);
  // end = +inf for an outage that lasts to the end of the data (no recovery then).
  std::vector<std::pair<double, double>> gnss_outages_s;
  // The same, counting any usable solution (SINGLE and better) as available: recovery from the
  // first epoch back, where gnss_outages_s (FIX by default) gives it from the first FIX back.
  // Empty = not derived (the first-epoch recovery metrics are then absent).
  std::vector<std::pair<double, double>> gnss_gaps_any_s;
  EvaluationOptions opts;
};

}  // namespace winta::eval

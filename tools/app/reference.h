#pragma once
// What a run's methods are scored against. A simulation has the truth; a replay has the RTK
// fixes it held back inside its simulated outages (and, for an exported run, a .nav truth).
#include <vector>

#include "core/gnss_sample.h"
#include "core/time_window.h"
#include "core/truth.h"

namespace winta::app {

enum class ReferenceKind {
  Truth,          // every method scored against truth (evaluation/metrics.h)
  HeldBackFixes,  // scored against withheld fixes and the course (evaluation/fix_reference_metrics.h)
};

struct Reference {
  ReferenceKind kind = ReferenceKind::Truth;
  TruthTrajectory truth;                   // Truth; HeldBackFixes only when has_truth
  bool has_truth = false;
  double motion_onset_s = 0.0;             // Truth: start of startup and convergence [s]
  // Truth: outages derived from the stream the estimators saw (evaluation/gnss_outages.h);
  // HeldBackFixes: the scheduled windows [start, end) whose epochs were withheld.
  std::vector<TimeWindow> gnss_outages_s;
  std::vector<TimeWindow> gnss_gaps_any_s;  // Truth: the same, any usable solution counting as available
  std::vector<GnssSample> held_back;       // HeldBackFixes: the withheld Q=1 epochs inside the outages
  std::vector<GnssSample> all_gnss;        // HeldBackFixes: every epoch of the log (course reference)
};

}  // namespace winta::app

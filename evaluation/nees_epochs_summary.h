#pragma once
// A batch's per-epoch NEES (nees_epochs.h) from its sidecar nees_epochs.jsonl (nees_epochs_log.h)
// and its run records, per method: heading (1 dof) and position (3 dof), the mean over the runs at
// each epoch against the chi2(M dof)/M interval and the fraction of epochs inside it.
// Runs enter in run-index order and a method's series is left out of a run in which the method
// failed (as summarize_batch leaves out its metrics), so the result is the same bytes whatever
// order the runs finished in and however the batch was split, resumed or merged.
#include <cstddef>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evaluation/nees_epochs.h"
#include "evaluation/run_record.h"

namespace winta::eval {

struct NeesBatchOptions {
  double level = 0.95;  // two-sided interval of the per-epoch mean (ov_eval's 95 %)
  int min_runs = 2;     // an epoch with fewer runs is left out
};

struct MethodNeesSummary {
  int heading_runs = 0, position_runs = 0;  // runs whose series entered
  NeesEpochSummary heading, position;        // epochs == 0 when no run had the series
};

struct NeesBatchSummary {
  double period_s = 0.0;                          // the epoch grid of the runs (0 without any)
  double level = 0.95;                            // of the intervals
  std::size_t runs = 0;                           // records with a sidecar line
  std::size_t runs_without_series = 0;            // records without one (e.g. written by an older winta)
  std::size_t runs_other_period = 0;              // lines on another grid than the first run's (left out)
  std::map<std::string, MethodNeesSummary> methods;
};

// Reads `sidecar_path` twice (an index of the lines, then line by line in run order), so memory
// stays at one run's series plus the per-epoch sums. A line whose seed differs from its record's
// throws std::runtime_error naming the file and the run (the sidecar of another batch); lines of
// runs without a record are ignored.
NeesBatchSummary summarize_nees_epochs(const std::string& sidecar_path, const std::vector<RunRecord>& records,
                                       const NeesBatchOptions& opts = {});

// summary.json's "nees_epochs": {"period_s", "level", "runs", "runs_without_series", "methods":
// {<method>: {"heading"|"position": {dof, level, epochs, runs, fraction_inside, fraction_above,
// mean_over_epochs}}}} (no per-epoch arrays; NaN -> null).
nlohmann::json nees_summary_json(const NeesBatchSummary& s);
// nees_epochs.json: the same with each quantity's per-epoch arrays (to_json(NeesEpochSummary)).
nlohmann::json nees_epochs_json(const NeesBatchSummary& s);

// The summary.md section: per method the fraction of epochs inside the interval, heading and position.
void write_nees_markdown(std::ostream& out, const NeesBatchSummary& s);

}  // namespace winta::eval

#pragma once
// Batch summary (summary.json) from run records:
//   runs:     {total, ok, failed}
//   methods:  <method>.<metric> -> {mean, std, median, p5, p95, ci95: [lo, hi], n}
//   failures: <method> -> number of runs in which the method failed (metric "failed" == 1, or
//             missing from a run that lists other methods)
//   diverged: <method> -> number of runs in which the method diverged (metric "diverged" == 1,
//             divergence.h); those runs are kept in every statistic
//   paired:   <ref>_vs_<other>.<metric> -> {wilcoxon_p, win_rate, median_diff, n} for every
//             reference method (default winta_gil, winta_gil_consistent and baseline) against every other method;
//             win_rate = fraction of runs where ref's value < other's (lower is better).
// Records are sorted by run index first, so the numbers do not depend on completion order or
// on how shards were merged. Values that are NaN (or from failed methods, unless
// include_failed) are left out; a pair is used only when both values are present.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evaluation/run_record.h"
#include "evaluation/statistics.h"
#include "evaluation/wilcoxon.h"

namespace winta::eval {

struct SummaryOptions {
  BootstrapOptions bootstrap;                                   // CI of the mean (B = 2000, 95 %)
  WilcoxonOptions wilcoxon;                                     // paired test settings
  std::vector<std::string> references = {"winta_gil", "winta_gil_consistent", "baseline"};  // compared pairwise to all others
  bool include_failed = false;   // use metric values of failed methods too (default false)
  // metrics not summarised (bookkeeping keys); default: "failed", "num_samples", the divergence times
  std::vector<std::string> skip_metrics = {"failed", "num_samples", "heading_diverged_at_s", "position_diverged_at_s"};
  bool per_recovery = false;     // also summarise recovery_<i>_* keys (default false)

  std::vector<std::string> validate() const;
};

nlohmann::json summarize_batch(const std::vector<RunRecord>& records, const SummaryOptions& opts = {});

// JSON of one SampleSummary ({mean, std, median, p5, p95, ci95: [lo, hi], n}; NaN -> null).
nlohmann::json to_json(const SampleSummary& s);

// Values of one metric of one method, ordered by run index (NaN where absent/failed).
std::vector<double> metric_column(const std::vector<RunRecord>& sorted_records, const std::string& method,
                                  const std::string& metric, bool include_failed = false);

}  // namespace winta::eval

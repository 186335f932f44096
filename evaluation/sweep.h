#pragma once
// Parameter sweeps: every point is a Monte-Carlo batch (same run seeds at every point, common
// random numbers). Builds sweep.json:
//   {"kind": "grid" | "sampled",
//    "params": [names...],
//    "points": [{"index": i, "params": {name: value}, "runs": n,
//                "methods": {method: {metric: {mean, std, median, p5, p95, ci95, n}}},
//                "paired": {"<a>_vs_<b>": {metric: {mean_diff, ci95, median_diff, wilcoxon_p, win_rate, n}}},
//                "failures": {method: count}}, ...],
//    "sobol": {metric: {method: {param: {"S1", "S1_ci": [lo, hi], "ST", "ST_ci": [lo, hi]}}}},
//    "sobol_paired": {metric: {"<a>_vs_<b>": {param: {...as above...}}}}}
// A parameter value is any JSON scalar (number, boolean, string), as given to --set.
// "paired": per point, the run-by-run differences a - b of the pairs in SweepOptions::pairs
// (runs where both values exist; common random numbers make the pairing meaningful). The
// per-run values themselves stay in each point's runs.jsonl.
// "sobol" only for sampled sweeps laid out as a Saltelli design (points in design order); the
// model output of a point is the mean of the metric over its runs ("sobol_paired": the mean of
// the paired difference over its runs).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evaluation/run_record.h"
#include "evaluation/sobol_indices.h"
#include "evaluation/statistics.h"

namespace winta::eval {

using ParamPoint = std::map<std::string, nlohmann::json>;  // parameter name -> value (JSON scalar)

struct SweepPoint {
  ParamPoint params;                     // parameter name -> value at this point
  std::vector<RunRecord> runs;           // the point's batch (any order)
};

struct SweepOptions {
  // metrics tabulated and analysed; empty = every metric found (default: the headline metrics)
  std::vector<std::string> metrics = {"heading_rmse_deg", "position_rmse_m", "startup_heading_rmse_deg",
                                      "recovery_heading_rmse_deg", "recovery_position_rmse_m",
                                      "convergence_time_s", "startup_acting_heading_rmse_deg",
                                      "recovery_acting_heading_rmse_deg"};
  // paired differences a - b per point (pairs whose methods are absent are skipped)
  std::vector<std::pair<std::string, std::string>> pairs = {
      {"winta_gil", "baseline"}, {"winta_gil_consistent", "baseline"},
      {"winta_gil", "gnss_ins"}, {"winta_gil_consistent", "gnss_ins"}, {"baseline", "gnss_ins"}};
  BootstrapOptions bootstrap;  // CI of each point's mean (B = 2000 default; lower it for big sweeps)
  SobolIndexOptions sobol;     // bootstrap of the Sobol indices
};

struct SaltelliLayout {
  std::size_t n_base = 0;              // N of the design
  std::vector<std::string> param_names;  // d names, in design column order
};

nlohmann::json make_sweep_json(const std::vector<SweepPoint>& points, const SweepOptions& opts,
                               const std::optional<SaltelliLayout>& saltelli = std::nullopt);

// A parameter value as a table cell: numbers with `digits` significant digits, strings bare.
std::string format_param_cell(const nlohmann::json& value, int digits = 3);

// Markdown table of one metric of one method over the points: parameters, mean, median, CI, n.
std::string sweep_table_markdown(const nlohmann::json& sweep, const std::string& method, const std::string& metric,
                                 int digits = 3);

// All tables of one method: one per metric found in the sweep, then the Sobol indices (if any).
std::string sweep_markdown(const nlohmann::json& sweep, const std::string& method = "winta_gil", int digits = 3);

}  // namespace winta::eval

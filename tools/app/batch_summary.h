#pragma once
// Summary files of a finished batch: summary.json (per method and metric: mean, std, median,
// p5, p95, bootstrap CI; failures; paired Wilcoxon tests), summary.md and summary.tex (tables
// laid out like the paper's Tables II and III and the ablation table). When DIR holds the sidecar
// nees_epochs.jsonl, also the per-epoch NEES (evaluation/nees_epochs_summary.h): summary.json's
// "nees_epochs" (fractions of epochs inside the interval per method), its section at the end of
// summary.md, and nees_epochs.json with the per-epoch values (for the report's figure).
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evaluation/run_record.h"

namespace winta::app {

nlohmann::json write_batch_summary(const std::string& dir, const std::string& scenario_name,
                                   const std::vector<eval::RunRecord>& records);

// Compact console table: per method the mean and 95 % CI of the headline metrics.
void print_summary_table(std::ostream& os, const nlohmann::json& summary);

}  // namespace winta::app

#pragma once
// Paper-style tables from one or more summary.json objects, as Markdown and LaTeX (booktabs):
//  - Table II layout: heading RMSE per method; one row per scenario (+ "Average" of the means);
//    columns lio_only, gnss_ins, baseline, winta_gil, winta_gil_consistent (display names from
//    method_labels.h).
//  - Table III layout, per scenario: rows gnss_only, lio_only, gnss_ins, baseline, winta_gil,
//    winta_gil_consistent; columns position RMSE [m] and yaw RMSE [deg] ("--" without attitude).
//  - Ablation table, per scenario: rows winta_gil, baseline, no_imu_comp, no_quality_filter,
//    half_weight; columns the ablation metrics.
// Each cell: mean (median) [95 % bootstrap CI of the mean], and for every method other than
// the baseline the two-sided Wilcoxon signed-rank p-value of the paired test against the
// baseline, left out where every paired difference is zero; "identical in k of n runs" wherever
// k > 0 runs gave the method and the baseline exactly the same value. The lowest mean of a row (Table II) / column (Tables III, ablation) is bold.
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "evaluation/method_labels.h"

namespace winta::eval {

struct NamedSummary {
  std::string name;      // scenario label (row name), e.g. "Building02"
  nlohmann::json summary;  // summarize_batch() output
};

struct TableOptions {
  std::string heading_metric = "heading_rmse_deg";    // Table II metric (default heading_rmse_deg)
  std::string position_metric = "position_rmse_m";    // Table III position column
  std::string yaw_metric = "heading_rmse_deg";        // Table III yaw column
  std::vector<std::string> ablation_metrics = {"heading_rmse_deg", "position_rmse_m",
                                               "recovery_heading_rmse_deg"};
  std::string baseline = "baseline";                  // method the p-values are against
  int digits = 2;                                     // decimals of the cell values (default 2)
};

void write_summary_markdown(std::ostream& out, const std::vector<NamedSummary>& summaries,
                            const TableOptions& opts = {});
void write_summary_latex(std::ostream& out, const std::vector<NamedSummary>& summaries,
                         const TableOptions& opts = {});

}  // namespace winta::eval

#include "evaluation/summary_tables.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace winta::eval {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const std::vector<std::string> kTable2Methods = {"lio_only", "gnss_ins", "baseline", "winta_gil", "winta_gil_consistent"};
const std::vector<std::string> kTable3Methods = {"gnss_only", "lio_only", "gnss_ins", "baseline", "winta_gil",
                                                 "winta_gil_consistent"};
const std::vector<std::string> kAblationMethods = {"winta_gil", "baseline", "no_imu_comp", "no_quality_filter",
                                                   "half_weight"};

struct Cell {
  bool present = false;
  double mean = kNaN, median = kNaN, lo = kNaN, hi = kNaN, p = kNaN;
  double n_paired = 0.0, identical = 0.0;  // paired runs against the baseline, and those with equal values
  bool best = false;
  bool mean_only = false;  // the Average row: a mean of means, no median/CI/p
};

double get(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j.at(key).is_number() ? j.at(key).get<double>() : kNaN;
}

Cell cell_of(const nlohmann::json& summary, const std::string& method, const std::string& metric,
             const std::string& baseline) {
  Cell c;
  const auto& methods = summary.value("methods", nlohmann::json::object());
  if (!methods.contains(method) || !methods.at(method).contains(metric)) return c;
  const auto& s = methods.at(method).at(metric);
  c.mean = get(s, "mean");
  c.median = get(s, "median");
  if (s.contains("ci95") && s.at("ci95").is_array() && s.at("ci95").size() == 2) {
    c.lo = s.at("ci95")[0].is_number() ? s.at("ci95")[0].get<double>() : kNaN;
    c.hi = s.at("ci95")[1].is_number() ? s.at("ci95")[1].get<double>() : kNaN;
  }
  c.present = std::isfinite(c.mean);
  if (method != baseline) {
    const auto& paired = summary.value("paired", nlohmann::json::object());
    for (const std::string& k : {method + "_vs_" + baseline, baseline + "_vs_" + method}) {
      if (paired.contains(k) && paired.at(k).contains(metric)) {
        const auto& pj = paired.at(k).at(metric);
        c.p = get(pj, "wilcoxon_p");
        c.n_paired = get(pj, "n");
        c.identical = get(pj, "identical");
        break;
      }
    }
  }
  return c;
}

void mark_best(std::vector<Cell*> cells) {
  Cell* best = nullptr;
  for (Cell* c : cells) if (c->present && (!best || c->mean < best->mean)) best = c;
  if (best) best->best = true;
}

std::string num(double x, int digits) {
  if (!std::isfinite(x)) return "--";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

std::string pval(double p) {
  char buf[64];
  if (p < 1e-3) std::snprintf(buf, sizeof buf, "%.1e", p); else std::snprintf(buf, sizeof buf, "%.3f", p);
  return buf;
}

std::string count(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f", x);
  return buf;
}

std::string latex_escape(const std::string& s) {
  std::string o;
  for (char ch : s) {
    if (ch == '_' || ch == '%' || ch == '&' || ch == '#') o += '\\';
    o += ch;
  }
  return o;
}

struct Style {
  bool latex;
  int digits;
  std::string text(const Cell& c) const {
    if (!c.present) return "--";
    std::string mean = num(c.mean, digits);
    if (c.best) mean = latex ? "\\textbf{" + mean + "}" : "**" + mean + "**";
    if (c.mean_only) return mean;
    std::string s = mean + " (" + num(c.median, digits) + ") [" + num(c.lo, digits) + ", " + num(c.hi, digits) + "]";
    // every paired difference zero: the two methods did the same thing, a p-value says nothing
    const bool all_identical = c.n_paired > 0.0 && c.identical == c.n_paired;
    if (std::isfinite(c.p) && !all_identical) s += latex ? ", $p$=" + pval(c.p) : ", p=" + pval(c.p);
    if (c.identical > 0.0) s += ", identical in " + count(c.identical) + " of " + count(c.n_paired) + " runs";
    return s;
  }
};

// Generic grid: header + rows of cells.
void write_table(std::ostream& out, const Style& st, const std::string& caption, const std::string& first_col,
                 const std::vector<std::string>& cols, const std::vector<std::string>& row_names,
                 const std::vector<std::vector<Cell>>& rows) {
  if (st.latex) {
    out << "\\begin{table}[ht]\n\\centering\n\\caption{" << latex_escape(caption) << "}\n\\begin{tabular}{l";
    for (std::size_t i = 0; i < cols.size(); ++i) out << 'c';
    out << "}\n\\toprule\n\\textbf{" << latex_escape(first_col) << "}";
    for (const auto& c : cols) out << " & \\textbf{" << latex_escape(c) << "}";
    out << " \\\\\n\\midrule\n";
    for (std::size_t r = 0; r < rows.size(); ++r) {
      if (row_names[r] == "Average") out << "\\midrule\n";
      out << latex_escape(row_names[r]);
      for (const Cell& c : rows[r]) out << " & " << st.text(c);
      out << " \\\\\n";
    }
    out << "\\bottomrule\n\\end{tabular}\n\\end{table}\n\n";
    return;
  }
  out << "### " << caption << "\n\n| " << first_col << " |";
  for (const auto& c : cols) out << ' ' << c << " |";
  out << "\n|---|";
  for (std::size_t i = 0; i < cols.size(); ++i) out << "---|";
  out << '\n';
  for (std::size_t r = 0; r < rows.size(); ++r) {
    out << "| " << row_names[r] << " |";
    for (const Cell& c : rows[r]) out << ' ' << st.text(c) << " |";
    out << '\n';
  }
  out << '\n';
}

void write_all(std::ostream& out, const std::vector<NamedSummary>& summaries, const TableOptions& o, bool latex) {
  const Style st{latex, o.digits};
  // Table II: rows = scenarios (+ Average of the means), columns = methods
  {
    std::vector<std::string> cols, names;
    for (const auto& m : kTable2Methods) cols.push_back(method_display_name(m));
    std::vector<std::vector<Cell>> rows;
    std::vector<double> sum(kTable2Methods.size(), 0.0);
    std::vector<int> cnt(kTable2Methods.size(), 0);
    for (const auto& s : summaries) {
      names.push_back(s.name);
      std::vector<Cell> row;
      for (std::size_t k = 0; k < kTable2Methods.size(); ++k) {
        row.push_back(cell_of(s.summary, kTable2Methods[k], o.heading_metric, o.baseline));
        if (row.back().present) { sum[k] += row.back().mean; ++cnt[k]; }
      }
      rows.push_back(row);
    }
    if (summaries.size() > 1) {
      names.push_back("Average");
      std::vector<Cell> avg(kTable2Methods.size());
      for (std::size_t k = 0; k < avg.size(); ++k) {
        // the average row holds the mean of the scenario means only (no CI / p-value)
        if (cnt[k] == static_cast<int>(summaries.size())) {
          avg[k].present = true;
          avg[k].mean = sum[k] / cnt[k];
          avg[k].mean_only = true;
        }
      }
      rows.push_back(avg);
    }
    for (auto& row : rows) {
      std::vector<Cell*> ptrs;
      for (Cell& c : row) ptrs.push_back(&c);
      mark_best(ptrs);
    }
    write_table(out, st, "Heading estimation error (" + o.heading_metric + ")", "Dataset", cols, names, rows);
  }
  for (const auto& s : summaries) {
    // Table III: rows = methods, columns = position and yaw
    {
      std::vector<std::string> names;
      std::vector<std::vector<Cell>> rows;
      for (const auto& m : kTable3Methods) {
        names.push_back(method_display_name(m));
        rows.push_back({cell_of(s.summary, m, o.position_metric, o.baseline),
                        cell_of(s.summary, m, o.yaw_metric, o.baseline)});
      }
      for (std::size_t c = 0; c < 2; ++c) {
        std::vector<Cell*> ptrs;
        for (auto& row : rows) ptrs.push_back(&row[c]);
        mark_best(ptrs);
      }
      write_table(out, st, "Position and yaw RMSE, " + s.name, "Method",
                  {o.position_metric == "position_rmse_m" ? "Position (m)" : o.position_metric,
                   o.yaw_metric == "heading_rmse_deg" ? "Yaw (deg)" : o.yaw_metric},
                  names, rows);
    }
    // ablation: only when at least one ablation variant is present
    bool any = false;
    for (std::size_t k = 2; k < kAblationMethods.size(); ++k) {
      any = any || s.summary.value("methods", nlohmann::json::object()).contains(kAblationMethods[k]);
    }
    if (!any) continue;
    std::vector<std::string> names;
    std::vector<std::vector<Cell>> rows;
    for (const auto& m : kAblationMethods) {
      names.push_back(method_display_name(m));
      std::vector<Cell> row;
      for (const auto& metric : o.ablation_metrics) row.push_back(cell_of(s.summary, m, metric, o.baseline));
      rows.push_back(row);
    }
    for (std::size_t c = 0; c < o.ablation_metrics.size(); ++c) {
      std::vector<Cell*> ptrs;
      for (auto& row : rows) ptrs.push_back(&row[c]);
      mark_best(ptrs);
    }
    write_table(out, st, "Ablation, " + s.name, "Configuration", o.ablation_metrics, names, rows);
  }
  const std::string legend =
      "Cells: mean (median) [95 % bootstrap CI of the mean]; p = two-sided Wilcoxon signed-rank test, paired "
      "by run, against " + method_display_name(o.baseline) + " (left out where the two are identical in every "
      "run). Bold: lowest mean. Runs in which a method "
      "diverged (lost track beyond evaluation.divergence bounds and its own sigmas) stay in its statistics.";
  out << (latex ? "% " : "") << legend << "\n";
  for (const auto& s : summaries) {
    std::string line;
    const nlohmann::json diverged = s.summary.value("diverged", nlohmann::json::object());
    for (const auto& [method, count] : diverged.items())
      if (count.is_number() && count.get<double>() > 0)
        line += (line.empty() ? "" : ", ") + method_display_name(method) + " " + count.dump();
    if (!line.empty()) out << (latex ? "% " : "") << "Diverged runs, " << s.name << ": " << line << ".\n";
  }
}
}  // namespace

void write_summary_markdown(std::ostream& out, const std::vector<NamedSummary>& summaries, const TableOptions& opts) {
  write_all(out, summaries, opts, false);
}

void write_summary_latex(std::ostream& out, const std::vector<NamedSummary>& summaries, const TableOptions& opts) {
  write_all(out, summaries, opts, true);
}

}  // namespace winta::eval

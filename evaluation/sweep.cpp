#include "evaluation/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "evaluation/summary.h"
#include "evaluation/wilcoxon.h"

namespace winta::eval {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json num(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

std::string fmt(double x, int digits) {
  if (!std::isfinite(x)) return "--";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits + 3, x);
  return buf;
}
}  // namespace

std::string format_param_cell(const nlohmann::json& value, int digits) {
  if (value.is_number()) return fmt(value.get<double>(), digits);
  if (value.is_string()) return value.get<std::string>();
  return value.dump();
}

namespace {

bool wanted(const SweepOptions& opts, const std::string& metric) {
  return opts.metrics.empty() || std::find(opts.metrics.begin(), opts.metrics.end(), metric) != opts.metrics.end();
}

// Run-by-run differences a - b of every wanted metric that both methods report in some run.
nlohmann::json paired_differences(const std::vector<RunRecord>& sorted, const std::string& a, const std::string& b,
                                  const std::set<std::string>& metrics, const SweepOptions& opts) {
  nlohmann::json out = nlohmann::json::object();
  for (const std::string& metric : metrics) {
    const auto ca = metric_column(sorted, a, metric), cb = metric_column(sorted, b, metric);
    std::vector<double> d;
    for (std::size_t i = 0; i < ca.size(); ++i)
      if (std::isfinite(ca[i]) && std::isfinite(cb[i])) d.push_back(ca[i] - cb[i]);
    if (d.empty()) continue;
    const SampleSummary s = summarize_sample(d, opts.bootstrap);
    const PairedComparison c = compare_paired(ca, cb);
    out[metric] = {{"mean_diff", num(s.mean)},      {"ci95", {num(s.ci95_lo), num(s.ci95_hi)}},
                   {"median_diff", num(c.median_diff)}, {"wilcoxon_p", num(c.wilcoxon_p)},
                   {"win_rate", num(c.win_rate)},    {"n", c.n}, {"identical", c.identical}};
  }
  return out;
}

std::string pair_name(const std::pair<std::string, std::string>& p) { return p.first + "_vs_" + p.second; }

nlohmann::json sobol_json(const std::vector<double>& y, const SaltelliLayout& layout, const SobolIndexOptions& o) {
  const auto idx = sobol_indices(y, layout.n_base, layout.param_names.size(), o);
  nlohmann::json mj = nlohmann::json::object();
  for (std::size_t k = 0; k < idx.size(); ++k) {
    mj[layout.param_names[k]] = {{"S1", num(idx[k].s1)}, {"S1_ci", {num(idx[k].s1_lo), num(idx[k].s1_hi)}},
                                 {"ST", num(idx[k].st)}, {"ST_ci", {num(idx[k].st_lo), num(idx[k].st_hi)}}};
  }
  return mj;
}

}  // namespace

nlohmann::json make_sweep_json(const std::vector<SweepPoint>& points, const SweepOptions& opts,
                               const std::optional<SaltelliLayout>& saltelli) {
  nlohmann::json out;
  out["kind"] = saltelli ? "sampled" : "grid";
  std::set<std::string> names;
  for (const auto& p : points) for (const auto& kv : p.params) names.insert(kv.first);
  out["params"] = saltelli ? nlohmann::json(saltelli->param_names) : nlohmann::json(std::vector<std::string>(names.begin(), names.end()));

  SummaryOptions so;
  so.bootstrap = opts.bootstrap;
  so.references.clear();  // the sweep's own pairs below
  nlohmann::json pts = nlohmann::json::array();
  std::set<std::string> all_methods;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const nlohmann::json s = summarize_batch(points[i].runs, so);
    nlohmann::json pj;
    pj["index"] = i;
    pj["params"] = points[i].params;
    pj["runs"] = points[i].runs.size();
    pj["failures"] = s["failures"];
    nlohmann::json methods = nlohmann::json::object();
    std::set<std::string> metrics;
    for (const auto& [method, ms] : s["methods"].items()) {
      all_methods.insert(method);
      nlohmann::json mj = nlohmann::json::object();
      for (const auto& [metric, summary] : ms.items()) {
        if (!wanted(opts, metric)) continue;
        mj[metric] = summary;
        metrics.insert(metric);
      }
      methods[method] = std::move(mj);
    }
    pj["methods"] = std::move(methods);
    std::vector<RunRecord> sorted = points[i].runs;
    std::stable_sort(sorted.begin(), sorted.end(), [](const RunRecord& a, const RunRecord& b) { return a.run < b.run; });
    nlohmann::json paired = nlohmann::json::object();
    for (const auto& pr : opts.pairs) {
      if (!pj["methods"].contains(pr.first) || !pj["methods"].contains(pr.second)) continue;
      paired[pair_name(pr)] = paired_differences(sorted, pr.first, pr.second, metrics, opts);
    }
    pj["paired"] = std::move(paired);
    pts.push_back(std::move(pj));
  }
  out["points"] = pts;

  if (saltelli) {
    const std::size_t d = saltelli->param_names.size();
    if (points.size() != saltelli->n_base * (d + 2)) {
      throw std::runtime_error("make_sweep_json: " + std::to_string(points.size()) +
                               " points do not form a Saltelli design of N=" + std::to_string(saltelli->n_base) +
                               ", d=" + std::to_string(d));
    }
    std::set<std::string> metrics;
    for (const auto& p : pts) for (const auto& [m, mj] : p["methods"].items()) for (const auto& kv : mj.items()) metrics.insert(kv.key());
    auto value_at = [](const nlohmann::json& node, const std::string& a, const std::string& b, const char* field) {
      return node.contains(a) && node[a].contains(b) && node[a][b][field].is_number() ? node[a][b][field].get<double>()
                                                                                       : kNaN;
    };
    nlohmann::json sobol = nlohmann::json::object(), sobol_paired = nlohmann::json::object();
    for (const std::string& metric : metrics) {
      for (const std::string& method : all_methods) {
        std::vector<double> y;
        for (const auto& p : pts) y.push_back(value_at(p["methods"], method, metric, "mean"));
        sobol[metric][method] = sobol_json(y, *saltelli, opts.sobol);
      }
      for (const auto& pr : opts.pairs) {
        std::vector<double> y;
        bool any = false;
        for (const auto& p : pts) {
          y.push_back(value_at(p["paired"], pair_name(pr), metric, "mean_diff"));
          any = any || std::isfinite(y.back());
        }
        if (any) sobol_paired[metric][pair_name(pr)] = sobol_json(y, *saltelli, opts.sobol);
      }
    }
    out["sobol"] = std::move(sobol);
    out["sobol_paired"] = std::move(sobol_paired);
  }
  return out;
}

std::string sweep_table_markdown(const nlohmann::json& sweep, const std::string& method, const std::string& metric,
                                 int digits) {
  std::ostringstream out;
  const auto& params = sweep.at("params");
  out << "| # |";
  for (const auto& p : params) out << ' ' << p.get<std::string>() << " |";
  out << " mean | median | 95 % CI | n | failed |\n|---|";
  for (std::size_t i = 0; i < params.size(); ++i) out << "---|";
  out << "---|---|---|---|---|\n";
  for (const auto& p : sweep.at("points")) {
    out << "| " << p["index"].get<std::size_t>() << " |";
    for (const auto& name : params) {
      const std::string n = name.get<std::string>();
      out << ' ' << (p["params"].contains(n) ? format_param_cell(p["params"][n], digits) : "--") << " |";
    }
    const auto& m = p["methods"];
    if (m.contains(method) && m[method].contains(metric)) {
      const auto& s = m[method][metric];
      auto g = [&](const nlohmann::json& v) { return v.is_number() ? fmt(v.get<double>(), digits) : std::string("--"); };
      out << ' ' << g(s["mean"]) << " | " << g(s["median"]) << " | [" << g(s["ci95"][0]) << ", " << g(s["ci95"][1])
          << "] | " << s["n"].get<std::size_t>() << " |";
    } else {
      out << " -- | -- | -- | 0 |";
    }
    const auto& f = p["failures"];
    out << ' ' << (f.contains(method) ? f[method].get<std::size_t>() : 0) << " |\n";
  }
  return out.str();
}

std::string sweep_markdown(const nlohmann::json& sweep, const std::string& method, int digits) {
  std::set<std::string> metrics;
  for (const auto& p : sweep.at("points")) {
    const auto& m = p.at("methods");
    if (m.contains(method)) for (const auto& kv : m.at(method).items()) metrics.insert(kv.key());
  }
  std::ostringstream out;
  for (const std::string& metric : metrics) {
    out << "### " << metric << " (" << method << ")\n\n" << sweep_table_markdown(sweep, method, metric, digits) << '\n';
  }
  auto g = [&](const nlohmann::json& v) { return v.is_number() ? fmt(v.get<double>(), digits) : std::string("--"); };
  // paired differences method - other, per point (only the pairs that start with `method`)
  std::set<std::string> pairs;
  for (const auto& p : sweep.at("points"))
    if (p.contains("paired"))
      for (const auto& kv : p.at("paired").items())
        if (kv.key().rfind(method + "_vs_", 0) == 0) pairs.insert(kv.key());
  const auto& params = sweep.at("params");
  for (const std::string& pair : pairs) {
    for (const std::string& metric : metrics) {
      std::ostringstream rows;
      for (const auto& p : sweep.at("points")) {
        if (!p.at("paired").contains(pair) || !p.at("paired").at(pair).contains(metric)) continue;
        const auto& d = p.at("paired").at(pair).at(metric);
        rows << "| " << p["index"].get<std::size_t>() << " |";
        for (const auto& name : params) {
          const std::string n = name.get<std::string>();
          rows << ' ' << (p["params"].contains(n) ? format_param_cell(p["params"][n], digits) : "--") << " |";
        }
        // equal in every run: the methods did the same thing there, no test to report
        const std::size_t n = d.at("n").get<std::size_t>(), same = d.value("identical", std::size_t{0});
        const bool all_same = n > 0 && same == n;
        rows << ' ' << g(d.at("mean_diff")) << " | [" << g(d.at("ci95")[0]) << ", " << g(d.at("ci95")[1]) << "] | "
             << g(d.at("median_diff")) << " | " << (all_same ? std::string("--") : g(d.at("wilcoxon_p"))) << " | "
             << g(d.at("win_rate")) << " | " << n << " | " << same << " of " << n << " |\n";
      }
      if (rows.str().empty()) continue;
      out << "### " << metric << ": " << pair << " (paired, run by run)\n\n| # |";
      for (const auto& name : params) out << ' ' << name.get<std::string>() << " |";
      out << " mean diff | 95 % CI | median diff | Wilcoxon p | win rate | n | identical runs |\n|---|";
      for (std::size_t i = 0; i < params.size(); ++i) out << "---|";
      out << "---|---|---|---|---|---|---|\n" << rows.str() << '\n';
    }
  }
  if (!sweep.contains("sobol")) return out.str();
  for (const auto& [metric, per_method] : sweep.at("sobol").items()) {
    if (!per_method.contains(method)) continue;
    out << "### Sobol indices of " << metric << " (" << method << ")\n\n| parameter | S1 | S1 95 % CI | ST | ST 95 % CI |\n"
        << "|---|---|---|---|---|\n";
    for (const auto& [param, s] : per_method.at(method).items()) {
      out << "| " << param << " | " << g(s.at("S1")) << " | [" << g(s.at("S1_ci")[0]) << ", " << g(s.at("S1_ci")[1])
          << "] | " << g(s.at("ST")) << " | [" << g(s.at("ST_ci")[0]) << ", " << g(s.at("ST_ci")[1]) << "] |\n";
    }
    out << '\n';
  }
  return out.str();
}

}  // namespace winta::eval

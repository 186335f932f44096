#include "evaluation/summary.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace winta::eval {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json num(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

bool is_per_recovery(const std::string& key) {
  return key.rfind("recovery_", 0) == 0 && key.size() > 9 && std::isdigit(static_cast<unsigned char>(key[9]));
}

bool method_failed(const std::map<std::string, double>& m) {
  const auto it = m.find("failed");
  return it != m.end() && it->second != 0.0;
}
}  // namespace

std::vector<std::string> SummaryOptions::validate() const {
  std::vector<std::string> bad;
  for (const auto& s : bootstrap.validate()) bad.push_back("bootstrap." + s);
  for (const auto& s : wilcoxon.validate()) bad.push_back("wilcoxon." + s);
  return bad;
}

nlohmann::json to_json(const SampleSummary& s) {
  return {{"mean", num(s.mean)}, {"std", num(s.std)}, {"median", num(s.median)}, {"p5", num(s.p5)},
          {"p95", num(s.p95)}, {"ci95", {num(s.ci95_lo), num(s.ci95_hi)}}, {"n", s.n}};
}

std::vector<double> metric_column(const std::vector<RunRecord>& records, const std::string& method,
                                  const std::string& metric, bool include_failed) {
  std::vector<double> col;
  col.reserve(records.size());
  for (const RunRecord& r : records) {
    double v = kNaN;
    const auto m = r.methods.find(method);
    if (m != r.methods.end() && (include_failed || !method_failed(m->second))) {
      const auto it = m->second.find(metric);
      if (it != m->second.end()) v = it->second;
    }
    col.push_back(v);
  }
  return col;
}

nlohmann::json summarize_batch(const std::vector<RunRecord>& records_in, const SummaryOptions& opts) {
  if (const auto bad = opts.validate(); !bad.empty()) throw std::runtime_error("summarize_batch: " + bad.front());
  std::vector<RunRecord> records = records_in;
  std::stable_sort(records.begin(), records.end(), [](const RunRecord& a, const RunRecord& b) { return a.run < b.run; });

  // every method and, per method, every metric key seen in any run
  std::map<std::string, std::set<std::string>> keys;
  for (const RunRecord& r : records) {
    for (const auto& [name, metrics] : r.methods) {
      auto& k = keys[name];
      for (const auto& kv : metrics) {
        const bool skip = std::find(opts.skip_metrics.begin(), opts.skip_metrics.end(), kv.first) != opts.skip_metrics.end();
        if (!skip && (opts.per_recovery || !is_per_recovery(kv.first))) k.insert(kv.first);
      }
    }
  }

  nlohmann::json out;
  std::size_t ok = 0;
  for (const RunRecord& r : records) ok += r.status == "ok";
  out["runs"] = {{"total", records.size()}, {"ok", ok}, {"failed", records.size() - ok}};

  nlohmann::json methods = nlohmann::json::object();
  nlohmann::json failures = nlohmann::json::object();
  nlohmann::json diverged = nlohmann::json::object();
  for (const auto& [name, metric_keys] : keys) {
    std::size_t failed = 0, n_diverged = 0;
    for (const RunRecord& r : records) {
      const auto m = r.methods.find(name);
      if (m == r.methods.end() ? !r.methods.empty() : method_failed(m->second)) ++failed;
      if (m == r.methods.end()) continue;
      const auto d = m->second.find("diverged");
      if (d != m->second.end() && d->second == 1.0) ++n_diverged;
    }
    failures[name] = failed;
    diverged[name] = n_diverged;
    nlohmann::json mj = nlohmann::json::object();
    for (const std::string& key : metric_keys) {
      mj[key] = to_json(summarize_sample(metric_column(records, name, key, opts.include_failed), opts.bootstrap));
    }
    methods[name] = std::move(mj);
  }
  out["methods"] = std::move(methods);
  out["failures"] = std::move(failures);
  // diverged runs stay in every statistic above (excluding them would flatter the method)
  out["diverged"] = std::move(diverged);

  nlohmann::json paired = nlohmann::json::object();
  for (const std::string& ref : opts.references) {
    if (!keys.count(ref)) continue;
    for (const auto& [other, other_keys] : keys) {
      if (other == ref) continue;
      nlohmann::json pj = nlohmann::json::object();
      for (const std::string& key : keys.at(ref)) {
        if (!other_keys.count(key)) continue;
        const PairedComparison c = compare_paired(metric_column(records, ref, key, opts.include_failed),
                                                  metric_column(records, other, key, opts.include_failed),
                                                  opts.wilcoxon);
        if (c.n == 0) continue;
        pj[key] = {{"wilcoxon_p", num(c.wilcoxon_p)}, {"win_rate", num(c.win_rate)},
                   {"median_diff", num(c.median_diff)}, {"n", c.n}, {"identical", c.identical}};
      }
      paired[ref + "_vs_" + other] = std::move(pj);
    }
  }
  out["paired"] = std::move(paired);
  return out;
}

}  // namespace winta::eval

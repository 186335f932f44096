#include "evaluation/nees_epochs_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>

#include "evaluation/method_labels.h"
#include "evaluation/nees_epochs_log.h"

namespace winta::eval {
namespace {
using nlohmann::json;

struct LineRef {
  std::streamoff offset = 0;
  std::size_t length = 0;
};

// Run index -> where its line is (the last line of a run wins, as for runs.jsonl); a torn last line
// (no '\n') is left out.
std::map<std::uint64_t, LineRef> index_lines(std::ifstream& in, const std::string& path) {
  std::map<std::uint64_t, LineRef> index;
  std::string line;
  std::size_t line_no = 0;
  std::streamoff offset = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const bool complete = !in.eof();
    const std::streamoff start = offset;
    offset += static_cast<std::streamoff>(line.size() + 1);
    if (!complete || line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      index[nees_line_run(line)] = {start, line.size()};
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ": " + e.what());
    }
  }
  return index;
}

bool method_failed(const RunRecord& r, const std::string& method) {
  const auto m = r.methods.find(method);
  if (m == r.methods.end()) return false;
  const auto f = m->second.find("failed");
  return f != m->second.end() && f->second != 0.0;
}

json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json scalars(const NeesEpochSummary& s, int runs) {
  return {{"dof", s.dof}, {"level", s.level}, {"epochs", s.epochs}, {"runs", runs},
          {"fraction_inside", num(s.fraction_inside)}, {"fraction_above", num(s.fraction_above)},
          {"mean_over_epochs", num(s.mean_over_epochs)}};
}

json batch_json(const NeesBatchSummary& s, bool arrays) {
  json methods = json::object();
  for (const auto& [name, m] : s.methods) {
    json mj = json::object();
    const auto add = [&](const char* key, const NeesEpochSummary& q, int runs) {
      if (!runs) return;
      mj[key] = arrays ? to_json(q) : scalars(q, runs);
      if (arrays) mj[key]["n_runs"] = runs;
    };
    add("heading", m.heading, m.heading_runs);
    add("position", m.position, m.position_runs);
    methods[name] = std::move(mj);
  }
  return {{"period_s", s.period_s}, {"level", s.level}, {"runs", s.runs}, {"runs_without_series", s.runs_without_series},
          {"runs_other_period", s.runs_other_period}, {"methods", std::move(methods)}};
}

}  // namespace

NeesBatchSummary summarize_nees_epochs(const std::string& path, const std::vector<RunRecord>& records_in,
                                       const NeesBatchOptions& opts) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  const std::map<std::uint64_t, LineRef> index = index_lines(in, path);
  std::vector<const RunRecord*> records;
  for (const RunRecord& r : records_in) records.push_back(&r);
  std::stable_sort(records.begin(), records.end(), [](const RunRecord* a, const RunRecord* b) { return a->run < b->run; });

  NeesBatchSummary out;
  out.level = opts.level;
  std::map<std::string, std::pair<NeesEpochAccumulator, NeesEpochAccumulator>> acc;  // heading, position
  std::string line;
  for (const RunRecord* r : records) {
    const auto it = index.find(r->run);
    if (it == index.end()) {
      ++out.runs_without_series;
      continue;
    }
    line.resize(it->second.length);
    in.clear();
    in.seekg(it->second.offset);
    in.read(line.data(), static_cast<std::streamsize>(line.size()));
    RunNeesEpochs n;
    try {
      n = parse_nees_line(line);
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ": run " + std::to_string(r->run) + ": " + e.what());
    }
    if (n.seed != r->seed)
      throw std::runtime_error(path + ": run " + std::to_string(r->run) + " has seed " + std::to_string(n.seed) +
                               ", runs.jsonl has " + std::to_string(r->seed) + ": the sidecar of another batch");
    if (out.runs == 0) out.period_s = n.period_s;
    if (n.period_s != out.period_s) {
      ++out.runs_other_period;
      continue;
    }
    ++out.runs;
    for (const auto& [name, m] : n.methods) {
      if (method_failed(*r, name)) continue;
      auto& a = acc[name];
      if (!m.heading.epoch.empty()) a.first.add(m.heading);
      if (!m.position.epoch.empty()) a.second.add(m.position);
    }
  }
  for (const auto& [name, a] : acc) {
    MethodNeesSummary& m = out.methods[name];
    m.heading_runs = a.first.runs();
    m.position_runs = a.second.runs();
    m.heading = a.first.summary(1.0, out.period_s, opts.level, opts.min_runs);
    m.position = a.second.summary(3.0, out.period_s, opts.level, opts.min_runs);
  }
  return out;
}

json nees_summary_json(const NeesBatchSummary& s) { return batch_json(s, false); }
json nees_epochs_json(const NeesBatchSummary& s) { return batch_json(s, true); }

void write_nees_markdown(std::ostream& os, const NeesBatchSummary& s) {
  if (s.methods.empty()) return;
  char buf[160];
  std::snprintf(buf, sizeof buf, "%g", 100.0 * s.level);
  os << "\n## Per-epoch NEES: fraction of epochs inside the " << buf << " % interval\n\n"
     << "Mean NEES over the runs at each epoch (every " << s.period_s
     << " s) against chi2(M dof)/M of the M runs there (ov_eval style; a consistent filter is inside at about "
     << buf << " % of the epochs). Cell: fraction inside (fraction above = optimistic), epochs; "
        "nees_epochs.json holds the per-epoch values.\n\n"
     << "| Method | Heading (1 dof) | Position (3 dof) |\n|---|---|---|\n";
  std::vector<std::string> order;
  for (const auto& l : method_labels())
    if (s.methods.count(l.id)) order.push_back(l.id);
  for (const auto& [name, m] : s.methods)
    if (std::find(order.begin(), order.end(), name) == order.end()) order.push_back(name);
  const auto cell = [&](const NeesEpochSummary& q, int runs) -> std::string {
    if (!runs || !q.epochs) return "--";
    std::snprintf(buf, sizeof buf, "%.2f (%.2f), %d", q.fraction_inside, q.fraction_above, q.epochs);
    return buf;
  };
  for (const auto& name : order) {
    const MethodNeesSummary& m = s.methods.at(name);
    os << "| " << method_display_name(name) << " | " << cell(m.heading, m.heading_runs) << " | "
       << cell(m.position, m.position_runs) << " |\n";
  }
}

}  // namespace winta::eval

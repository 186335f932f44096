#include "app/batch.h"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <vector>

#include "core/random.h"
#include "evaluation/nees_epochs_log.h"
#include "io/atomic_file.h"

namespace winta::app {
using nlohmann::json;

namespace {

// Complete, parseable records of runs.jsonl. A SIGKILL can at worst leave one torn line at the
// end, which io::read_jsonl_lines leaves out.
std::vector<json> read_lines(const std::string& path) {
  std::vector<json> lines;
  for (const auto& line : io::read_jsonl_lines(path).lines) {
    try {
      lines.push_back(json::parse(line));
    } catch (const json::exception&) {
      // not a record (cannot happen for lines we wrote); rewritten away below
    }
  }
  return lines;
}

std::string progress_line(std::uint64_t done, std::uint64_t total, double elapsed_s) {
  const int width = 30;
  const double frac = total ? static_cast<double>(done) / total : 1.0;
  const int filled = static_cast<int>(frac * width);
  const double eta = done ? elapsed_s / done * (total - done) : 0.0;
  char buf[160];
  std::snprintf(buf, sizeof buf, "\r[%-*s] %llu/%llu  %.0f s elapsed, ETA %.0f s ", width,
                std::string(filled, '#').c_str(), static_cast<unsigned long long>(done),
                static_cast<unsigned long long>(total), elapsed_s, eta);
  return buf;
}

// Done and failed run indices of already-parsed records (the last record of a run wins).
RecordedRuns recorded_from(const std::vector<json>& lines) {
  RecordedRuns rec;
  for (const auto& j : lines) {
    if (!j.contains("run")) continue;
    const auto run = j["run"].get<std::uint64_t>();
    rec.done.insert(run);
    if (j.value("status", "") == "failed") rec.failed.insert(run);
    else rec.failed.erase(run);
  }
  return rec;
}

// The sidecar cut to the runs runs.jsonl keeps (the last line of a run wins; a torn tail, an orphan
// left by a kill between the two appends and the lines of runs about to be rerun go), rewritten
// atomically when anything changes.
void normalise_sidecar(const std::string& path, const std::set<std::uint64_t>& kept) {
  if (path.empty() || !std::filesystem::exists(path)) return;
  const io::JsonlContent content = io::read_jsonl_lines(path);
  std::map<std::uint64_t, std::size_t> last;
  std::vector<std::uint64_t> run_of(content.lines.size());
  for (std::size_t i = 0; i < content.lines.size(); ++i) {
    run_of[i] = eval::nees_line_run(content.lines[i]);
    last[run_of[i]] = i;
  }
  std::string text;
  std::size_t kept_lines = 0;
  for (std::size_t i = 0; i < content.lines.size(); ++i) {
    if (!kept.count(run_of[i]) || last[run_of[i]] != i) continue;
    text += content.lines[i];
    text += '\n';
    ++kept_lines;
  }
  if (content.torn_tail || kept_lines != content.lines.size()) io::write_file_atomic(path, text);
}

}  // namespace

RecordedRuns read_recorded_runs(const std::string& runs_path) {
  if (!std::filesystem::exists(runs_path)) return {};
  return recorded_from(read_lines(runs_path));
}

BatchReport run_batch(const BatchOptions& opt, const RunFunction& run) {
  BatchReport report;
  // Normalise runs.jsonl first: drop a torn last line and, for --rerun-failed, the failed
  // records that are about to be replaced. Written atomically (temp + rename).
  // runs.jsonl is read once; the same records give the done/failed sets and the rewrite.
  const bool exists = std::filesystem::exists(opt.runs_path);
  const std::vector<json> lines = exists ? read_lines(opt.runs_path) : std::vector<json>{};
  const RecordedRuns recorded = recorded_from(lines);
  std::set<std::uint64_t> kept_runs;
  if (exists) {
    std::ostringstream kept;
    for (const auto& j : lines) {
      const auto idx = j["run"].get<std::uint64_t>();
      if (opt.rerun_failed && recorded.failed.count(idx)) continue;
      kept << j.dump() << "\n";
      kept_runs.insert(idx);
    }
    io::write_file_atomic(opt.runs_path, kept.str());
  }
  normalise_sidecar(opt.nees_path, kept_runs);

  std::vector<std::uint64_t> pending;
  for (std::uint64_t i = 0; i < opt.runs; ++i) {
    if (i % opt.shard_count != opt.shard_index) continue;
    const bool done = recorded.done.count(i) > 0;
    const bool failed = recorded.failed.count(i) > 0;
    if (done && !(opt.rerun_failed && failed)) {
      ++report.already_done;
      continue;
    }
    pending.push_back(i);
  }

  const auto t0 = std::chrono::steady_clock::now();
  std::uint64_t finished = 0, failed = 0;
  const bool show = opt.progress && isatty(STDERR_FILENO);
  const long long n_pending = static_cast<long long>(pending.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(opt.threads)
  for (long long k = 0; k < n_pending; ++k) {
    const std::uint64_t index = pending[static_cast<std::size_t>(k)];
    const std::uint64_t seed = derive_run_seed(opt.master_seed, index);
    RunOutput o;
    try {
      o = run(index, seed);
    } catch (const std::exception& e) {
      o.record = json{{"run", index}, {"seed", seed}, {"status", "failed"},
                      {"reason", std::string("exception: ") + e.what()}, {"methods", json::object()}};
      o.nees_line.clear();
    }
    const json& rec = o.record;
    const std::string line = rec.dump();
#pragma omp critical(winta_runs_jsonl)
    {
      // sidecar first: a kill in between leaves an orphan sidecar line (dropped on resume), never
      // a recorded run without its NEES
      if (!opt.nees_path.empty() && !o.nees_line.empty()) io::append_line_durable(opt.nees_path, o.nees_line);
      io::append_line_durable(opt.runs_path, line);
      ++finished;
      if (rec.value("status", "") != "ok") ++failed;
      if (show) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::fputs(progress_line(finished, pending.size(), el).c_str(), stderr);
      }
    }
  }
  if (show) std::fputs("\n", stderr);
  report.executed = finished;
  report.failed = failed;
  return report;
}

}  // namespace winta::app

#pragma once
// A Monte-Carlo batch: runs every pending run index (optionally one shard of them) over an
// OpenMP thread team, appending each finished run to OUT/runs.jsonl as one durable line the
// moment it finishes. Nothing of a finished run is kept in memory, so memory stays flat in N;
// an interrupted batch resumes from what runs.jsonl holds.
// A run may also give a line of the sidecar OUT/nees_epochs.jsonl (its per-epoch NEES,
// evaluation/nees_epochs_log.h). It is appended durably before the run's runs.jsonl line, so a
// run recorded in runs.jsonl always has its sidecar line; a sidecar line whose run is not (or no
// longer) in runs.jsonl is dropped when the batch starts, with the runs that --rerun-failed reruns.
#include <cstdint>
#include <functional>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

namespace winta::app {

struct BatchOptions {
  std::uint64_t runs = 0;           // N: run indices 0..N-1
  int threads = 1;                  // OpenMP threads over runs
  std::uint64_t master_seed = 1;    // run i's seed = derive_run_seed(master_seed, i)
  std::uint64_t shard_index = 0;    // K of --shard K/M: this process runs indices i with i % M == K
  std::uint64_t shard_count = 1;    // M
  bool rerun_failed = false;        // rerun exactly the runs recorded as "failed"
  bool progress = false;            // progress bar with ETA on stderr
  std::string runs_path;            // OUT/runs.jsonl
  std::string nees_path;            // OUT/nees_epochs.jsonl; "" = no sidecar
};

// What one run gives: its runs.jsonl record (keys run, seed, status, reason, methods) and its
// nees_epochs.jsonl line ("" = none; only written when BatchOptions::nees_path is set).
struct RunOutput {
  nlohmann::json record;
  std::string nees_line;
};

// One run: index and seed in, its output out. It must not throw for a failing run (record
// "failed" instead); if it throws anyway the batch records the exception text as a failure.
using RunFunction = std::function<RunOutput(std::uint64_t run_index, std::uint64_t run_seed)>;

struct BatchReport {
  std::uint64_t already_done = 0;  // found in runs.jsonl at start
  std::uint64_t executed = 0;      // run in this invocation
  std::uint64_t failed = 0;        // failed among executed
};

// Run indices of this shard already recorded in runs.jsonl (a torn last line is ignored and
// truncated away), and those recorded as failed.
struct RecordedRuns {
  std::set<std::uint64_t> done;
  std::set<std::uint64_t> failed;
};
RecordedRuns read_recorded_runs(const std::string& runs_path);

BatchReport run_batch(const BatchOptions& options, const RunFunction& run);

}  // namespace winta::app

#pragma once
// The batch jobs behind `winta mc`, `winta merge` and `winta sweep`: batch definition and resume
// check, output directory, MPI ranks and their gather, shards and their merge, the per-run
// series, summaries. The CLI parses arguments into these requests and makes one call.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "app/scenario_document.h"

namespace winta::app {

struct MonteCarloRequest {
  std::string scenario;                 // scenario file
  std::vector<SetOverride> overrides;   // --set
  std::string out;                      // output directory
  std::uint64_t runs = 0;               // 0 = monte_carlo.runs
  std::uint64_t master_seed = 0;        // 0 = monte_carlo.master_seed
  int threads = 1;
  bool has_shard = false;               // --shard K/M given
  std::uint64_t shard_index = 0, shard_count = 1;
  bool resume = false, rerun_failed = false, force = false, quiet = false;
};

// Returns the exit code (0 ok, 1 a rank failed, 2 bad input reported by rank 0); throws on bad
// input before anything is written.
int run_monte_carlo(const MonteCarloRequest& request, std::ostream& out);

struct MergeRequest {
  std::vector<std::string> inputs;  // shard directories (each with runs.jsonl and batch.json)
  std::string out;
  bool force = false;
};
int merge_batches(const MergeRequest& request, std::ostream& out);

struct SweepRequest {
  std::string scenario;
  std::vector<SetOverride> overrides;
  std::string out;
  std::vector<std::string> params;  // --param
  std::string sample;               // "", "lhs" or "sobol"
  std::size_t points = 0;
  std::uint64_t runs = 0, master_seed = 0;  // 0 = the scenario's monte_carlo values
  int threads = 1;
  bool resume = false, force = false, quiet = false;
};
int run_sweep_batch(const SweepRequest& request, std::ostream& out);

}  // namespace winta::app

#pragma once
// One run of a scenario with one seed: simulate_streams -> run_methods -> evaluate against the
// truth (app/simulate_streams.h, app/method_runs.h, app/evaluate_methods.h); write_run_outputs
// writes its files through the writer replays share (app/run_outputs.h).
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "app/batch.h"
#include "app/method_runs.h"
#include "app/reference.h"
#include "app/scenario.h"
#include "app/simulate_streams.h"
#include "app/world_assets.h"
#include "evaluation/evaluation_context.h"
#include "evaluation/nees_epochs_log.h"
#include "evaluation/run_evaluation.h"
#include "evaluation/run_record.h"

namespace winta::app {

struct RunResult {
  SimulatedRun sim;                     // seed, drive (truth), sensor streams, stage times
  Reference reference;                  // truth and the derived GNSS outages
  eval::EvaluationContext eval_context;
  std::vector<MethodRun> methods;
  bool failed = false;                  // the run as a whole could not produce results
  std::string failure_reason;
};

struct RunOptions {
  bool run_estimators = true;   // false: simulate only (export, bench sim)
  bool run_lidar = true;        // false: skip LiDAR and LIO (bench sim, export without scans)
  // Called with every LiDAR scan as it is generated (export writes PCD files); may be empty.
  std::function<void(std::size_t index, const LidarScan&)> on_scan;
};

// Throws only for programming errors; a run that fails is returned with failed = true.
RunResult execute_run(const Scenario& scenario, const WorldAssets& world, std::uint64_t run_seed,
                      const RunOptions& options = {});

// The runs.jsonl record of a run (no wall-clock figures).
eval::RunRecord to_run_record(const RunResult& r, std::uint64_t run_index);
// The nees_epochs.jsonl record of a run: each evaluated method's heading and position NEES at the
// epochs k * period_s of its output (period_s = 1 / estimator.output_rate_hz, the fused methods'
// grid); no methods when the run failed as a whole.
eval::RunNeesEpochs to_nees_epochs(const RunResult& r, std::uint64_t run_index, double period_s);
// What a batch keeps of a run of `scenario`: its runs.jsonl record and nees_epochs.jsonl line.
RunOutput batch_run_output(const RunResult& r, std::uint64_t run_index, const Scenario& scenario);

void write_run_outputs(const std::string& dir, const Scenario& scenario, const RunResult& run);
// The resolved scenario, written once per output directory.
void write_resolved_scenario(const std::string& dir, const Scenario& scenario);
// Human-readable table of the main metrics per method.
void print_run_table(std::ostream& os, const RunResult& run);

}  // namespace winta::app

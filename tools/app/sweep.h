#pragma once
// `winta sweep`: a parameter sweep where every point is a Monte-Carlo batch with common random
// numbers (run i has seed derive_run_seed(master, i) at every point, so point differences are
// not drowned in run-to-run noise). A point's scenario is the base document with the point's
// values applied exactly like `--set key=value`, so a point's runs.jsonl equals the runs.jsonl
// of `winta mc SCENARIO --set key=value` with the same master seed and run count.
// Values may be numbers, booleans or strings (imu.preset=adis16465,hg4930), each validated like
// --set before anything runs. A swept key that monte_carlo.vary draws takes the sweep's value
// instead of the draw (the draw is still made, so the other keys' draws stay the same at every
// point); sweep.json lists such keys under "replaced_draws" and the command says so.
// Layout: DIR/sweep_def.json (what defines the sweep; --resume must match it),
//         DIR/points/<k>/{batch.json, runs.jsonl, summary.json, summary.md, point.json},
//         DIR/sweep.json (eval::make_sweep_json), DIR/sweep.md (eval::sweep_markdown).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/scenario.h"
#include "app/scenario_document.h"
#include "evaluation/sweep.h"
#include "evaluation/sweep_design.h"

namespace winta::app {

struct SweepSpec {
  std::vector<std::string> params;  // "key=v1,v2,..." | "key=start:stop:step" (grid); "key=lo:hi" | "key=v1,v2,..." (sampled)
  std::string sample;               // "" = grid (Cartesian product); "lhs" | "sobol" = Saltelli design
  std::size_t points = 0;           // [-] budget of model evaluations for sampled sweeps (design uses N (d + 2))
  std::uint64_t design_seed = 1;    // seed of the LHS design (Sobol sequence is deterministic)

  std::vector<std::string> validate() const;  // names each bad field
};

struct SweepPlan {
  std::string kind;                              // "grid" | "sampled"
  std::vector<std::string> param_names;          // keys, in --param order
  std::vector<eval::ParamPoint> points;          // design order
  std::optional<eval::SaltelliLayout> saltelli;  // set for sampled sweeps
};

// Parses the --param texts and builds the points. Throws std::invalid_argument naming the bad text.
// Sampled "lo:hi" ranges of integer keys (per the key reference) draw integers.
SweepPlan make_sweep_plan(const SweepSpec& spec);

// The value as a --set literal: integral values without a decimal point (so integer keys accept
// them), others shortest round-trip; strings as their text (quoted only when the text would
// otherwise read as a JSON literal), booleans as true/false.
std::string format_param_value(double value);
std::string format_param_value(const nlohmann::json& value);

// The --set overrides of one point (key=value for each parameter).
std::vector<SetOverride> point_overrides(const eval::ParamPoint& point);

// A point's document and validated scenario.
struct SweepPointScenario {
  ScenarioDocument doc;
  Scenario base;
  std::vector<SetOverride> fixed;           // the point's values (they replace monte_carlo.vary draws)
  std::vector<std::string> replaced_draws;  // monte_carlo.vary keys whose draw the point replaces
};

// Applies every point to `doc` and validates it before anything runs. Throws std::invalid_argument
// (exit code 2) for the first bad point, its index and values prefixed to the message.
std::vector<SweepPointScenario> resolve_sweep_points(const ScenarioDocument& doc, const SweepPlan& plan);

struct SweepRunOptions {
  std::uint64_t runs = 0;         // [-] Monte-Carlo runs per point (same run seeds at every point)
  std::uint64_t master_seed = 1;  // run i's seed = derive_run_seed(master_seed, i)
  int threads = 1;                // OpenMP threads over the runs of a point
  bool progress = false;          // progress bar per point on stderr
  int bootstrap_resamples = 1000; // [-] bootstrap replicates for each point's CI of the mean (default 1000)
};

// Runs (or resumes) every point into out_dir/points/<k>/ and writes sweep.json + sweep.md.
// The output directory must already be prepared. Returns the sweep JSON.
nlohmann::json run_sweep(const std::string& out_dir, const std::string& scenario_name, const SweepPlan& plan,
                         const std::vector<SweepPointScenario>& points, const SweepRunOptions& opt);

// The JSON that defines a sweep (stored as sweep_def.json; --resume checks it).
nlohmann::json sweep_definition(const std::string& scenario_name, const SweepSpec& spec, const SweepPlan& plan,
                                const SweepRunOptions& opt, const Scenario& base);

// The monte_carlo.vary keys the sweep replaces (union over points, in vary order) and one line
// per key saying so, for the command's output.
std::vector<std::string> replaced_draw_keys(const std::vector<SweepPointScenario>& points);
std::string replaced_draws_note(const std::vector<std::string>& keys);

}  // namespace winta::app

#pragma once
// Per-run randomization of a Monte-Carlo batch. Each entry of `monte_carlo.vary` is drawn from
// the run's MonteCarlo random stream in key order and applied like a --set override; the
// resulting scenario is validated like a file. Everything else random in a run (sensor noise,
// initial heading error) already differs per run through the run seed.
#include <cstdint>
#include <vector>

#include "app/scenario.h"
#include "app/scenario_document.h"

namespace winta::app {

// The overrides drawn for one run (empty when nothing is varied).
std::vector<SetOverride> draw_run_overrides(const Scenario& base, std::uint64_t run_seed);

// The scenario of one run: `base` itself when nothing is varied, else the document with the
// drawn overrides applied and re-parsed (without the route-in-world check, done on load).
// `fixed` (a sweep point's values, already applied to `doc`) replace the draws of the keys they
// set: those draws are still made, so the stream, and with it every other key's draw, is the
// same as without `fixed` (common random numbers across sweep points), but they are not applied;
// a draw of an enclosing object is applied and the fixed values are put back over it.
Scenario scenario_for_run(const ScenarioDocument& doc, const Scenario& base, std::uint64_t run_seed,
                          const std::vector<SetOverride>& fixed = {});

// Run `run_index` of `winta mc` on `doc` (master seed `master_seed`, 0: the scenario's
// monte_carlo.master_seed): its seed derive_run_seed(master, index) and its scenario with the draws.
struct BatchRun {
  Scenario scenario;
  std::uint64_t seed = 0;
};
BatchRun batch_run(const ScenarioDocument& doc, const Scenario& base, std::uint64_t run_index,
                   std::uint64_t master_seed = 0);

// Whether override pointer `fixed` replaces a draw at `drawn` (same key or a key inside it).
bool replaces_draw(const std::string& fixed, const std::string& drawn);

}  // namespace winta::app

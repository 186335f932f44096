#include "app/monte_carlo.h"

#include <algorithm>
#include <cmath>

#include "core/random.h"

namespace winta::app {
using nlohmann::json;

std::vector<SetOverride> draw_run_overrides(const Scenario& base, std::uint64_t run_seed) {
  std::vector<SetOverride> out;
  if (base.monte_carlo.parsed_vary.empty()) return out;
  Rng rng(run_seed, RandomStream::MonteCarlo);
  for (const auto& v : base.monte_carlo.parsed_vary) {
    json value;
    if (v.kind == "uniform") {
      value = rng.uniform(v.args[0].get<double>(), v.args[1].get<double>());
    } else if (v.kind == "normal") {
      value = rng.normal(v.args[0].get<double>(), v.args[1].get<double>());
    } else if (v.kind == "integer") {
      value = rng.uniform_int(static_cast<int>(std::ceil(v.args[0].get<double>())),
                              static_cast<int>(std::floor(v.args[1].get<double>())));
    } else {  // choice
      value = v.args[static_cast<std::size_t>(rng.uniform_int(0, static_cast<int>(v.args.size()) - 1))];
    }
    out.push_back({v.pointer, value, v.key + "=" + value.dump()});
  }
  return out;
}

bool replaces_draw(const std::string& fixed, const std::string& drawn) {
  return drawn == fixed || drawn.rfind(fixed + "/", 0) == 0;
}

Scenario scenario_for_run(const ScenarioDocument& doc, const Scenario& base, std::uint64_t run_seed,
                          const std::vector<SetOverride>& fixed) {
  auto overrides = draw_run_overrides(base, run_seed);
  overrides.erase(std::remove_if(overrides.begin(), overrides.end(),
                                 [&](const SetOverride& o) {
                                   for (const auto& f : fixed)
                                     if (replaces_draw(f.pointer, o.pointer)) return true;
                                   return false;
                                 }),
                  overrides.end());
  if (overrides.empty()) return base;
  // a draw of an object that holds a fixed key (e.g. all of gnss.outages) must not undo it
  for (const auto& f : fixed)
    for (const auto& o : overrides)
      if (f.pointer.rfind(o.pointer + "/", 0) == 0) {
        overrides.push_back(f);
        break;
      }
  ScenarioDocument d = apply_overrides(doc, overrides);
  d.resolved.erase("monte_carlo");  // the draws are done; do not re-validate the ranges per run
  Scenario s = parse_scenario(d, /*check_route_in_world=*/false);
  s.monte_carlo = base.monte_carlo;
  return s;
}

BatchRun batch_run(const ScenarioDocument& doc, const Scenario& base, std::uint64_t run_index,
                   std::uint64_t master_seed) {
  BatchRun r;
  r.seed = derive_run_seed(master_seed ? master_seed : base.monte_carlo.master_seed, run_index);
  r.scenario = scenario_for_run(doc, base, r.seed);
  return r;
}

}  // namespace winta::app

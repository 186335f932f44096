// winta run SCENARIO [--seed S | --batch-run I [--master-seed M]] [--set k=v]... --out DIR: one run,
// all methods, per-run files. --batch-run reproduces run I of `winta mc` on the same scenario and
// --set: its seed derive_run_seed(master, I) and its monte_carlo.vary draws, with the full outputs
// a batch does not keep (covariances, LIO health).
#include <iostream>

#include "app/monte_carlo.h"
#include "app/output_dir.h"
#include "app/run_outputs.h"
#include "app/run_pipeline.h"
#include "app/scenario.h"
#include "app/world_assets.h"
#include "cli/commands.h"

namespace winta::cli {

std::vector<app::SetOverride> parse_sets(const std::vector<std::string>& sets) {
  std::vector<app::SetOverride> out;
  for (const auto& s : sets) out.push_back(app::parse_set_override(s));
  return out;
}

void add_run_command(CLI::App& app, Action& action) {
  struct Args {
    std::string scenario, out;
    std::vector<std::string> sets;
    std::uint64_t seed = 0, batch_run = 0, master_seed = 0;
    bool has_seed = false, has_batch_run = false, force = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("run", "Run one scenario once (all methods) and write trajectories and metrics");
  cmd->add_option("scenario", a->scenario, "Scenario JSON file")->required();
  auto* seed_opt = cmd->add_option("--seed", a->seed, "Run seed (default: the scenario's seed)");
  auto* batch_opt = cmd->add_option("--batch-run", a->batch_run,
                                    "Reproduce run I of `winta mc` (its seed and its monte_carlo.vary draws)")
                        ->excludes(seed_opt);
  cmd->add_option("--master-seed", a->master_seed, "Master seed of that batch (default: monte_carlo.master_seed)")
      ->needs(batch_opt);
  cmd->add_option("--set", a->sets, "Override a scenario value: path.to.key=value (repeatable)");
  cmd->add_option("--out", a->out, "Output directory")->required();
  cmd->add_flag("--force", a->force, "Overwrite results in an existing output directory");
  cmd->callback([&action, a, seed_opt, batch_opt] {
    a->has_seed = seed_opt->count() > 0;
    a->has_batch_run = batch_opt->count() > 0;
    action = [a] {
      const app::ScenarioDocument doc = app::load_scenario_document(a->scenario, parse_sets(a->sets));
      const app::Scenario base = app::parse_scenario(doc);
      const app::BatchRun b = a->has_batch_run ? app::batch_run(doc, base, a->batch_run, a->master_seed)
                                               : app::BatchRun{base, a->has_seed ? a->seed : base.seed};
      const app::Scenario& s = b.scenario;
      const std::uint64_t seed = b.seed;
      app::prepare_output_dir(a->out, a->force ? app::OutDirMode::Force : app::OutDirMode::Fresh);
      const auto world = app::build_world_assets(s);
      const app::RunResult r = app::execute_run(s, *world, seed);
      app::write_run_outputs(a->out, s, r);
      std::cout << "scenario " << s.name << ", seed " << seed << ", " << r.sim.drive.distance_m << " m driven, "
                << r.sim.streams.gnss.size() << " GNSS epochs, " << r.sim.streams.lio.size() << " LIO outputs\n";
      if (r.failed) {
        std::cerr << "winta: run failed: " << r.failure_reason << "\n";
        return 1;
      }
      app::print_run_table(std::cout, r);
      std::cout << "results: " << a->out << "\n";
      return 0;
    };
  });
}

}  // namespace winta::cli

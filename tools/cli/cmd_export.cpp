// winta export SCENARIO [--seed S | --batch-run I [--master-seed M]] [--set k=v]... --out DIR: the
// sensor streams of one run (--batch-run: run I of `winta mc`, its seed and its vary draws, as
// `winta run --batch-run` takes them) in
// formats other tools read unchanged: imu.txt / gnss.txt (KF-GINS), gnss.pos (RTKLIB),
// truth.nav (KF-GINS), truth.tum (evo, ov_eval) and lidar/NNNNNN.pcd (PCL, CloudCompare; scan
// times in the '# winta' comment are GPS seconds of week, the clock of imu.txt).
#include <iostream>

#include "app/export_run.h"
#include "app/monte_carlo.h"
#include "app/scenario.h"
#include "cli/commands.h"

namespace winta::cli {

void add_export_command(CLI::App& app, Action& action) {
  struct Args {
    std::string scenario, out;
    std::vector<std::string> sets;
    std::uint64_t seed = 0, batch_run = 0, master_seed = 0;
    int gps_week = 2300;       // GPS week of simulation time 0
    double gps_sow_s = 100000.0;  // GPS seconds of week of simulation time 0 (KF-GINS files use SOW)
    bool no_lidar = false, force = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("export", "Write one run's sensor streams and truth in KF-GINS, RTKLIB, TUM and PCD formats");
  cmd->add_option("scenario", a->scenario, "Scenario JSON file")->required();
  auto* seed_opt = cmd->add_option("--seed", a->seed, "Run seed (default: the scenario's seed)");
  auto* batch_opt = cmd->add_option("--batch-run", a->batch_run,
                                    "Export run I of `winta mc` (its seed and its monte_carlo.vary draws)")
                        ->excludes(seed_opt);
  cmd->add_option("--master-seed", a->master_seed, "Master seed of that batch (default: monte_carlo.master_seed)")
      ->needs(batch_opt);
  cmd->add_option("--set", a->sets, "Override a scenario value: path.to.key=value (repeatable)");
  cmd->add_option("--out", a->out, "Output directory")->required();
  cmd->add_option("--gps-week", a->gps_week, "GPS week of simulation time 0 (default 2300)");
  cmd->add_option("--gps-sow", a->gps_sow_s, "GPS seconds of week of simulation time 0 (default 100000)");
  cmd->add_flag("--no-lidar", a->no_lidar, "Skip the LiDAR scans");
  cmd->add_flag("--force", a->force, "Overwrite results in an existing output directory");
  cmd->callback([&action, a, seed_opt, batch_opt] {
    const bool has_seed = seed_opt->count() > 0, has_batch_run = batch_opt->count() > 0;
    action = [a, has_seed, has_batch_run] {
      const app::ScenarioDocument doc = app::load_scenario_document(a->scenario, parse_sets(a->sets));
      const app::Scenario base = app::parse_scenario(doc);
      const app::BatchRun b = has_batch_run ? app::batch_run(doc, base, a->batch_run, a->master_seed)
                                            : app::BatchRun{base, has_seed ? a->seed : base.seed};
      return app::export_run(b.scenario, {a->out, a->force, b.seed, a->gps_week, a->gps_sow_s, !a->no_lidar}, std::cout,
                             std::cerr);
    };
  });
}

}  // namespace winta::cli

// winta sweep SCENARIO --param k=v1,v2,... | k=start:stop:step ... [--sample lhs|sobol --points M]
//             (values: numbers, true/false or strings, validated like --set)
//             --runs N [--threads T] [--seed MASTER] [--set k=v]... --out DIR [--resume] [--force]
#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/output_dir.h"
#include "app/run_pipeline.h"
#include "app/scenario.h"
#include "app/sweep.h"
#include "cli/commands.h"
#include "io/atomic_file.h"

namespace winta::cli {
using nlohmann::json;

namespace {

struct SweepArgs {
  std::string scenario, out, sample;
  std::vector<std::string> params, sets;
  std::size_t points = 0;
  std::uint64_t runs = 0, seed = 0;
  int threads = 1;
  bool resume = false, force = false, quiet = false;
};

int run_sweep_command(const SweepArgs& a) {
  const auto overrides = parse_sets(a.sets);
  const app::ScenarioDocument doc = app::load_scenario_document(a.scenario, overrides);
  const app::Scenario base = app::parse_scenario(doc);

  app::SweepSpec spec;
  spec.params = a.params;
  spec.sample = a.sample;
  spec.points = a.points;
  app::SweepRunOptions opt;
  opt.runs = a.runs ? a.runs : static_cast<std::uint64_t>(base.monte_carlo.runs);
  opt.master_seed = a.seed ? a.seed : base.monte_carlo.master_seed;
  opt.threads = std::max(1, a.threads);
  opt.progress = !a.quiet;
  spec.design_seed = opt.master_seed;

  const app::SweepPlan plan = app::make_sweep_plan(spec);
  // Every point's scenario is validated before anything runs or is written.
  const auto points = app::resolve_sweep_points(doc, plan);

  const json def = app::sweep_definition(base.name, spec, plan, opt, base);
  if (a.resume && std::filesystem::exists(a.out + "/sweep_def.json")) {
    const json old = json::parse(std::ifstream(a.out + "/sweep_def.json"));
    if (old != def)
      throw std::invalid_argument("--resume " + a.out + ": expected the same scenario, parameters, runs and seed as the "
                                  "interrupted sweep, found a different sweep definition in sweep_def.json");
  }
  app::prepare_output_dir(a.out, a.resume ? app::OutDirMode::Resume
                                          : (a.force ? app::OutDirMode::Force : app::OutDirMode::Fresh));
  if (a.force) std::filesystem::remove_all(a.out + "/points");  // stale points of an older sweep
  io::write_file_atomic(a.out + "/sweep_def.json", def.dump(2) + "\n");
  app::write_resolved_scenario(a.out, base);

  std::cout << "sweep " << base.name << ": " << plan.kind << ", " << plan.points.size() << " points x " << opt.runs
            << " runs (master seed " << opt.master_seed << ")\n";
  std::cout << app::replaced_draws_note(app::replaced_draw_keys(points));
  app::run_sweep(a.out, base.name, plan, points, opt);
  std::cout << "sweep: " << a.out << "/sweep.md, " << a.out << "/sweep.json\n";
  return 0;
}

}  // namespace

void add_sweep_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Parameter sweep: a Monte-Carlo batch per point with common random numbers; Sobol indices if sampled");
  cmd->add_option("scenario", a->scenario, "Scenario JSON file")->required();
  cmd->add_option("--param", a->params,
                  "key=v1,v2,... (numbers, true/false or strings) or key=start:stop:step (grid); key=lo:hi or "
                  "key=v1,v2,... (levels) with --sample (repeatable); a key monte_carlo.vary draws takes the "
                  "sweep value instead of the draw")
      ->required();
  cmd->add_option("--sample", a->sample, "Sampled sweep: lhs or sobol (Saltelli design for Sobol indices)")
      ->check(CLI::IsMember({"lhs", "sobol"}));
  cmd->add_option("--points", a->points, "Budget of points for --sample (the design uses N (d + 2) <= M)");
  cmd->add_option("--runs", a->runs, "Runs per point (default: monte_carlo.runs)");
  cmd->add_option("--threads", a->threads, "OpenMP threads over the runs of a point")->check(CLI::Range(1, 1024));
  cmd->add_option("--seed", a->seed, "Master seed (default: monte_carlo.master_seed); same run seeds at every point");
  cmd->add_option("--set", a->sets, "Override a scenario value for every point: path.to.key=value (repeatable)");
  cmd->add_option("--out", a->out, "Output directory")->required();
  cmd->add_flag("--resume", a->resume, "Complete an interrupted sweep in DIR (finished runs are kept)");
  cmd->add_flag("--force", a->force, "Overwrite the results of a previous sweep in DIR");
  cmd->add_flag("--quiet", a->quiet, "No progress bar");
  cmd->callback([&action, a] { action = [a] { return run_sweep_command(*a); }; });
}

}  // namespace winta::cli

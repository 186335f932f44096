// winta sweep SCENARIO --param k=v1,v2,... | k=start:stop:step ... [--sample lhs|sobol --points M]
//             (values: numbers, true/false or strings, validated like --set)
//             --runs N [--threads T] [--seed MASTER] [--set k=v]... --out DIR [--resume] [--force]
#include <iostream>

#include "app/batch_commands.h"
#include "cli/commands.h"

namespace winta::cli {

namespace {

struct SweepArgs {
  std::string scenario, out, sample;
  std::vector<std::string> params, sets;
  std::size_t points = 0;
  std::uint64_t runs = 0, seed = 0;
  int threads = 1;
  bool resume = false, force = false, quiet = false;
};

app::SweepRequest to_request(const SweepArgs& a) {
  app::SweepRequest r;
  r.scenario = a.scenario;
  r.overrides = parse_sets(a.sets);
  r.out = a.out;
  r.params = a.params;
  r.sample = a.sample;
  r.points = a.points;
  r.runs = a.runs;
  r.master_seed = a.seed;
  r.threads = a.threads;
  r.resume = a.resume;
  r.force = a.force;
  r.quiet = a.quiet;
  return r;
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
  cmd->callback([&action, a] { action = [a] { return app::run_sweep_batch(to_request(*a), std::cout); }; });
}

}  // namespace winta::cli

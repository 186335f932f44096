// winta mc SCENARIO --runs N [--threads T] [--seed MASTER] [--set k=v]... --out DIR
//          [--resume] [--rerun-failed] [--shard K/M]
#include <iostream>
#include <stdexcept>

#include "app/batch_commands.h"
#include "cli/commands.h"

namespace winta::cli {

namespace {

struct McArgs {
  std::string scenario, out, shard;
  std::vector<std::string> sets;
  std::uint64_t runs = 0, seed = 0;
  int threads = 1;
  bool resume = false, rerun_failed = false, force = false, quiet = false;
};

void parse_shard(const std::string& text, std::uint64_t& k, std::uint64_t& m) {
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    k = std::stoull(text.substr(0, slash));
    m = std::stoull(text.substr(slash + 1));
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard: expected K/M (e.g. 0/4), found \"" + text + "\"");
  }
  if (m == 0 || k >= m) throw std::invalid_argument("--shard: expected 0 <= K < M, found \"" + text + "\"");
}

app::MonteCarloRequest to_request(const McArgs& a) {
  app::MonteCarloRequest r;
  r.scenario = a.scenario;
  r.overrides = parse_sets(a.sets);
  r.out = a.out;
  r.runs = a.runs;
  r.master_seed = a.seed;
  r.threads = a.threads;
  r.has_shard = !a.shard.empty();
  if (r.has_shard) parse_shard(a.shard, r.shard_index, r.shard_count);
  r.resume = a.resume;
  r.rerun_failed = a.rerun_failed;
  r.force = a.force;
  r.quiet = a.quiet;
  return r;
}

}  // namespace

void add_mc_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<McArgs>();
  CLI::App* cmd = app.add_subcommand("mc", "Monte-Carlo batch: N randomized, reproducible runs of a scenario");
  cmd->add_option("scenario", a->scenario, "Scenario JSON file")->required();
  cmd->add_option("--runs", a->runs, "Number of runs (default: monte_carlo.runs)");
  cmd->add_option("--threads", a->threads, "OpenMP threads over runs")->check(CLI::Range(1, 1024));
  cmd->add_option("--seed", a->seed, "Master seed (default: monte_carlo.master_seed); run i uses derive_run_seed(master, i)");
  cmd->add_option("--set", a->sets, "Override a scenario value: path.to.key=value (repeatable)");
  cmd->add_option("--out", a->out, "Output directory")->required();
  cmd->add_flag("--resume", a->resume, "Complete an interrupted batch in DIR (finished runs are kept)");
  cmd->add_flag("--rerun-failed", a->rerun_failed, "Rerun exactly the runs recorded as failed in DIR");
  cmd->add_flag("--force", a->force, "Overwrite the results of a previous batch in DIR");
  cmd->add_option("--shard", a->shard, "Run only shard K of M (run indices i with i % M == K), e.g. 0/4");
  cmd->add_flag("--quiet", a->quiet, "No progress bar");
  cmd->callback([&action, a] { action = [a] { return app::run_monte_carlo(to_request(*a), std::cout); }; });
}

}  // namespace winta::cli

// winta mc SCENARIO --runs N [--threads T] [--seed MASTER] [--set k=v]... --out DIR
//          [--resume] [--rerun-failed] [--shard K/M]
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/batch.h"
#include "app/batch_summary.h"
#include "app/monte_carlo.h"
#include "app/mpi_session.h"
#include "app/output_dir.h"
#include "app/run_outputs.h"
#include "app/run_pipeline.h"
#include "app/scenario.h"
#include "app/scenario_error.h"
#include "app/world_assets.h"
#include "cli/commands.h"
#include "evaluation/report_series.h"
#include "evaluation/run_evaluation.h"
#include "evaluation/run_record.h"
#include "io/atomic_file.h"

namespace winta::cli {
using nlohmann::json;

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

int run_mc(const McArgs& a) {
  // Under `mpirun -np P` (build option WINTA_MPI) rank r runs shard r/P into DIR/ranks/<r>.jsonl
  // and rank 0 gathers and writes the merged runs.jsonl and summary; otherwise rank 0 of 1.
  const app::MpiSession mpi;
  if (mpi.size() > 1 && !a.shard.empty())
    throw std::invalid_argument("--shard: expected no --shard under mpirun (rank r runs shard r/P), found " + a.shard);
  const auto overrides = parse_sets(a.sets);
  const app::ScenarioDocument doc = app::load_scenario_document(a.scenario, overrides);
  const app::Scenario base = app::parse_scenario(doc);
  app::BatchOptions opt;
  opt.runs = a.runs ? a.runs : static_cast<std::uint64_t>(base.monte_carlo.runs);
  opt.master_seed = a.seed ? a.seed : base.monte_carlo.master_seed;
  opt.threads = std::max(1, a.threads);
  if (!a.shard.empty()) parse_shard(a.shard, opt.shard_index, opt.shard_count);
  opt.rerun_failed = a.rerun_failed;
  opt.progress = !a.quiet;
  opt.runs_path = a.out + "/runs.jsonl";

  // What defines the batch; a resumed batch must match it exactly.
  const json batch = {{"scenario", base.name}, {"runs", opt.runs},
                      {"master_seed", opt.master_seed}, {"shard", {opt.shard_index, opt.shard_count}},
                      {"resolved", app::scenario_to_json(base)}};
  const bool continuing = a.resume || a.rerun_failed;
  std::exception_ptr setup_error;
  if (mpi.root()) {
    try {
      if (continuing && std::filesystem::exists(a.out + "/batch.json")) {
        const json old = json::parse(std::ifstream(a.out + "/batch.json"));
        if (old != batch)
          throw std::invalid_argument("--resume " + a.out + ": expected the same scenario, runs, master seed and shard "
                                      "as the interrupted batch, found a different batch definition in batch.json");
      }
      app::prepare_output_dir(a.out, continuing ? app::OutDirMode::Resume
                                                : (a.force ? app::OutDirMode::Force : app::OutDirMode::Fresh));
      if (a.force) std::filesystem::remove_all(a.out + "/ranks");  // an older MPI batch's per-rank records
      io::write_file_atomic(a.out + "/batch.json", batch.dump(2) + "\n");
      app::write_resolved_scenario(a.out, base);
    } catch (...) {
      setup_error = std::current_exception();
    }
  }
  if (!mpi.all_ok(!setup_error)) {
    if (setup_error) std::rethrow_exception(setup_error);
    return 2;  // rank 0 reports the error
  }
  if (mpi.size() > 1) {
    opt.shard_index = static_cast<std::uint64_t>(mpi.rank());
    opt.shard_count = static_cast<std::uint64_t>(mpi.size());
    std::filesystem::create_directories(a.out + "/ranks");
    opt.runs_path = a.out + "/ranks/" + std::to_string(mpi.rank()) + ".jsonl";
    opt.progress = opt.progress && mpi.root();
  }

  app::WorldCache worlds;
  const std::uint64_t series_runs = static_cast<std::uint64_t>(base.monte_carlo.series_runs);
  app::BatchReport report;
  std::exception_ptr batch_error;
  try {
  report = app::run_batch(opt, [&](std::uint64_t index, std::uint64_t seed) {
    app::Scenario s;
    try {
      s = app::scenario_for_run(doc, base, seed);
    } catch (const app::ScenarioError& e) {
      return eval::to_json(eval::failed_run(index, seed, std::string("scenario draw: ") + e.what()));
    }
    const auto world = worlds.get(s);
    const app::RunResult r = app::execute_run(s, *world, seed);
    if (index < series_runs && !r.failed) {
      std::vector<Trajectory> trajs;
      for (const auto& m : r.methods) {
        Trajectory t = m.result.trajectory;
        t.method = m.name;
        trajs.push_back(std::move(t));
      }
      eval::write_run_series(a.out + "/series/" + std::to_string(index), r.sim.drive.truth, trajs, r.sim.streams.gnss, r.eval_context);
      // WinTA-GIL's decisions of the run, for the report's timeline
      io::write_file_atomic(a.out + "/series/" + std::to_string(index) + "/events.jsonl", app::events_jsonl(r.methods));
    }
    return eval::to_json(app::to_run_record(r, index));
  });
  } catch (...) {
    batch_error = std::current_exception();
  }
  if (!mpi.all_ok(!batch_error)) {
    if (batch_error) std::rethrow_exception(batch_error);
    return 1;
  }

  auto records = eval::read_runs_jsonl_file(opt.runs_path, /*tolerate_truncated_tail=*/true);
  if (mpi.size() > 1) {
    std::ostringstream mine;
    for (const auto& r : records) mine << eval::to_json_line(r) << "\n";
    const auto texts = mpi.gather(mine.str());
    if (!mpi.root()) return 0;
    std::vector<std::vector<eval::RunRecord>> parts;
    for (std::size_t r = 0; r < texts.size(); ++r) {
      std::istringstream in(texts[r]);
      parts.push_back(eval::read_runs_jsonl(in, "rank " + std::to_string(r)));
    }
    records = eval::merge_run_records(parts);
    std::ostringstream lines;
    for (const auto& r : records) lines << eval::to_json_line(r) << "\n";
    io::write_file_atomic(a.out + "/runs.jsonl", lines.str());
    std::cout << "mpi: " << mpi.size() << " ranks gathered at rank 0\n";
  }
  std::cout << "batch " << base.name << ": " << report.already_done << " runs already done, " << report.executed
            << " run now (" << report.failed << " failed), " << records.size() << " in " << opt.runs_path << "\n";
  const json summary = app::write_batch_summary(a.out, base.name, records);
  app::print_summary_table(std::cout, summary);
  std::cout << "summary: " << a.out << "/summary.md\n";
  return 0;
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
  cmd->callback([&action, a] { action = [a] { return run_mc(*a); }; });
}

}  // namespace winta::cli

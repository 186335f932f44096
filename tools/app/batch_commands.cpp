#include "app/batch_commands.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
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
#include "app/sweep.h"
#include "app/world_assets.h"
#include "evaluation/report_series.h"
#include "evaluation/run_evaluation.h"
#include "evaluation/run_record.h"
#include "io/atomic_file.h"

namespace winta::app {
using nlohmann::json;

namespace {

BatchOptions batch_options(const MonteCarloRequest& a, const Scenario& base) {
  BatchOptions opt;
  opt.runs = a.runs ? a.runs : static_cast<std::uint64_t>(base.monte_carlo.runs);
  opt.master_seed = a.master_seed ? a.master_seed : base.monte_carlo.master_seed;
  opt.threads = std::max(1, a.threads);
  if (a.has_shard) {
    opt.shard_index = a.shard_index;
    opt.shard_count = a.shard_count;
  }
  opt.rerun_failed = a.rerun_failed;
  opt.progress = !a.quiet;
  opt.runs_path = a.out + "/runs.jsonl";
  opt.nees_path = a.out + "/nees_epochs.jsonl";
  return opt;
}

// Rank 0: checks a resumed batch against its definition, prepares DIR, writes batch.json and the
// resolved scenario. A resumed batch must match `batch` exactly.
void prepare_batch_dir(const MonteCarloRequest& a, const json& batch, const Scenario& base) {
  const bool continuing = a.resume || a.rerun_failed;
  if (continuing && std::filesystem::exists(a.out + "/batch.json")) {
    const json old = json::parse(std::ifstream(a.out + "/batch.json"));
    if (old != batch)
      throw std::invalid_argument("--resume " + a.out + ": expected the same scenario, runs, master seed and shard "
                                  "as the interrupted batch, found a different batch definition in batch.json");
  }
  prepare_output_dir(a.out, continuing ? OutDirMode::Resume : (a.force ? OutDirMode::Force : OutDirMode::Fresh));
  if (a.force) std::filesystem::remove_all(a.out + "/ranks");  // an older MPI batch's per-rank records
  io::write_file_atomic(a.out + "/batch.json", batch.dump(2) + "\n");
  write_resolved_scenario(a.out, base);
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) out.push_back(l);
  return out;
}

void write_nees_lines(const std::string& path, const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  io::write_file_atomic(path, text);
}

// The error series and events of a run, for the report's figures and WinTA-GIL timeline.
void write_series(const std::string& dir, const RunResult& r) {
  std::vector<Trajectory> trajs;
  for (const auto& m : r.methods) {
    Trajectory t = m.result.trajectory;
    t.method = m.name;
    trajs.push_back(std::move(t));
  }
  eval::write_run_series(dir, r.sim.drive.truth, trajs, r.sim.streams.gnss, r.eval_context);
  io::write_file_atomic(dir + "/events.jsonl", events_jsonl(r.methods));
}

// Every rank's records and sidecar lines gathered at rank 0, merged and written as DIR/runs.jsonl
// and DIR/nees_epochs.jsonl there.
std::vector<eval::RunRecord> gather_ranks(const MpiSession& mpi, const std::vector<eval::RunRecord>& records,
                                          const std::string& nees_path, const std::string& dir) {
  std::ostringstream mine;
  for (const auto& r : records) mine << eval::to_json_line(r) << "\n";
  const auto texts = mpi.gather(mine.str());
  std::string mine_nees;
  for (const auto& l : io::read_jsonl_lines(nees_path).lines) mine_nees += l + "\n";
  const auto nees_texts = mpi.gather(mine_nees);
  if (!mpi.root()) return {};
  std::vector<std::vector<eval::RunRecord>> parts;
  for (std::size_t r = 0; r < texts.size(); ++r) {
    std::istringstream in(texts[r]);
    parts.push_back(eval::read_runs_jsonl(in, "rank " + std::to_string(r)));
  }
  std::vector<eval::RunRecord> merged = eval::merge_run_records(parts);
  std::ostringstream lines;
  for (const auto& r : merged) lines << eval::to_json_line(r) << "\n";
  io::write_file_atomic(dir + "/runs.jsonl", lines.str());
  std::vector<std::vector<std::string>> nees_parts;
  for (const auto& t : nees_texts) nees_parts.push_back(split_lines(t));
  write_nees_lines(dir + "/nees_epochs.jsonl", eval::merge_nees_lines(nees_parts));
  return merged;
}

}  // namespace

int run_monte_carlo(const MonteCarloRequest& a, std::ostream& out) {
  // Under `mpirun -np P` (build option WINTA_MPI) rank r runs shard r/P into DIR/ranks/<r>.jsonl
  // and rank 0 gathers and writes the merged runs.jsonl and summary; otherwise rank 0 of 1.
  const MpiSession mpi;
  if (mpi.size() > 1 && a.has_shard)
    throw std::invalid_argument("--shard: expected no --shard under mpirun (rank r runs shard r/P), found " +
                                std::to_string(a.shard_index) + "/" + std::to_string(a.shard_count));
  const ScenarioDocument doc = load_scenario_document(a.scenario, a.overrides);
  const Scenario base = parse_scenario(doc);
  BatchOptions opt = batch_options(a, base);
  const json batch = {{"scenario", base.name}, {"runs", opt.runs},
                      {"master_seed", opt.master_seed}, {"shard", {opt.shard_index, opt.shard_count}},
                      {"resolved", scenario_to_json(base)}};
  std::exception_ptr setup_error;
  if (mpi.root()) {
    try {
      prepare_batch_dir(a, batch, base);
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
    opt.nees_path = a.out + "/ranks/" + std::to_string(mpi.rank()) + ".nees_epochs.jsonl";
    opt.progress = opt.progress && mpi.root();
  }

  WorldCache worlds;
  const std::uint64_t series_runs = static_cast<std::uint64_t>(base.monte_carlo.series_runs);
  BatchReport report;
  std::exception_ptr batch_error;
  try {
    report = run_batch(opt, [&](std::uint64_t index, std::uint64_t seed) {
      Scenario s;
      try {
        s = scenario_for_run(doc, base, seed);
      } catch (const ScenarioError& e) {
        return RunOutput{eval::to_json(eval::failed_run(index, seed, std::string("scenario draw: ") + e.what())), ""};
      }
      const RunResult r = execute_run(s, *worlds.get(s), seed);
      if (index < series_runs && !r.failed) write_series(a.out + "/series/" + std::to_string(index), r);
      return batch_run_output(r, index, s);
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
    records = gather_ranks(mpi, records, opt.nees_path, a.out);
    if (!mpi.root()) return 0;
    out << "mpi: " << mpi.size() << " ranks gathered at rank 0\n";
  }
  out << "batch " << base.name << ": " << report.already_done << " runs already done, " << report.executed
      << " run now (" << report.failed << " failed), " << records.size() << " in " << opt.runs_path << "\n";
  const json summary = write_batch_summary(a.out, base.name, records);
  print_summary_table(out, summary);
  out << "summary: " << a.out << "/summary.md\n";
  return 0;
}

int merge_batches(const MergeRequest& a, std::ostream& out) {
  std::vector<std::vector<eval::RunRecord>> parts;
  std::vector<std::vector<std::string>> nees_parts;
  std::vector<std::string> without_nees;
  json reference;
  std::string name;
  for (const auto& dir : a.inputs) {
    const std::string bj = dir + "/batch.json";
    if (!std::filesystem::exists(bj)) throw std::invalid_argument(dir + ": expected a batch directory, found no batch.json");
    json b = json::parse(std::ifstream(bj));
    name = b.value("scenario", "batch");
    b.erase("shard");
    if (reference.is_null()) reference = b;
    else if (b != reference)
      throw std::invalid_argument(bj + ": expected the same scenario, runs and master seed as " + a.inputs.front() +
                                  ", found a different batch");
    parts.push_back(eval::read_runs_jsonl_file(dir + "/runs.jsonl", /*tolerate_truncated_tail=*/true));
    if (std::filesystem::exists(dir + "/nees_epochs.jsonl")) {
      nees_parts.push_back(io::read_jsonl_lines(dir + "/nees_epochs.jsonl").lines);
    } else {
      without_nees.push_back(dir);
    }
  }
  const auto merged = eval::merge_run_records(parts);
  const auto merged_nees = eval::merge_nees_lines(nees_parts);
  prepare_output_dir(a.out, a.force ? OutDirMode::Force : OutDirMode::Fresh);
  std::ostringstream lines;
  for (const auto& r : merged) lines << eval::to_json_line(r) << "\n";
  io::write_file_atomic(a.out + "/runs.jsonl", lines.str());
  if (!nees_parts.empty()) write_nees_lines(a.out + "/nees_epochs.jsonl", merged_nees);
  reference["shard"] = {0, 1};
  io::write_file_atomic(a.out + "/batch.json", reference.dump(2) + "\n");
  const std::uint64_t expected = reference.value("runs", 0ull);
  out << "merged " << merged.size() << " runs from " << a.inputs.size() << " directories";
  if (merged.size() != expected) out << " (batch has " << expected << " runs: " << expected - merged.size() << " missing)";
  out << "\n";
  if (!nees_parts.empty() && !without_nees.empty())
    out << "nees_epochs: no nees_epochs.jsonl in " << without_nees.size() << " of " << a.inputs.size()
        << " directories (e.g. " << without_nees.front() << "): their runs have no per-epoch NEES\n";
  const json summary = write_batch_summary(a.out, name, merged);
  print_summary_table(out, summary);
  return 0;
}

int run_sweep_batch(const SweepRequest& a, std::ostream& out) {
  const ScenarioDocument doc = load_scenario_document(a.scenario, a.overrides);
  const Scenario base = parse_scenario(doc);

  SweepSpec spec;
  spec.params = a.params;
  spec.sample = a.sample;
  spec.points = a.points;
  SweepRunOptions opt;
  opt.runs = a.runs ? a.runs : static_cast<std::uint64_t>(base.monte_carlo.runs);
  opt.master_seed = a.master_seed ? a.master_seed : base.monte_carlo.master_seed;
  opt.threads = std::max(1, a.threads);
  opt.progress = !a.quiet;
  spec.design_seed = opt.master_seed;

  const SweepPlan plan = make_sweep_plan(spec);
  // Every point's scenario is validated before anything runs or is written.
  const auto points = resolve_sweep_points(doc, plan);

  const json def = sweep_definition(base.name, spec, plan, opt, base);
  if (a.resume && std::filesystem::exists(a.out + "/sweep_def.json")) {
    const json old = json::parse(std::ifstream(a.out + "/sweep_def.json"));
    if (old != def)
      throw std::invalid_argument("--resume " + a.out + ": expected the same scenario, parameters, runs and seed as the "
                                  "interrupted sweep, found a different sweep definition in sweep_def.json");
  }
  prepare_output_dir(a.out, a.resume ? OutDirMode::Resume
                                          : (a.force ? OutDirMode::Force : OutDirMode::Fresh));
  if (a.force) std::filesystem::remove_all(a.out + "/points");  // stale points of an older sweep
  io::write_file_atomic(a.out + "/sweep_def.json", def.dump(2) + "\n");
  write_resolved_scenario(a.out, base);

  out << "sweep " << base.name << ": " << plan.kind << ", " << plan.points.size() << " points x " << opt.runs
            << " runs (master seed " << opt.master_seed << ")\n";
  out << replaced_draws_note(replaced_draw_keys(points));
  run_sweep(a.out, base.name, plan, points, opt);
  out << "sweep: " << a.out << "/sweep.md, " << a.out << "/sweep.json\n";
  return 0;
}

}  // namespace winta::app

#include "app/run_pipeline.h"

#include <chrono>
#include <cstdio>

#include "app/evaluate_methods.h"
#include "app/run_outputs.h"
#include "io/atomic_file.h"

namespace winta::app {
namespace {
using nlohmann::json;
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

RunResult execute_run(const Scenario& s, const WorldAssets& world, std::uint64_t run_seed, const RunOptions& opt) {
  RunResult r;
  SimulationOptions sim_opt;
  sim_opt.run_lidar = opt.run_lidar;
  sim_opt.on_scan = opt.on_scan;
  r.sim = simulate_streams(s, world, run_seed, sim_opt);
  r.failed = r.sim.failed;
  r.failure_reason = r.sim.failure_reason;
  if (r.failed) r.reference.truth = r.sim.drive.truth;  // what the drive produced before it failed
  if (r.failed || !opt.run_estimators) return r;

  r.reference = truth_reference(s, r.sim);
  r.eval_context = evaluation_context(r.reference, s.evaluation.metrics);
  auto t0 = Clock::now();
  r.methods = run_methods(r.sim.streams, selected_methods(s.estimator.methods), s.estimator.options);
  r.sim.times.methods_s = seconds_since(t0);
  t0 = Clock::now();
  EvaluationSettings settings;
  settings.truth = s.evaluation.metrics;
  evaluate(r.reference, r.sim.streams, settings, r.methods);
  r.sim.times.metrics_s = seconds_since(t0);
  return r;
}

eval::RunRecord to_run_record(const RunResult& r, std::uint64_t run_index) {
  std::vector<eval::NamedMethodMetrics> methods;
  methods.reserve(r.methods.size());
  for (const auto& m : r.methods) methods.push_back({m.name, m.metrics});
  return eval::run_record(run_index, r.sim.seed, methods,
                          r.failed ? std::optional<std::string>(r.failure_reason) : std::nullopt);
}

eval::RunNeesEpochs to_nees_epochs(const RunResult& r, std::uint64_t run_index, double period_s) {
  eval::RunNeesEpochs n;
  n.run = run_index;
  n.seed = r.sim.seed;
  n.period_s = period_s;
  if (r.failed || r.reference.kind != ReferenceKind::Truth) return n;
  for (const auto& m : r.methods) {
    if (!m.applicable) continue;
    const std::vector<eval::ErrorSample> errors =
        eval::compute_errors(m.result.trajectory, r.reference.truth, r.eval_context.opts.truth_tolerance_s);
    eval::MethodNeesEpochs e{
        eval::at_float_precision(eval::sample_nees_epochs(errors, eval::NeesQuantity::Heading, period_s)),
        eval::at_float_precision(eval::sample_nees_epochs(errors, eval::NeesQuantity::Position, period_s))};
    if (!e.heading.epoch.empty() || !e.position.epoch.empty()) n.methods[m.name] = std::move(e);
  }
  return n;
}

RunOutput batch_run_output(const RunResult& r, std::uint64_t run_index, const Scenario& scenario) {
  const double period_s = 1.0 / scenario.estimator.options.output_rate_hz;
  return {eval::to_json(to_run_record(r, run_index)), eval::to_nees_line(to_nees_epochs(r, run_index, period_s))};
}

void write_resolved_scenario(const std::string& dir, const Scenario& scenario) {
  io::write_file_atomic(dir + "/scenario.resolved.json", scenario_to_json(scenario).dump(2) + "\n");
}

void write_run_outputs(const std::string& dir, const Scenario& scenario, const RunResult& run) {
  const SimulatedRun& sim = run.sim;
  json header = json::object();
  header["seed"] = sim.seed;
  header["status"] = run.failed ? "failed" : "ok";
  header["reason"] = run.failure_reason;
  header["scenario"] = scenario.name;
  header["run"] = {{"distance_m", sim.drive.distance_m},
                   {"motion_onset_s", sim.drive.motion_onset_s},
                   {"cross_track_max_m", sim.drive.cross_track_max_m},
                   {"gnss_epochs", sim.streams.gnss.size()},
                   {"lio_outputs", sim.streams.lio.size()},
                   {"lidar_points", sim.lidar_points},
                   {"initial_heading_error_deg", number_or_null(sim.heading_prior_error_deg)}};
  json outages = json::array();
  for (const auto& [a, b] : run.reference.gnss_outages_s) outages.push_back({number_or_null(a), number_or_null(b)});
  header["run"]["gnss_outages_s"] = outages;
  write_outputs(dir, {sim.streams, run.reference, run.methods, header, "scenario.resolved.json", scenario_to_json(scenario)});
  if (!sim.dynamic_objects.empty() && !sim.drive.truth.empty())  // the moving objects' truth, at the LiDAR's sweep rate
    io::write_file_atomic(dir + "/dynamic_objects.csv",
                          sim::dynamic_objects_csv(sim.dynamic_objects, sim.drive.truth.t_begin(), sim.drive.truth.t_end(),
                                                   scenario.lidar.scan_rate_hz));
}

void print_run_table(std::ostream& os, const RunResult& run) {
  const char* cols[] = {"heading_rmse_deg", "position_rmse_m", "startup_heading_rmse_deg", "recovery_heading_rmse_deg",
                        "convergence_time_s"};
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-21s %12s %12s %12s %12s %12s  %s\n", "method", "heading[deg]", "pos[m]",
                "startup[deg]", "recov[deg]", "conv0.1[s]", "status");
  os << buf;
  for (const auto& m : run.methods) {
    os << (std::snprintf(buf, sizeof buf, "%-21s", m.name.c_str()), buf);
    for (const char* c : cols) {
      const auto it = m.metrics.values.find(c);
      if (it == m.metrics.values.end()) std::snprintf(buf, sizeof buf, " %12s", "-");
      else std::snprintf(buf, sizeof buf, " %12.4f", it->second);
      os << buf;
    }
    os << "  " << (m.metrics.failed ? "FAILED: " + m.metrics.failure_reason : "ok") << "\n";
  }
}

}  // namespace winta::app

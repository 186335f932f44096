// winta bench sim|lidar|lio|mc [SCENARIO] [--json]: speed figures measured in one process, as
// ratios against a reference measured in the same run where the issue asks for one (shared,
// noisy machines make absolute timings in tests meaningless).
#include <mujoco/mujoco.h>
#include <omp.h>

#include <chrono>
#include <iostream>

#include "app/run_pipeline.h"
#include "app/scenario.h"
#include "app/world_assets.h"
#include "cli/commands.h"
#include "core/random.h"
#include "evaluation/odometry_drift.h"
#include "sim/lidar/lidar_bench.h"

namespace winta::cli {
using nlohmann::json;

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

json bench_sim(const app::Scenario& s) {
  const auto world = app::build_world_assets(s);
  app::RunOptions opt;
  opt.run_lidar = false;
  opt.run_estimators = false;
  const auto t0 = Clock::now();
  const app::RunResult r = app::execute_run(s, *world, s.seed, opt);
  const double total = since(t0);
  const double steps = static_cast<double>(r.sim.drive.truth.samples.size());
  return {{"scenario", s.name},
          {"simulated_s", s.duration_s},
          {"drive_s", r.sim.times.drive_s},
          {"imu_s", r.sim.times.imu_s},
          {"gnss_s", r.sim.times.gnss_s},
          {"total_s", total},
          {"us_per_physics_step", 1e6 * r.sim.times.drive_s / steps},
          {"real_time_factor", s.duration_s / total},
          {"target_total_s_per_60s", 1.0},
          {"total_s_per_60s", total * 60.0 / s.duration_s}};
}

json bench_lidar(const app::Scenario& s) {
  const auto world = app::build_world_assets(s);
  const mjModel* m = world->model->model();
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  sim::LidarBenchOptions opt;
  // Sensor on the roof of the parked vehicle at the route start.
  opt.p_w_sensor_m = Eigen::Vector3d(d->xpos[3 * world->model->vehicle_root_body()],
                                     d->xpos[3 * world->model->vehicle_root_body() + 1], 1.8);
  opt.mj_body_exclude = world->model->vehicle_root_body();
  const sim::LidarBenchResult b = sim::bench_embree_vs_mjray(m, d, *world->scene, opt);
  mj_deleteData(d);
  return {{"scenario", s.name},
          {"rays", b.n_rays},
          {"embree16_mrays_s", b.embree16_mrays_s},
          {"embree1_mrays_s", b.embree1_mrays_s},
          {"mjray_mrays_s", b.mjray_mrays_s},
          {"full_scan_mrays_s", b.full_scan_mrays_s},
          {"ratio_embree16_over_mjray", b.ratio_embree16_over_mjray},
          {"max_abs_distance_diff_m", b.max_abs_distance_diff_m},
          {"hit_miss_disagreements", b.n_hit_miss_disagreements},
          {"targets", {{"ratio_min", 30.0}, {"embree16_mrays_s_min", 40.0}}}};
}

json drift_json(const eval::OdometryDrift& d) {
  return {{"outputs", d.samples},
          {"degenerate_outputs", d.degenerate_samples},
          {"finite", d.finite},
          {"distance_m", d.distance_m},
          {"final_position_error_m", d.final_position_error_m},
          {"final_position_error_pct", d.final_position_error_pct},
          {"max_position_error_m", d.max_position_error_m},
          {"final_yaw_error_deg", d.final_yaw_error_deg},
          {"max_abs_yaw_error_deg", d.max_abs_yaw_error_deg},
          {"segment_translation_drift_pct", d.segment_translation_drift_pct},
          {"segment_yaw_drift_deg_per_100m", d.segment_yaw_drift_deg_per_100m},
          {"targets", {{"final_position_error_pct_max", 0.5}, {"abs_yaw_error_deg_max_per_500m", 0.5}}}};
}

json bench_lio(const app::Scenario& s) {
  const auto world = app::build_world_assets(s);
  app::RunOptions opt;
  opt.run_estimators = false;
  const app::RunResult r = app::execute_run(s, *world, s.seed, opt);
  const auto& t = r.sim.lio_timings;
  const double scans = static_cast<double>(std::max<std::uint64_t>(1, t.scans));
  return {{"scenario", s.name},
          {"lidar_model", sim::lidar_model_name(s.lidar.model)},
          {"scans", t.scans},
          {"raw_points_per_scan", t.raw_points / scans},
          {"used_points_per_scan", t.used_points / scans},
          {"ms_per_scan", t.ms_per_scan()},
          {"searches_per_scan", t.searches / scans},
          {"iterations_per_scan", t.iterations / scans},
          {"voxel_plane_hit_fraction", t.queries ? static_cast<double>(t.voxel_plane_hits) / t.queries : 0.0},
          {"scans_per_s", t.total_s() > 0 ? t.scans / t.total_s() : 0.0},
          {"split_ms_per_scan",
           {{"propagate", 1e3 * t.propagate_s / scans}, {"deskew", 1e3 * t.deskew_s / scans},
            {"downsample", 1e3 * t.downsample_s / scans}, {"correspondences", 1e3 * t.correspondences_s / scans},
            {"solve", 1e3 * t.solve_s / scans}, {"map_update", 1e3 * t.map_update_s / scans}}},
          {"lidar_generation_ms_per_scan", 1e3 * r.sim.times.lidar_s / scans},
          {"target_ms_per_scan", 1.5},
          {"drift", drift_json(eval::odometry_drift(r.sim.drive.truth, r.sim.streams.lio))}};
}

json bench_mc(const app::Scenario& s, int runs_per_arm) {
  const auto world = app::build_world_assets(s);
  // One full-fidelity run, and the MuJoCo drive alone (the physics floor).
  auto t0 = Clock::now();
  const app::RunResult full = app::execute_run(s, *world, derive_run_seed(1, 0));
  const double full_s = since(t0);
  app::RunOptions floor_opt;
  floor_opt.run_lidar = false;
  floor_opt.run_estimators = false;
  t0 = Clock::now();
  app::execute_run(s, *world, derive_run_seed(1, 0), floor_opt);
  const double physics_floor_s = full.sim.times.drive_s;
  const double sim_only_s = since(t0);
  // Throughput with 1 and 2 threads over the same runs.
  auto batch = [&](int threads) {
    const auto t = Clock::now();
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (int i = 0; i < runs_per_arm; ++i) app::execute_run(s, *world, derive_run_seed(2, static_cast<std::uint64_t>(i)));
    return since(t);
  };
  const double t1 = batch(1);
  const double t2 = batch(2);
  return {{"scenario", s.name},
          {"simulated_s", s.duration_s},
          {"seconds_per_run", full_s},
          {"physics_floor_s", physics_floor_s},
          {"sim_without_lidar_s", sim_only_s},
          {"ratio_to_physics_floor", full_s / physics_floor_s},
          {"real_time_factor", s.duration_s / full_s},
          {"stage_s", {{"drive", full.sim.times.drive_s}, {"imu", full.sim.times.imu_s}, {"gnss", full.sim.times.gnss_s},
                       {"lidar", full.sim.times.lidar_s}, {"lio", full.sim.times.lio_s}, {"methods", full.sim.times.methods_s},
                       {"metrics", full.sim.times.metrics_s}}},
          {"runs_per_arm", runs_per_arm},
          {"one_thread_s", t1},
          {"two_threads_s", t2},
          {"speedup_2_threads", t1 / t2},
          {"projected_1000_runs_min", 1000.0 * t2 / runs_per_arm / 60.0},
          {"targets", {{"seconds_per_run_max", 2.0}, {"ratio_to_physics_floor_max", 2.5}, {"speedup_min", 1.8}}}};
}

void print_human(const json& j, const std::string& indent = "") {
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it->is_object()) {
      std::cout << indent << it.key() << ":\n";
      print_human(*it, indent + "  ");
    } else {
      std::cout << indent << it.key() << ": " << it->dump() << "\n";
    }
  }
}
}  // namespace

void add_bench_command(CLI::App& app, Action& action) {
  struct Args {
    std::string what, scenario = "scenarios/default.json";
    std::vector<std::string> sets;
    bool json_out = false;
    int runs = 4;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("bench", "Speed benchmarks: sim, lidar, lio, mc (figures and ratios from one process)");
  cmd->add_option("what", a->what, "sim | lidar | lio | mc")->required()->check(CLI::IsMember({"sim", "lidar", "lio", "mc"}));
  cmd->add_option("scenario", a->scenario, "Scenario (default scenarios/default.json)");
  cmd->add_option("--set", a->sets, "Override a scenario value: path.to.key=value (repeatable)");
  cmd->add_option("--runs", a->runs, "mc: runs per thread-count arm (default 4)")->check(CLI::Range(2, 1000));
  cmd->add_flag("--json", a->json_out, "Print one JSON object");
  cmd->callback([&action, a] {
    action = [a] {
      const app::Scenario s = app::load_scenario(a->scenario, parse_sets(a->sets));
      json out;
      if (a->what == "sim") out = bench_sim(s);
      else if (a->what == "lidar") out = bench_lidar(s);
      else if (a->what == "lio") out = bench_lio(s);
      else out = bench_mc(s, a->runs);
      out["bench"] = a->what;
      if (a->json_out) std::cout << out.dump() << "\n";
      else print_human(out);
      return 0;
    };
  });
}

}  // namespace winta::cli

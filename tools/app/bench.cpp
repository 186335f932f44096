#include "app/bench.h"

#include <mujoco/mujoco.h>
#include <omp.h>

#include <algorithm>
#include <chrono>

#include "app/run_pipeline.h"
#include "app/world_assets.h"
#include "core/random.h"
#include "evaluation/odometry_drift.h"
#include "sim/lidar/lidar_bench.h"

namespace winta::app {
using nlohmann::json;

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

json bench_sim(const Scenario& s) {
  const auto world = build_world_assets(s);
  RunOptions opt;
  opt.run_lidar = false;
  opt.run_estimators = false;
  const auto t0 = Clock::now();
  const RunResult r = execute_run(s, *world, s.seed, opt);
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

json bench_lidar(const Scenario& s) {
  const auto world = build_world_assets(s);
  const mjModel* m = world->model->model();
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  sim::LidarBenchOptions opt;
  // Sensor on the roof of the parked vehicle at the route start.
  opt.p_w_sensor_m = Eigen::Vector3d(d->xpos[3 * world->model->vehicle_root_body()],
                                     d->xpos[3 * world->model->vehicle_root_body() + 1], 1.8);
  opt.mj_body_exclude = world->model->vehicle_root_body();
  opt.moving_objects = 20;  // issue 18: 20 moving objects may cost at most 25 % more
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
          {"moving_objects", {{"count", opt.moving_objects},
                              {"full_scan_mrays_s", b.full_scan_moving_mrays_s},
                              {"cost_ratio_to_none", b.moving_cost_ratio},
                              {"points_on_objects_fraction", b.moving_points_fraction}}},
          {"targets", {{"ratio_min", 30.0}, {"embree16_mrays_s_min", 40.0}, {"moving_cost_ratio_max", 1.25}}}};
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

json bench_lio(const Scenario& s) {
  const auto world = build_world_assets(s);
  RunOptions opt;
  opt.run_estimators = false;
  const RunResult r = execute_run(s, *world, s.seed, opt);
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

json bench_mc(const Scenario& s, int runs_per_arm) {
  const auto world = build_world_assets(s);
  // One full-fidelity run, and the MuJoCo drive alone (the physics floor).
  auto t0 = Clock::now();
  const RunResult full = execute_run(s, *world, derive_run_seed(1, 0));
  const double full_s = since(t0);
  RunOptions floor_opt;
  floor_opt.run_lidar = false;
  floor_opt.run_estimators = false;
  t0 = Clock::now();
  execute_run(s, *world, derive_run_seed(1, 0), floor_opt);
  const double physics_floor_s = full.sim.times.drive_s;
  const double sim_only_s = since(t0);
  // Throughput with 1 and 2 threads over the same runs.
  auto batch = [&](int threads) {
    const auto t = Clock::now();
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (int i = 0; i < runs_per_arm; ++i) execute_run(s, *world, derive_run_seed(2, static_cast<std::uint64_t>(i)));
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

}  // namespace

json run_bench(const std::string& what, const Scenario& s, int runs_per_arm) {
  json out;
  if (what == "sim") out = bench_sim(s);
  else if (what == "lidar") out = bench_lidar(s);
  else if (what == "lio") out = bench_lio(s);
  else if (what == "mc") out = bench_mc(s, runs_per_arm);
  else throw std::invalid_argument("bench: expected sim, lidar, lio or mc, found \"" + what + "\"");
  out["bench"] = what;
  return out;
}

}  // namespace winta::app

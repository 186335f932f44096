// winta export SCENARIO --seed S [--set k=v]... --out DIR: the sensor streams of one run in
// formats other tools read unchanged: imu.txt / gnss.txt (KF-GINS), gnss.pos (RTKLIB),
// truth.nav (KF-GINS), truth.tum (evo, ov_eval) and lidar/NNNNNN.pcd (PCL, CloudCompare; scan
// times in the '# winta' comment are GPS seconds of week, the clock of imu.txt).
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/output_dir.h"
#include "app/run_outputs.h"
#include "app/run_pipeline.h"
#include "app/scenario.h"
#include "app/world_assets.h"
#include "cli/commands.h"
#include "io/atomic_file.h"
#include "io/kfgins.h"
#include "io/pcd.h"
#include "io/rtklib_pos.h"
#include "io/tum.h"

namespace winta::cli {

void add_export_command(CLI::App& app, Action& action) {
  struct Args {
    std::string scenario, out;
    std::vector<std::string> sets;
    std::uint64_t seed = 0;
    int gps_week = 2300;       // GPS week of simulation time 0
    double gps_sow_s = 100000.0;  // GPS seconds of week of simulation time 0 (KF-GINS files use SOW)
    bool no_lidar = false, force = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("export", "Write one run's sensor streams and truth in KF-GINS, RTKLIB, TUM and PCD formats");
  cmd->add_option("scenario", a->scenario, "Scenario JSON file")->required();
  auto* seed_opt = cmd->add_option("--seed", a->seed, "Run seed (default: the scenario's seed)");
  cmd->add_option("--set", a->sets, "Override a scenario value: path.to.key=value (repeatable)");
  cmd->add_option("--out", a->out, "Output directory")->required();
  cmd->add_option("--gps-week", a->gps_week, "GPS week of simulation time 0 (default 2300)");
  cmd->add_option("--gps-sow", a->gps_sow_s, "GPS seconds of week of simulation time 0 (default 100000)");
  cmd->add_flag("--no-lidar", a->no_lidar, "Skip the LiDAR scans");
  cmd->add_flag("--force", a->force, "Overwrite results in an existing output directory");
  cmd->callback([&action, a, seed_opt] {
    const bool has_seed = seed_opt->count() > 0;
    action = [a, has_seed] {
      const app::Scenario s = app::load_scenario(a->scenario, parse_sets(a->sets));
      app::prepare_output_dir(a->out, a->force ? app::OutDirMode::Force : app::OutDirMode::Fresh);
      const std::uint64_t seed = has_seed ? a->seed : s.seed;
      const auto world = app::build_world_assets(s);
      app::RunOptions opt;
      opt.run_estimators = false;
      opt.run_lidar = !a->no_lidar;
      if (opt.run_lidar) {
        std::filesystem::create_directories(a->out + "/lidar");
        // Scan times on the clock of imu.txt (GPS seconds of week): a replay with
        // file_time_of_t0_s = --gps-sow reads scans and IMU with the same rounding, so scan ends
        // and IMU epochs that coincide in the simulation still coincide
        // (tools/app/replay_notes.md, "PCD scans").
        opt.on_scan = [&](std::size_t k, const LidarScan& scan) {
          char name[32];
          std::snprintf(name, sizeof name, "/lidar/%06zu.pcd", k);
          LidarScan file_scan = scan;
          file_scan.t_start_s += a->gps_sow_s;
          file_scan.t_end_s += a->gps_sow_s;
          io::write_pcd(a->out + name, file_scan);
        };
      }
      const app::RunResult r = app::execute_run(s, *world, seed, opt);
      if (r.failed) {
        std::cerr << "winta: export failed: " << r.failure_reason << "\n";
        return 1;
      }
      const LocalNedFrame frame(s.origin.geodetic());
      const double t0_gps_s = a->gps_week * 604800.0 + a->gps_sow_s;
      io::write_kfgins_imu(a->out + "/imu.txt", r.sim.streams.imu, a->gps_sow_s);
      io::write_kfgins_gnss(a->out + "/gnss.txt", r.sim.streams.gnss, a->gps_sow_s);
      io::RtklibPosWriteOptions pos;
      pos.t0_gps_s = t0_gps_s;
      io::write_rtklib_pos(a->out + "/gnss.pos", r.sim.streams.gnss, pos);
      io::write_kfgins_nav(a->out + "/truth.nav", r.sim.drive.truth, frame, t0_gps_s);
      io::TumWriteOptions tum;
      tum.t0_s = a->gps_sow_s;
      io::write_tum(a->out + "/truth.tum", app::truth_as_trajectory(r.sim.drive.truth, 100.0), tum);
      app::write_resolved_scenario(a->out, s);
      std::cout << "exported " << r.sim.streams.imu.size() << " IMU samples, " << r.sim.streams.gnss.size() << " GNSS epochs"
                << (opt.run_lidar ? ", LiDAR scans in lidar/" : "") << " to " << a->out << "\n";
      return 0;
    };
  });
}

}  // namespace winta::cli

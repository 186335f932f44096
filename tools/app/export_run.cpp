#include "app/export_run.h"

#include <cstdio>
#include <filesystem>

#include "app/output_dir.h"
#include "app/run_outputs.h"
#include "app/run_pipeline.h"
#include "app/world_assets.h"
#include "io/atomic_file.h"
#include "io/kfgins.h"
#include "io/pcd.h"
#include "io/rtklib_pos.h"
#include "io/tum.h"

namespace winta::app {

int export_run(const Scenario& s, const ExportRequest& a, std::ostream& out, std::ostream& err) {
  prepare_output_dir(a.out, a.force ? OutDirMode::Force : OutDirMode::Fresh);
  const auto world = build_world_assets(s);
  RunOptions opt;
  opt.run_estimators = false;
  opt.run_lidar = a.lidar;
  if (opt.run_lidar) {
    std::filesystem::create_directories(a.out + "/lidar");
    // Scan times on the clock of imu.txt (GPS seconds of week): a replay with
    // file_time_of_t0_s = --gps-sow reads scans and IMU with the same rounding, so scan ends
    // and IMU epochs that coincide in the simulation still coincide
    // (tools/app/replay_notes.md, "PCD scans").
    opt.on_scan = [&](std::size_t k, const LidarScan& scan) {
      char name[32];
      std::snprintf(name, sizeof name, "/lidar/%06zu.pcd", k);
      LidarScan file_scan = scan;
      file_scan.t_start_s += a.gps_sow_s;
      file_scan.t_end_s += a.gps_sow_s;
      io::write_pcd(a.out + name, file_scan);
    };
  }
  const RunResult r = execute_run(s, *world, a.seed, opt);
  if (r.failed) {
    err << "winta: export failed: " << r.failure_reason << "\n";
    return 1;
  }
  const LocalNedFrame frame(s.origin.geodetic());
  const double t0_gps_s = a.gps_week * 604800.0 + a.gps_sow_s;
  io::write_kfgins_imu(a.out + "/imu.txt", r.sim.streams.imu, a.gps_sow_s);
  io::write_kfgins_gnss(a.out + "/gnss.txt", r.sim.streams.gnss, a.gps_sow_s);
  io::RtklibPosWriteOptions pos;
  pos.t0_gps_s = t0_gps_s;
  io::write_rtklib_pos(a.out + "/gnss.pos", r.sim.streams.gnss, pos);
  io::write_kfgins_nav(a.out + "/truth.nav", r.sim.drive.truth, frame, t0_gps_s);
  io::TumWriteOptions tum;
  tum.t0_s = a.gps_sow_s;
  io::write_tum(a.out + "/truth.tum", truth_as_trajectory(r.sim.drive.truth, 100.0), tum);
  write_resolved_scenario(a.out, s);
  out << "exported " << r.sim.streams.imu.size() << " IMU samples, " << r.sim.streams.gnss.size() << " GNSS epochs"
      << (opt.run_lidar ? ", LiDAR scans in lidar/" : "") << " to " << a.out << "\n";
  return 0;
}

}  // namespace winta::app

#pragma once
// `winta export`: the sensor streams of one run in formats other tools read unchanged: imu.txt /
// gnss.txt (KF-GINS), gnss.pos (RTKLIB), truth.nav (KF-GINS), truth.tum (evo, ov_eval) and
// lidar/NNNNNN.pcd (PCL, CloudCompare; scan times in the '# winta' comment are GPS seconds of
// week, the clock of imu.txt).
#include <cstdint>
#include <ostream>
#include <string>

#include "app/scenario.h"

namespace winta::app {

struct ExportRequest {
  std::string out;              // output directory
  bool force = false;           // overwrite results in an existing one
  std::uint64_t seed = 0;       // run seed
  int gps_week = 2300;          // GPS week of simulation time 0
  double gps_sow_s = 100000.0;  // GPS seconds of week of simulation time 0 (KF-GINS files use SOW)
  bool lidar = true;            // write lidar/NNNNNN.pcd
};

// Returns the exit code (1 when the simulation failed, with the reason on `err`).
int export_run(const Scenario& scenario, const ExportRequest& request, std::ostream& out, std::ostream& err);

}  // namespace winta::app

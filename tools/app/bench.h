#pragma once
// `winta bench`: speed figures measured in one process, as ratios against a reference measured in
// the same run where one is asked for (shared, noisy machines make absolute timings in tests
// meaningless). Wall-clock figures only: nothing here is a result file.
#include <string>

#include <nlohmann/json.hpp>

#include "app/scenario.h"

namespace winta::app {

// what: "sim" (drive, IMU, GNSS), "lidar" (Embree vs mj_ray), "lio" (per-scan split and drift)
// or "mc" (full runs, physics floor, 1- and 2-thread throughput over runs_per_arm runs).
nlohmann::json run_bench(const std::string& what, const Scenario& scenario, int runs_per_arm);

}  // namespace winta::app

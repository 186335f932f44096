#pragma once
// The logged stream source: real (or exported) sensor files named by a replay description
// (app/replay_description.h) -> the streams the methods see, with the description's simulated
// outages withheld, and the held-back fixes as the reference.
#include <vector>

#include <nlohmann/json.hpp>

#include "app/reference.h"
#include "app/replay_description.h"
#include "app/sensor_streams.h"

namespace winta::app {

struct LoadedStreams {
  SensorStreams streams;               // gnss: the epochs outside the outages
  Reference reference;                 // HeldBackFixes
  double file_time_of_t0_s = 0.0;      // time of t_s = 0 in the files' own time base
  nlohmann::json info = nlohmann::json::object();  // decoding facts (rows dropped, time map, ...)
};

// Reads the files of `d` (and runs winta's LIO over source.pcd_dir), withholds the outages and
// sets the heading prior (initial_heading). Throws io::InputError / ScenarioError on bad files,
// std::invalid_argument when the outages or the heading source cannot be applied to the log.
LoadedStreams load_streams(const ReplayDescription& d);

// winta's LIO over PCD scans (io/pcd_directory.h) with the IMU, exactly as `winta run` feeds it
// (every IMU sample up to a scan's end before the scan). Scans are read one at a time.
// pcd_t0_s: time of replay t = 0 on the scans' clock.
std::vector<OdometrySample> run_lio_on_pcd(const ReplayDescription& d, const std::vector<ImuSample>& imu,
                                           double pcd_t0_s);

}  // namespace winta::app

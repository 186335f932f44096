#pragma once
// The simulated stream source: MuJoCo drive -> truth -> IMU, GNSS, LiDAR scans -> LIO, and the
// heading prior, each from its own random stream of the run seed (core/random.h), so the same
// seed gives the same bytes whatever the thread count.
#include <cstdint>
#include <functional>
#include <string>

#include "app/reference.h"
#include "app/scenario.h"
#include "app/sensor_streams.h"
#include "app/world_assets.h"
#include "core/lidar_scan.h"
#include "estimator/lio/lio_timings.h"
#include "sim/world/drive.h"
#include "sim/world/dynamic_objects.h"

namespace winta::app {

// Wall-clock seconds of each stage (for `winta bench`; never written into any result file).
struct StageTimes {
  double drive_s = 0, imu_s = 0, gnss_s = 0, lidar_s = 0, lio_s = 0, methods_s = 0, metrics_s = 0;
  double total() const { return drive_s + imu_s + gnss_s + lidar_s + lio_s + methods_s + metrics_s; }
};

struct SimulatedRun {
  std::uint64_t seed = 0;
  sim::DriveResult drive;  // truth and route; the streams use drive.mounting, the estimator streams.mounting
  std::vector<sim::DynamicObject> dynamic_objects;  // the run's moving objects (explicit + generated), seen by the LiDAR
  // The streams carry the stamps of scenario.timing; streams.mounting is the true mounting
  // perturbed by scenario.calibration_error.
  SensorStreams streams;
  double heading_prior_error_deg = 0.0;  // drawn initial heading error (prior - truth)
  std::size_t lidar_points = 0;
  est::LioTimings lio_timings;
  bool failed = false;  // the simulation threw: the streams hold what came before
  std::string failure_reason;
  StageTimes times;
};

struct SimulationOptions {
  bool run_lidar = true;  // false: no LiDAR scans and no LIO
  // Called with every LiDAR scan as it is generated (export writes PCD files); may be empty.
  std::function<void(std::size_t index, const LidarScan&)> on_scan;
};

// Throws only for programming errors; a simulation that throws is returned with failed = true.
SimulatedRun simulate_streams(const Scenario& scenario, const WorldAssets& world, std::uint64_t run_seed,
                              const SimulationOptions& options = {});

// The truth and the GNSS outages the evaluation scores against: derived from the stream the
// estimators saw (evaluation.outages, at the receiver's gnss.rate_hz).
Reference truth_reference(const Scenario& scenario, const SimulatedRun& run);

}  // namespace winta::app

#pragma once
// One run of a scenario with one seed: MuJoCo drive -> truth -> IMU, GNSS, LiDAR scans -> LIO
// -> the eight methods -> metrics. The seed alone decides every random stream, so the same
// seed gives the same bytes whatever the thread count.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "app/scenario.h"
#include "app/world_assets.h"
#include "core/gnss_sample.h"
#include "core/imu_sample.h"
#include "core/lidar_scan.h"
#include "core/mounting.h"
#include "core/odometry_sample.h"
#include "core/truth.h"
#include "estimator/ins/initialization.h"
#include "estimator/lio/lio_timings.h"
#include "estimator/methods/estimator_input.h"
#include "evaluation/metrics.h"
#include "evaluation/run_record.h"
#include "sim/world/drive.h"

namespace winta::app {

struct MethodRun {
  std::string name;
  est::MethodResult result;
  eval::MethodMetrics metrics;
};

// Wall-clock seconds of each stage (for `winta bench`; never written into runs.jsonl).
struct StageTimes {
  double drive_s = 0, imu_s = 0, gnss_s = 0, lidar_s = 0, lio_s = 0, methods_s = 0, metrics_s = 0;
  double total() const { return drive_s + imu_s + gnss_s + lidar_s + lio_s + methods_s + metrics_s; }
};

struct RunResult {
  std::uint64_t seed = 0;
  sim::DriveResult drive;               // truth and route
  std::vector<ImuSample> imu;
  std::vector<GnssSample> gnss;
  std::vector<OdometrySample> lio;
  // What the estimator is given: the true mounting perturbed by scenario.calibration_error
  // (the simulator always uses drive.mounting); the streams above carry the stamps of
  // scenario.timing.
  Mounting nominal_mounting;
  est::InitialHeading heading_prior;
  double heading_prior_error_deg = 0.0;  // drawn initial heading error (prior - truth)
  est::LioTimings lio_timings;
  std::size_t lidar_points = 0;
  eval::EvaluationContext eval_context;
  std::vector<MethodRun> methods;
  bool failed = false;                   // the run as a whole could not produce results
  std::string failure_reason;
  StageTimes times;
};

struct RunOptions {
  bool run_estimators = true;   // false: simulate only (export, bench sim)
  bool run_lidar = true;        // false: skip LiDAR and LIO (bench sim, export without scans)
  // Called with every LiDAR scan as it is generated (export writes PCD files); may be empty.
  std::function<void(std::size_t index, const LidarScan&)> on_scan;
};

// Throws only for programming errors; a run that fails is returned with failed = true.
RunResult execute_run(const Scenario& scenario, const WorldAssets& world, std::uint64_t run_seed,
                      const RunOptions& options = {});

// The runs.jsonl record of a run (no wall-clock figures).
eval::RunRecord to_run_record(const RunResult& r, std::uint64_t run_index);

// Methods the scenario asks for, in MethodId order.
std::vector<std::string> selected_methods(const Scenario& s);

}  // namespace winta::app

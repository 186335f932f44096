#pragma once
// What every method of a run is given, whichever source produced it: the sensor streams a real
// log gives (never truth), the mounting the estimator assumes, the origin of n and the heading
// prior. app/simulate_streams.h makes them from a scenario, app/load_streams.h from log files.
#include <string>
#include <vector>

#include "core/geodesy.h"
#include "core/gnss_sample.h"
#include "core/imu_sample.h"
#include "core/mounting.h"
#include "core/odometry_sample.h"
#include "estimator/ins/initialization.h"
#include "estimator/methods/estimator_input.h"

namespace winta::app {

// Where the LiDAR odometry came from. The methods that need one are not applicable when a
// logged source gave no odometry samples (a simulated LIO that produced no output still counts:
// its methods run and fail).
enum class OdometrySource { None, Simulated, External, Pcd };

struct SensorStreams {
  Geodetic origin;                   // geodetic origin of the navigation frame n (local NED)
  std::vector<ImuSample> imu;        // time-ordered increments
  std::vector<GnssSample> gnss;      // what the estimators see (withheld epochs removed)
  std::vector<OdometrySample> lio;   // LIO outputs in its level frame l (may be empty)
  OdometrySource odometry = OdometrySource::None;
  Mounting mounting;                 // what the estimator is given (nominal, not the true one)
  est::InitialHeading heading_prior; // body yaw in n at the filter start and its sigma
  std::string heading_note;          // how the prior was obtained (replay: course, prior or truth)
};

// The methods' input (a copy of the streams).
est::EstimatorInput estimator_input(const SensorStreams& s);

}  // namespace winta::app

#pragma once
// What every method consumes (the streams a real log gives; never truth) and what it returns.
#include <optional>
#include <string>
#include <vector>

#include "core/event.h"
#include "core/geodesy.h"
#include "core/gnss_sample.h"
#include "core/imu_sample.h"
#include "core/mounting.h"
#include "core/odometry_sample.h"
#include "core/trajectory.h"
#include "estimator/ins/initialization.h"
#include "estimator/winta/winta_decisions.h"

namespace winta::est {

struct EstimatorInput {
  Geodetic origin;                   // geodetic origin of the navigation frame n (local NED)
  std::vector<ImuSample> imu;        // time-ordered increments
  std::vector<GnssSample> gnss;      // time-ordered receiver solutions (p_n_m in the same n)
  std::vector<OdometrySample> lio;   // time-ordered LIO outputs in its level frame l (may be empty)
  Mounting mounting;
  // Body yaw in n at the first usable GNSS epoch (the filter start) and its sigma; the app draws
  // truth + N(0, sigma) with sigma = estimator.initial_heading_error_deg.
  InitialHeading heading_prior;
};

struct MethodResult {
  Trajectory trajectory;        // see run_method.h for the output times of each method
  EventLog events;              // decisions and injected updates, in time order
  std::optional<WintaDecisions> winta;  // the WinTA-GIL methods: what the pipeline decided
  bool failed = false;          // diverged / NaN / missing input: trajectory holds what came before
  std::string failure_reason;
};

}  // namespace winta::est

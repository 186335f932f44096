#pragma once
// A fully parsed scenario: the options of every part, filled from a scenario document by the
// field bindings in scenario_bindings.cpp (the single list of scenario keys, their defaults,
// units and ranges; `winta validate --keys` prints it).
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/binder.h"
#include "app/scenario_document.h"
#include "core/geodesy.h"
#include "estimator/lio/lio_options.h"
#include "estimator/methods/estimator_options.h"
#include "evaluation/evaluation_context.h"
#include "evaluation/gnss_outages.h"
#include "sim/gnss/gnss_options.h"
#include "sim/imu/imu_options.h"
#include "sim/lidar/lidar_options.h"
#include "sim/timing/timing_options.h"
#include "sim/world/calibration_error.h"
#include "sim/world/route.h"
#include "sim/world/sim_model.h"
#include "sim/world/vehicle.h"
#include "sim/world/world_options.h"

namespace winta::app {

struct OriginOptions {
  double lat_deg = 30.5280;  // geodetic origin of n (NED) and of the MuJoCo world [deg]
  double lon_deg = 114.3560;
  double h_m = 25.0;         // ellipsoidal height [m]
  Geodetic geodetic() const;
};

// One randomized quantity of a Monte-Carlo batch: the value at `pointer` is drawn per run.
struct VarySpec {
  std::string key;         // as written (dotted or JSON pointer)
  std::string pointer;     // JSON pointer into the scenario
  std::string kind;        // "uniform" [lo, hi] | "normal" [mean, sigma] | "integer" [lo, hi] | "choice" [v...]
  nlohmann::json args;     // the array after the kind
};

struct MonteCarloOptions {
  int runs = 100;                 // default number of runs of `winta mc` (overridden by --runs)
  std::uint64_t master_seed = 1;  // default master seed (overridden by --seed)
  int series_runs = 8;            // runs whose full time series are kept for `winta report`
  nlohmann::json vary = nlohmann::json::object();  // {"route.cruise_speed_mps": {"uniform": [1, 2]}, ...}
  std::vector<VarySpec> parsed_vary;  // filled from `vary` on read
};

struct EstimatorSection {
  double initial_heading_error_deg = 5.0;  // sigma of the initial heading error drawn per run [deg]; 0 = exact
  std::vector<std::string> methods;        // methods to run; empty = all eight
  est::EstimatorOptions options;
  est::LioOptions lio;
};

struct EvaluationSection {
  eval::EvaluationOptions metrics;
  eval::GnssOutageOptions outages;
};

struct Scenario {
  std::string file;  // the scenario file it came from
  std::string name = "unnamed";
  std::string description;
  double duration_s = 60.0;  // simulated time after the vehicle settled [s]
  std::uint64_t seed = 1;    // seed of `winta run` when --seed is not given
  OriginOptions origin;
  sim::PhysicsOptions physics;
  sim::WorldOptions world;
  sim::VehicleOptions vehicle = sim::default_vehicle_options("robot");
  sim::RouteOptions route;
  sim::ImuOptions imu = sim::imu_preset("adis16465");
  sim::GnssOptions gnss;
  sim::LidarOptions lidar;
  sim::TimingOptions timing;                // sensor clocks (stamps the estimator sees)
  sim::CalibrationError calibration_error;  // nominal mounting given to the estimator
  EstimatorSection estimator;
  EvaluationSection evaluation;
  MonteCarloOptions monte_carlo;
};

// Binds every scenario key (read or write, see binder.h).
void bind_scenario(Binder& b, Scenario& s);

// Parses a loaded document: types, ranges, unknown keys, then cross-field rules (outages
// inside the run, route inside the world). Throws ScenarioError.
Scenario parse_scenario(const ScenarioDocument& doc, bool check_route_in_world = true);
// Load + parse in one step.
Scenario load_scenario(const std::string& path, const std::vector<SetOverride>& overrides = {});
// The fully resolved scenario (every key with its value), as written next to results.
nlohmann::json scenario_to_json(const Scenario& s);
// Reference of every key: pointer, type, default, constraint, description.
std::vector<KeyDoc> scenario_key_reference();

}  // namespace winta::app

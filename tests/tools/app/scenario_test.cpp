// Parsing scenarios into options: every class of bad value is refused with the key's JSON
// pointer; defaults round-trip; the bundled scenarios are valid.
#include "app/scenario.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "app/monte_carlo.h"
#include "app/scenario_error.h"

namespace winta::app {
namespace {
namespace fs = std::filesystem;

ScenarioDocument doc_of(const std::string& json_text) {
  ScenarioDocument d;
  d.file = "test.json";
  d.resolved = nlohmann::json::parse(json_text);
  return d;
}

// Expects parse_scenario to refuse `json_text` naming `pointer`.
void expect_refused(const std::string& json_text, const std::string& pointer, bool route_check = false) {
  try {
    parse_scenario(doc_of(json_text), route_check);
    ADD_FAILURE() << "accepted: " << json_text;
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.pointer(), pointer) << e.what();
    EXPECT_NE(std::string(e.what()).find("test.json"), std::string::npos) << e.what();
  }
}

TEST(Scenario, MinimalScenarioGetsEveryDefault) {
  const Scenario s = parse_scenario(doc_of(R"({"name":"m","duration_s":30})"), false);
  EXPECT_EQ(s.name, "m");
  EXPECT_EQ(s.vehicle.type, "robot");
  EXPECT_EQ(s.imu.preset, "adis16465");
  EXPECT_EQ(s.estimator.options.winta.window_size, est::WintaOptions{}.window_size);
}

TEST(Scenario, ResolvedJsonRoundTrips) {
  const Scenario s = parse_scenario(doc_of(R"({"name":"m","duration_s":30,"imu":{"preset":"hg4930"},
      "gnss":{"outages":[{"start_s":5,"duration_s":3}]}})"), false);
  const nlohmann::json j = scenario_to_json(s);
  ScenarioDocument d = doc_of(j.dump());
  const Scenario back = parse_scenario(d, false);
  EXPECT_EQ(scenario_to_json(back), j);
  EXPECT_EQ(j["imu"]["preset"], "hg4930");
  EXPECT_DOUBLE_EQ(j["imu"]["gyro_bias_instability_deg_h"].get<double>(), sim::imu_preset("hg4930").gyro_bias_instability_deg_h);
}

TEST(Scenario, RequiredKeysMissing) {
  expect_refused(R"({"duration_s":30})", "/name");
  expect_refused(R"({"name":"x"})", "/duration_s");
  expect_refused(R"({"name":"x","duration_s":30,"gnss":{"outages":[{"start_s":3}]}})", "/gnss/outages/0/duration_s");
}

TEST(Scenario, UnknownKeysAtAnyDepth) {
  expect_refused(R"({"name":"x","duration_s":30,"colour":1})", "/colour");
  expect_refused(R"({"name":"x","duration_s":30,"imu":{"presett":"a"}})", "/imu/presett");
  expect_refused(R"({"name":"x","duration_s":30,"estimator":{"winta":{"tau":1}}})", "/estimator/winta/tau");
  expect_refused(R"({"name":"x","duration_s":30,"gnss":{"outages":[{"start_s":1,"duration_s":1,"x":2}]}})", "/gnss/outages/0/x");
}

TEST(Scenario, WrongTypes) {
  expect_refused(R"({"name":"x","duration_s":"30"})", "/duration_s");
  expect_refused(R"({"name":"x","duration_s":30,"gnss":{"outages":{}}})", "/gnss/outages");
  expect_refused(R"({"name":"x","duration_s":30,"route":{"closed":1}})", "/route/closed");
  expect_refused(R"({"name":"x","duration_s":30,"imu":[]})", "/imu");
}

TEST(Scenario, OutOfRangeValues) {
  expect_refused(R"({"name":"x","duration_s":30,"lidar":{"range_sigma_m":-0.01}})", "/lidar/range_sigma_m");
  expect_refused(R"({"name":"x","duration_s":30,"gnss":{"fix":{"white_h_m":-1}}})", "/gnss/fix/white_h_m");
  expect_refused(R"({"name":"x","duration_s":1e300})", "/duration_s");
  expect_refused(R"({"name":"x","duration_s":30,"estimator":{"winta":{"window_size":2}}})", "/estimator/winta/window_size");
  expect_refused(R"({"name":"x","duration_s":30,"estimator":{"winta":{"window_size":3.5}}})", "/estimator/winta/window_size");
}

TEST(Scenario, UnknownNames) {
  expect_refused(R"({"name":"x","duration_s":30,"imu":{"preset":"adis9999"}})", "/imu/preset");
  expect_refused(R"({"name":"x","duration_s":30,"lidar":{"model":"hdl64"}})", "/lidar/model");
  expect_refused(R"({"name":"x","duration_s":30,"vehicle":{"type":"tank"}})", "/vehicle/type");
  expect_refused(R"({"name":"x","duration_s":30,"estimator":{"methods":["winta"]}})", "/estimator/methods/0");
}

TEST(Scenario, InconsistentValues) {
  expect_refused(R"({"name":"x","duration_s":30,"gnss":{"outages":[{"start_s":25,"duration_s":10}]}})", "/gnss/outages/0/duration_s");
  expect_refused(R"({"name":"x","duration_s":30,"gnss":{"outages":[{"start_s":40,"duration_s":1}]}})", "/gnss/outages/0/start_s");
  expect_refused(R"({"name":"x","duration_s":30,"route":{"type":"waypoints","waypoints":[]}})", "/route/waypoints");
  expect_refused(R"({"name":"x","duration_s":30,"route":{"type":"waypoints","waypoints":[[0,0],[1]]}})", "/route/waypoints/1");
}

TEST(Scenario, RouteThatLeavesTheWorldIsRefused) {
  expect_refused(R"({"name":"x","duration_s":30,"world":{"type":"open_field","field_half_size_m":50},
      "route":{"type":"waypoints","waypoints":[[0,0],[400,0]]}})", "/route", /*route_check=*/true);
}

TEST(Scenario, MonteCarloVaryIsValidatedUpFront) {
  expect_refused(R"({"name":"x","duration_s":30,"monte_carlo":{"vary":{"route.nope":{"uniform":[0,1]}}}})", "/monte_carlo/vary/route.nope");
  expect_refused(R"({"name":"x","duration_s":30,"monte_carlo":{"vary":{"route.cruise_speed_mps":{"gauss":[0,1]}}}})",
                 "/monte_carlo/vary/route.cruise_speed_mps");
  // The extremes of every range must be valid scenarios themselves.
  expect_refused(R"({"name":"x","duration_s":30,"monte_carlo":{"vary":{"lidar.range_sigma_m":{"uniform":[-1,1]}}}})",
                 "/monte_carlo/vary/lidar.range_sigma_m");
}

TEST(Scenario, MonteCarloDrawsAreReproducibleAndInRange) {
  const ScenarioDocument d = doc_of(R"({"name":"x","duration_s":30,"gnss":{"outages":[{"start_s":5,"duration_s":3}]},
      "monte_carlo":{"vary":{"gnss.outages.0.start_s":{"uniform":[5,15]},"imu.preset":{"choice":["adis16465","hg4930"]}}}})");
  const Scenario base = parse_scenario(d, false);
  const Scenario a = scenario_for_run(d, base, 123), b = scenario_for_run(d, base, 123), c = scenario_for_run(d, base, 124);
  EXPECT_EQ(scenario_to_json(a), scenario_to_json(b));
  EXPECT_NE(scenario_to_json(a), scenario_to_json(c));
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const Scenario s = scenario_for_run(d, base, seed);
    EXPECT_GE(s.gnss.outages[0].start_s, 5.0);
    EXPECT_LT(s.gnss.outages[0].start_s, 15.0);
    EXPECT_TRUE(s.imu.preset == "adis16465" || s.imu.preset == "hg4930");
  }
}

// Realism keys (issue 18): off by default, refused with their pointer, drawable per run.
TEST(Scenario, RealismKeysAreOffByDefaultAndRefusedWithTheirKey) {
  const Scenario s = parse_scenario(doc_of(R"({"name":"m","duration_s":30})"), false);
  EXPECT_FALSE(s.calibration_error.any());
  EXPECT_EQ(s.timing.lidar_offset_s, 0.0);
  EXPECT_EQ(s.timing.gnss_latency_s, 0.0);
  EXPECT_EQ(s.timing.imu_jitter_s, 0.0);
  EXPECT_EQ(s.gnss.false_fix_rate_per_hour, 0.0);
  expect_refused(R"({"name":"x","duration_s":30,"calibration_error":{"lidar_rpy_deg":[0,0,11]}})",
                 "/calibration_error/lidar_rpy_deg");
  expect_refused(R"({"name":"x","duration_s":30,"calibration_error":{"gnss_lever_arm_m":[0,1.5,0]}})",
                 "/calibration_error/gnss_lever_arm_m");
  expect_refused(R"({"name":"x","duration_s":30,"calibration_error":{"imu_rpy_deg":[0,0]}})", "/calibration_error/imu_rpy_deg");
  expect_refused(R"({"name":"x","duration_s":30,"timing":{"gnss_stamp":"receiver"}})", "/timing/gnss_stamp");
  expect_refused(R"({"name":"x","duration_s":30,"timing":{"gnss_latency_s":-0.1}})", "/timing/gnss_latency_s");
  expect_refused(R"({"name":"x","duration_s":30,"timing":{"lidar_offset_s":2}})", "/timing/lidar_offset_s");
  // the jitter bound follows the IMU rate: 1.5 ms is 0.15 of a 100 Hz period
  expect_refused(R"({"name":"x","duration_s":30,"imu":{"rate_hz":100},"timing":{"imu_jitter_s":0.0015}})",
                 "/timing/imu_jitter_s");
  expect_refused(R"({"name":"x","duration_s":30,"gnss":{"false_fix_rate_per_hour":-1}})", "/gnss/false_fix_rate_per_hour");
  expect_refused(R"({"name":"x","duration_s":30,"gnss":{"false_fix_duration_s":0}})", "/gnss/false_fix_duration_s");
}

TEST(Scenario, RealismKeysAreDrawnPerRun) {
  const ScenarioDocument d = doc_of(R"({"name":"x","duration_s":30,"calibration_error":{"lidar_rpy_deg":[0,0,0]},
      "monte_carlo":{"vary":{"calibration_error.lidar_rpy_deg.2":{"uniform":[-1,1]},"timing.gnss_latency_s":{"uniform":[0,0.2]},
      "timing.gnss_stamp":{"choice":["measurement","arrival"]},"gnss.false_fix_rate_per_hour":{"uniform":[0,5]}}}})");
  const Scenario base = parse_scenario(d, false);
  int arrival = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const Scenario s = scenario_for_run(d, base, seed);
    EXPECT_GE(s.calibration_error.lidar_rpy_deg.z(), -1.0);
    EXPECT_LT(s.calibration_error.lidar_rpy_deg.z(), 1.0);
    EXPECT_NE(s.calibration_error.lidar_rpy_deg.z(), 0.0);
    EXPECT_EQ(s.calibration_error.lidar_rpy_deg.head<2>(), Eigen::Vector2d::Zero());
    EXPECT_GE(s.timing.gnss_latency_s, 0.0);
    EXPECT_LT(s.timing.gnss_latency_s, 0.2);
    EXPECT_GT(s.gnss.false_fix_rate_per_hour, 0.0);
    arrival += s.timing.gnss_stamp == sim::GnssStampTime::Arrival;
  }
  EXPECT_GT(arrival, 5);
  EXPECT_LT(arrival, 35);
  // a range whose end is out of bounds is refused up front
  expect_refused(R"({"name":"x","duration_s":30,"monte_carlo":{"vary":{"timing.gnss_latency_s":{"uniform":[0,9]}}}})",
                 "/monte_carlo/vary/timing.gnss_latency_s");
}

// Moving objects (issue 18 part 5): none by default, each bad element refused at its key, the
// generated crowd's size drawn per run, and the compiled world not keyed on them.
TEST(Scenario, DynamicObjectsAreOffByDefaultAndRefusedWithTheirKey) {
  const Scenario s = parse_scenario(doc_of(R"({"name":"m","duration_s":30})"), false);
  EXPECT_TRUE(s.world.dynamic_objects.empty());
  EXPECT_EQ(s.world.dynamic_objects_random.count, 0);
  const Scenario car = parse_scenario(doc_of(R"({"name":"m","duration_s":30,"world":{"dynamic_objects":[
      {"kind":"box","size_m":[10,2.5,3.5],"waypoints":[[0,3],[50,3]],"speed_mps":8,"mode":"loop","label":"truck"}]}})"), false);
  ASSERT_EQ(car.world.dynamic_objects.size(), 1u);
  EXPECT_EQ(car.world.dynamic_objects[0].waypoints.size(), 2u);
  EXPECT_EQ(car.world.dynamic_objects[0].mode, "loop");
  const std::string head = R"({"name":"x","duration_s":30,"world":{"dynamic_objects":[)";
  expect_refused(head + R"({"speed_mps":1}]}})", "/world/dynamic_objects/0/waypoints");  // required
  expect_refused(head + R"({"waypoints":[]}]}})", "/world/dynamic_objects/0/waypoints");
  expect_refused(head + R"({"waypoints":[[0,0],[1]]}]}})", "/world/dynamic_objects/0/waypoints/1");
  expect_refused(head + R"({"waypoints":[[0,0]],"kind":"sphere"}]}})", "/world/dynamic_objects/0/kind");
  expect_refused(head + R"({"waypoints":[[0,0]],"mode":"bounce"}]}})", "/world/dynamic_objects/0/mode");
  expect_refused(head + R"({"waypoints":[[0,0]],"size_m":[4,0,1]}]}})", "/world/dynamic_objects/0/size_m");
  expect_refused(head + R"({"waypoints":[[0,0],[0,0]],"speed_mps":2}]}})", "/world/dynamic_objects/0/speed_mps");
  expect_refused(head + R"({"waypoints":[[0,0],[5,0]],"speed_mps":-2}]}})", "/world/dynamic_objects/0/speed_mps");
  expect_refused(head + R"({"waypoints":[[0,0]],"colour":"red"}]}})", "/world/dynamic_objects/0/colour");
  expect_refused(R"({"name":"x","duration_s":30,"world":{"dynamic_objects_random":{"count":-1}}})",
                 "/world/dynamic_objects_random/count");
  expect_refused(R"({"name":"x","duration_s":30,"world":{"dynamic_objects_random":{"vehicle_speed_min_mps":12}}})",
                 "/world/dynamic_objects_random/vehicle_speed_max_mps");
}

TEST(Scenario, DynamicCrowdIsDrawnPerRun) {
  const ScenarioDocument d = doc_of(R"({"name":"x","duration_s":30,
      "monte_carlo":{"vary":{"world.dynamic_objects_random.count":{"integer":[0,20]}}}})");
  const Scenario base = parse_scenario(d, false);
  std::set<int> counts;
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const Scenario s = scenario_for_run(d, base, seed);
    EXPECT_GE(s.world.dynamic_objects_random.count, 0);
    EXPECT_LE(s.world.dynamic_objects_random.count, 20);
    counts.insert(s.world.dynamic_objects_random.count);
  }
  EXPECT_GT(counts.size(), 5u);
  expect_refused(R"({"name":"x","duration_s":30,"monte_carlo":{"vary":{"world.dynamic_objects_random.count":{"integer":[0,2000]}}}})",
                 "/monte_carlo/vary/world.dynamic_objects_random.count");
}

// imu.vibration (issue 18 part 3): off by default, a preset plus overrides, each bad value
// refused with its pointer, one axis of an amplitude drawable per run.
TEST(Scenario, VibrationKeysAreOffByDefaultRefusedWithTheirKeyAndDrawnPerRun) {
  EXPECT_FALSE(parse_scenario(doc_of(R"({"name":"m","duration_s":30})"), false).imu.vibration.enabled());
  const Scenario car = parse_scenario(
      doc_of(R"({"name":"m","duration_s":30,"imu":{"vibration":{"preset":"car","road2_hz":44}}})"), false);
  EXPECT_TRUE(car.imu.vibration.enabled());
  EXPECT_EQ(car.imu.vibration.preset, "car");
  EXPECT_EQ(car.imu.vibration.road[1].hz, 44.0);
  EXPECT_EQ(car.imu.vibration.road[0].hz, sim::vibration_preset("car").road[0].hz);
  expect_refused(R"({"name":"x","duration_s":30,"imu":{"vibration":{"preset":"truck"}}})", "/imu/vibration/preset");
  expect_refused(R"({"name":"x","duration_s":30,"imu":{"vibration":{"road1_damping":1.5}}})",
                 "/imu/vibration/road1_damping");
  expect_refused(R"({"name":"x","duration_s":30,"imu":{"vibration":{"engine_gyro_rms_deg_s":[0,-1,0]}}})",
                 "/imu/vibration/engine_gyro_rms_deg_s");
  expect_refused(R"({"name":"x","duration_s":30,"imu":{"vibration":{"road3_accel_rms_mps2":[0,1]}}})",
                 "/imu/vibration/road3_accel_rms_mps2");
  expect_refused(R"({"name":"x","duration_s":30,"imu":{"vibration":{"scale":-1}}})", "/imu/vibration/scale");
  expect_refused(R"({"name":"x","duration_s":30,"imu":{"vibration":{"rpm":900}}})", "/imu/vibration/rpm");

  const ScenarioDocument d = doc_of(R"({"name":"x","duration_s":30,"imu":{"vibration":{"preset":"car","road1_gyro_rms_deg_s":[0.5,2,0.5]}},
      "monte_carlo":{"vary":{"imu.vibration.scale":{"uniform":[0.5,2]},"imu.vibration.road1_gyro_rms_deg_s.1":{"uniform":[1,3]},
      "imu.vibration.preset":{"choice":["car","robot"]}}}})");
  const Scenario base = parse_scenario(d, false);
  int robot = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const Scenario s = scenario_for_run(d, base, seed);
    EXPECT_GE(s.imu.vibration.scale, 0.5);
    EXPECT_LT(s.imu.vibration.scale, 2.0);
    EXPECT_GE(s.imu.vibration.road[0].gyro_rms_deg_s.y(), 1.0);
    EXPECT_LT(s.imu.vibration.road[0].gyro_rms_deg_s.y(), 3.0);
    robot += s.imu.vibration.preset == "robot";
  }
  EXPECT_GT(robot, 5);
  EXPECT_LT(robot, 35);
  expect_refused(R"({"name":"x","duration_s":30,"monte_carlo":{"vary":{"imu.vibration.road1_damping":{"uniform":[0.1,3]}}}})",
                 "/monte_carlo/vary/imu.vibration.road1_damping");
}

TEST(Scenario, EveryBundledScenarioIsValid) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(WINTA_SOURCE_DIR) / "scenarios")) {
    if (e.path().extension() != ".json" || e.path().string().find("/replay/") != std::string::npos) continue;
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(load_scenario(e.path().string()));
    ++n;
  }
  EXPECT_GE(n, 4);
}

}  // namespace
}  // namespace winta::app

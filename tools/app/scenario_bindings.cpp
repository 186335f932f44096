// The single list of scenario keys. Each bind_* names a key, the struct field it fills, its
// range and a one-line description; defaults are the struct initialisers. Keep key names
// equal to field names (they carry the unit).
#include "app/scenario.h"

#include <cmath>

#include "estimator/methods/method_id.h"

namespace winta::app {
namespace {

const Range kAny{};
const Range kNonNeg = at_least(0.0);
const Range kPos = positive();
const Range kUnit = between(0.0, 1.0);

const std::vector<std::pair<std::string, GnssStatus>> kStatusTable = {
    {"none", GnssStatus::None}, {"single", GnssStatus::Single}, {"dgps", GnssStatus::Dgps},
    {"float", GnssStatus::Float}, {"fix", GnssStatus::Fix}};

void bind_origin(Binder& b, OriginOptions& o) {
  b.field("lat_deg", o.lat_deg, between(-89.0, 89.0), "latitude of the origin [deg]");
  b.field("lon_deg", o.lon_deg, between(-180.0, 180.0), "longitude of the origin [deg]");
  b.field("h_m", o.h_m, between(-500.0, 9000.0), "ellipsoidal height of the origin [m]");
}

void bind_physics(Binder& b, sim::PhysicsOptions& o) {
  b.field("timestep_s", o.timestep_s, between(1e-4, 0.01), "MuJoCo step; truth is recorded at every step [s]");
  b.field("integrator", o.integrator, {"Euler", "implicit"}, "MuJoCo integrator (RK4 biases accelerations)");
}

void bind_geometry(Binder& b, sim::GeometryItem& g) {
  b.require("type");
  b.field("type", g.type, {"box", "cylinder", "mesh"}, "kind of static geometry");
  b.field("x_m", g.x_m, kAny, "centre east [m]");
  b.field("y_m", g.y_m, kAny, "centre north [m]");
  b.field("z_m", g.z_m, kAny, "centre height [m]");
  b.field("size_x_m", g.size_x_m, kPos, "box length / cylinder diameter [m]");
  b.field("size_y_m", g.size_y_m, kPos, "box width [m]");
  b.field("size_z_m", g.size_z_m, kPos, "height [m]");
  b.field("yaw_deg", g.yaw_deg, between(-360.0, 360.0), "rotation about up, CCW from east [deg]");
  b.field("mesh_file", g.mesh_file, {}, "STL/OBJ file (relative to the scenario file) for type mesh");
  b.field("mesh_scale", g.mesh_scale, kPos, "uniform mesh scale [-]");
  b.field("label", g.label, {}, "free text");
}

// [[x_east, y_north], ...] as a raw array (route and moving-object paths).
void bind_waypoints(Binder& b, const char* key, std::vector<Eigen::Vector2d>& points, const char* doc) {
  nlohmann::json wps = nlohmann::json::array();
  for (const auto& w : points) wps.push_back({w.x(), w.y()});
  b.raw(key, wps, doc);
  if (!b.reading()) return;
  if (!wps.is_array()) b.fail(key, "an array of [x_east, y_north] pairs", wps.dump().substr(0, 40));
  points.clear();
  for (std::size_t i = 0; i < wps.size(); ++i) {
    const auto& w = wps[i];
    if (!w.is_array() || w.size() != 2 || !w[0].is_number() || !w[1].is_number() ||
        std::fabs(w[0].get<double>()) > 1e6 || std::fabs(w[1].get<double>()) > 1e6)
      b.fail(std::string(key) + "/" + std::to_string(i), "a pair [x_east, y_north] of numbers within 1e6 m", w.dump());
    points.emplace_back(w[0].get<double>(), w[1].get<double>());
  }
}

void bind_dynamic_object(Binder& b, sim::DynamicObjectOptions& o) {
  b.require("waypoints");
  b.field("kind", o.kind, {"box", "cylinder"}, "box (car, truck) or vertical cylinder (pedestrian)");
  b.field("size_m", o.size_m, "box: length along travel, width, height; cylinder: diameter, unused, height [m]");
  bind_waypoints(b, "waypoints", o.waypoints, "path corners [[x_east, y_north], ...] [m]; one point = parked there");
  if (b.reading() && o.waypoints.empty()) b.fail("waypoints", "at least one [x_east, y_north] point", "[]");
  b.field("speed_mps", o.speed_mps, between(0.0, 60.0), "constant speed along the path, 0 = parked at start_offset_m [m/s]");
  b.field("start_offset_m", o.start_offset_m, kNonNeg, "arc length along the path at t = 0 [m]");
  b.field("mode", o.mode, {"ping_pong", "loop"}, "ping_pong: there and back along the path; loop: round the closed polygon");
  b.field("yaw_deg", o.yaw_deg, between(-360.0, 360.0), "body yaw relative to the travel direction (parked: CCW from east) [deg]");
  b.field("z_m", o.z_m, between(-1000.0, 1000.0), "height of the object's bottom [m]");
  b.field("label", o.label, {}, "free text (car, truck, pedestrian)");
  if (!b.reading()) return;
  // the refusals that name one key; the rest of DynamicObjectOptions::validate() runs on the world
  const Eigen::Vector3d& sz = o.size_m;
  if (!(sz.x() > 0.0 && sz.z() > 0.0 && (o.kind != "box" || sz.y() > 0.0) && sz.maxCoeff() <= 100.0))
    b.fail("size_m", "sizes in (0, 100] m (box: length, width, height; cylinder: diameter, unused, height)",
           "[" + std::to_string(sz.x()) + ", " + std::to_string(sz.y()) + ", " + std::to_string(sz.z()) + "]");
  bool has_length = false;
  for (const auto& w : o.waypoints) has_length |= w != o.waypoints.front();
  if (o.speed_mps > 0.0 && !has_length)
    b.fail("speed_mps", "0 for a path without two distinct waypoints (a parked object)", std::to_string(o.speed_mps));
}

void bind_dynamic_crowd(Binder& b, sim::DynamicCrowdOptions& o) {
  b.field("count", o.count, between(0, 1000), "moving objects generated per run on the streets (own random stream), 0 = none");
  b.field("pedestrian_fraction", o.pedestrian_fraction, kUnit, "probability that one is a pedestrian [-]");
  b.field("truck_fraction", o.truck_fraction, kUnit, "probability that a vehicle is a truck [-]");
  b.field("vehicle_speed_min_mps", o.vehicle_speed_min_mps, between(0.0, 60.0), "vehicle speed drawn in [min, max] [m/s]");
  b.field("vehicle_speed_max_mps", o.vehicle_speed_max_mps, between(0.0, 60.0), "vehicle speed drawn in [min, max] [m/s]");
  b.field("pedestrian_speed_min_mps", o.pedestrian_speed_min_mps, between(0.0, 10.0), "pedestrian speed drawn in [min, max] [m/s]");
  b.field("pedestrian_speed_max_mps", o.pedestrian_speed_max_mps, between(0.0, 10.0), "pedestrian speed drawn in [min, max] [m/s]");
  if (b.reading() && o.vehicle_speed_max_mps < o.vehicle_speed_min_mps)
    b.fail("vehicle_speed_max_mps", ">= vehicle_speed_min_mps (" + std::to_string(o.vehicle_speed_min_mps) + ")",
           std::to_string(o.vehicle_speed_max_mps));
  if (b.reading() && o.pedestrian_speed_max_mps < o.pedestrian_speed_min_mps)
    b.fail("pedestrian_speed_max_mps", ">= pedestrian_speed_min_mps (" + std::to_string(o.pedestrian_speed_min_mps) + ")",
           std::to_string(o.pedestrian_speed_max_mps));
}

void bind_world(Binder& b, sim::WorldOptions& o) {
  b.field("type", o.type, {"city", "street_canyon", "campus", "tunnel", "hill", "open_field", "empty"}, "procedural layout");
  b.field("seed", o.seed, "layout seed");
  b.field("blocks_x", o.blocks_x, between(1, 8), "blocks east-west (city, campus)");
  b.field("blocks_y", o.blocks_y, between(1, 8), "blocks north-south (city, campus)");
  b.field("block_size_m", o.block_size_m, between(10.0, 500.0), "side of one block [m]");
  b.field("street_width_m", o.street_width_m, between(4.0, 60.0), "street width kerb to kerb [m]");
  b.field("setback_m", o.setback_m, between(0.5, 50.0), "kerb-to-building margin [m]");
  b.field("building_height_min_m", o.building_height_min_m, between(1.0, 500.0), "lowest building [m]");
  b.field("building_height_max_m", o.building_height_max_m, between(1.0, 500.0), "tallest building [m]");
  b.field("building_fill", o.building_fill, kUnit, "probability that a lot has a building [-]");
  b.field("pole_spacing_m", o.pole_spacing_m, kNonNeg, "street-light pole spacing, 0 = none [m]");
  b.field("tree_density", o.tree_density, between(0.0, 0.05), "trees per m^2 of free lot area [1/m^2]");
  b.field("street_length_m", o.street_length_m, between(50.0, 5000.0), "canyon / tunnel road length [m]");
  b.field("canyon_height_min_m", o.canyon_height_min_m, between(1.0, 500.0), "canyon building height min [m]");
  b.field("canyon_height_max_m", o.canyon_height_max_m, between(1.0, 500.0), "canyon building height max [m]");
  b.field("tunnel_length_m", o.tunnel_length_m, between(10.0, 5000.0), "roofed section length [m]");
  b.field("tunnel_width_m", o.tunnel_width_m, between(4.0, 50.0), "tunnel inner width [m]");
  b.field("tunnel_height_m", o.tunnel_height_m, between(3.0, 30.0), "tunnel inner height [m]");
  b.field("hill_height_m", o.hill_height_m, between(0.1, 20.0), "hill: flat top above the ground [m]");
  b.field("hill_grade", o.hill_grade, between(0.005, 0.3), "hill: rise over run of both ramps [-]");
  b.field("hill_top_length_m", o.hill_top_length_m, between(0.0, 1000.0), "hill: flat top length [m]");
  b.field("field_half_size_m", o.field_half_size_m, between(20.0, 5000.0), "open field half size [m]");
  b.array("geometry", o.extra, bind_geometry, 0, "explicit static geometry added to the layout");
  b.array("dynamic_objects", o.dynamic_objects, bind_dynamic_object, 0,
          "moving objects seen by the LiDAR at each ray's own time; not in the physics (no collisions)");
  b.object("dynamic_objects_random", o.dynamic_objects_random, bind_dynamic_crowd,
           "moving objects generated per run along the streets (cars, trucks in lanes, pedestrians on pavements)");
}

void bind_vehicle(Binder& b, sim::VehicleOptions& o) {
  if (b.reading()) {
    std::string type = o.type;
    b.field("type", type, {"suv", "robot"}, "vehicle model");
    if (type != o.type) o = sim::default_vehicle_options(type);
  } else {
    b.field("type", o.type, {"suv", "robot"}, "vehicle model");
  }
  b.field("p_v_imu_m", o.p_v_imu_m, "IMU position in the vehicle frame (FRD, rear axle) [m]");
  b.field("rpy_v_imu_deg", o.rpy_v_imu_deg, "IMU mounting rotation b->v, roll pitch yaw [deg]");
  b.field("p_v_antenna_m", o.p_v_antenna_m, "GNSS antenna position in the vehicle frame [m]");
  b.field("p_v_lidar_m", o.p_v_lidar_m, "LiDAR position in the vehicle frame [m]");
  b.field("rpy_v_lidar_deg", o.rpy_v_lidar_deg, "LiDAR mounting rotation, roll pitch yaw [deg]");
}

void bind_route(Binder& b, sim::RouteOptions& o) {
  b.field("type", o.type, {"waypoints", "block_loop", "figure_eight", "street", "campus_drive", "static"}, "route kind");
  bind_waypoints(b, "waypoints", o.waypoints, "waypoints [[x_east, y_north], ...] [m] (type waypoints)");
  b.field("closed", o.closed, "join the last waypoint back to the first");
  b.field("laps", o.laps, between(1, 1000), "laps of a closed route");
  b.field("start_offset_m", o.start_offset_m, kNonNeg, "start this far along the route [m]");
  b.field("corner_radius_m", o.corner_radius_m, between(0.5, 200.0), "corner fillet radius [m]");
  b.field("sample_spacing_m", o.sample_spacing_m, between_above(0.01, 2.0), "dense polyline spacing [m]");
  b.field("static_start_s", o.static_start_s, kNonNeg, "stand still this long at the start [s]");
  b.field("cruise_speed_mps", o.cruise_speed_mps, between(0.05, 30.0), "speed on straights [m/s]");
  b.field("accel_limit_mps2", o.accel_limit_mps2, between(0.01, 10.0), "longitudinal acceleration limit [m/s^2]");
  b.field("decel_limit_mps2", o.decel_limit_mps2, between(0.01, 10.0), "braking limit [m/s^2]");
  b.field("lat_accel_limit_mps2", o.lat_accel_limit_mps2, between(0.01, 10.0), "lateral acceleration limit [m/s^2]");
  b.field("stop_at_end", o.stop_at_end, "brake to rest at the end of the route");
}

void bind_vibration(Binder& b, sim::VibrationOptions& o) {
  if (b.reading()) {
    std::string preset = o.preset;
    b.field("preset", preset, sim::vibration_preset_names(),
            "named vibration preset (off; car: fitted to the real car log drive_0708; robot); the other keys override it");
    if (preset != o.preset) o = sim::vibration_preset(preset);
  } else {
    b.field("preset", o.preset, sim::vibration_preset_names(),
            "named vibration preset (off; car: fitted to the real car log drive_0708; robot); the other keys override it");
  }
  b.field("scale", o.scale, between(0.0, 100.0), "multiplies every vibration amplitude [-]");
  b.field("engine_idle_rpm", o.engine_idle_rpm, between(0.0, 20000.0), "engine speed at standstill [rpm]");
  b.field("engine_rpm_per_mps", o.engine_rpm_per_mps, between(0.0, 1000.0), "engine speed gained per m/s [rpm/(m/s)]");
  b.field("engine_max_rpm", o.engine_max_rpm, between_above(0.0, 30000.0), "engine speed cap [rpm]");
  b.field("engine_order", o.engine_order, between_above(0.0, 50.0),
          "harmonic order: frequency = order * rpm / 60 (2 = firing of a 4-cylinder) [-]");
  b.field("engine_gyro_rms_deg_s", o.engine_gyro_rms_deg_s, "engine harmonic RMS per body axis (FRD), each in [0, 1000] [deg/s]");
  b.field("engine_accel_rms_mps2", o.engine_accel_rms_mps2, "engine harmonic RMS per body axis, each in [0, 1000] [m/s^2]");
  static const char* kFloor[][4] = {
      {"engine_floor1_hz", "engine_floor1_damping", "engine_floor1_gyro_rms_deg_s", "engine_floor1_accel_rms_mps2"},
      {"engine_floor2_hz", "engine_floor2_damping", "engine_floor2_gyro_rms_deg_s", "engine_floor2_accel_rms_mps2"}};
  for (int j = 0; j < sim::kEngineFloorModes; ++j) {
    sim::ResonanceMode& m = o.engine_floor[j];
    b.field(kFloor[j][0], m.hz, between_above(0.0, 5000.0), "engine-floor resonance centre, aliased like the road modes [Hz]");
    b.field(kFloor[j][1], m.damping, between(0.01, 0.95), "engine-floor resonance damping ratio [-]");
    b.field(kFloor[j][2], m.gyro_rms_deg_s, "engine-floor RMS per body axis, at every speed, each in [0, 1000] [deg/s]");
    b.field(kFloor[j][3], m.accel_rms_mps2, "engine-floor RMS per body axis, at every speed, each in [0, 1000] [m/s^2]");
  }
  b.field("road_ref_speed_mps", o.road_ref_speed_mps, between_above(0.0, 100.0), "speed at which the road RMS values hold [m/s]");
  b.field("road_speed_exponent", o.road_speed_exponent, between(0.0, 4.0),
          "road RMS ~ (speed / ref)^this, 0 below 0.05 m/s (0.5 = ISO 8608 waviness 2) [-]");
  static const char* kHz[] = {"road1_hz", "road2_hz", "road3_hz"};
  static const char* kDamping[] = {"road1_damping", "road2_damping", "road3_damping"};
  static const char* kGyro[] = {"road1_gyro_rms_deg_s", "road2_gyro_rms_deg_s", "road3_gyro_rms_deg_s"};
  static const char* kAccel[] = {"road1_accel_rms_mps2", "road2_accel_rms_mps2", "road3_accel_rms_mps2"};
  for (int m = 0; m < sim::kRoadModes; ++m) {
    b.field(kHz[m], o.road[m].hz, between_above(0.0, 5000.0),
            "road resonance centre; above Nyquist it aliases, as in an IMU without anti-alias filter [Hz]");
    b.field(kDamping[m], o.road[m].damping, between(0.01, 0.95), "road resonance damping ratio [-]");
    b.field(kGyro[m], o.road[m].gyro_rms_deg_s, "road resonance RMS per body axis at the ref speed, each in [0, 1000] [deg/s]");
    b.field(kAccel[m], o.road[m].accel_rms_mps2, "road resonance RMS per body axis at the ref speed, each in [0, 1000] [m/s^2]");
  }
}

void bind_imu(Binder& b, sim::ImuOptions& o) {
  if (b.reading()) {
    std::string preset = o.preset;
    b.field("preset", preset, sim::imu_preset_names(), "named sensor preset; the other keys override it");
    if (preset != o.preset) o = sim::imu_preset(preset);
  } else {
    b.field("preset", o.preset, sim::imu_preset_names(), "named sensor preset; the other keys override it");
  }
  b.field("rate_hz", o.rate_hz, between(10.0, 2000.0), "output rate [Hz]");
  b.choice("output", o.output, {{"increments", sim::ImuOutput::Increments}, {"rates", sim::ImuOutput::Rates}},
           "increments (dtheta, dv) or interval-mean rates");
  b.field("gyro_arw_deg_sqrt_h", o.gyro_arw_deg_sqrt_h, kNonNeg, "gyro angle random walk [deg/sqrt(h)]");
  b.field("gyro_turn_on_bias_deg_h", o.gyro_turn_on_bias_deg_h, kNonNeg, "gyro turn-on bias 1-sigma [deg/h]");
  b.field("gyro_bias_instability_deg_h", o.gyro_bias_instability_deg_h, kNonNeg, "gyro in-run bias stability [deg/h]");
  b.field("gyro_bias_corr_time_s", o.gyro_bias_corr_time_s, kNonNeg, "gyro bias GM correlation time, 0 = auto [s]");
  b.field("gyro_rrw_deg_h_sqrt_h", o.gyro_rrw_deg_h_sqrt_h, kNonNeg, "gyro rate random walk [deg/h/sqrt(h)]");
  b.field("gyro_scale_factor_ppm", o.gyro_scale_factor_ppm, kNonNeg, "gyro scale-factor 1-sigma [ppm]");
  b.field("gyro_misalignment_mrad", o.gyro_misalignment_mrad, kNonNeg, "gyro axis misalignment 1-sigma [mrad]");
  b.field("gyro_quantization_rad", o.gyro_quantization_rad, kNonNeg, "angle increment LSB, 0 = off [rad]");
  b.field("gyro_saturation_deg_s", o.gyro_saturation_deg_s, kPos, "gyro range [deg/s]");
  b.field("accel_vrw_mps_sqrt_h", o.accel_vrw_mps_sqrt_h, kNonNeg, "accel velocity random walk [m/s/sqrt(h)]");
  b.field("accel_turn_on_bias_mg", o.accel_turn_on_bias_mg, kNonNeg, "accel turn-on bias 1-sigma [mg]");
  b.field("accel_bias_instability_mg", o.accel_bias_instability_mg, kNonNeg, "accel in-run bias stability [mg]");
  b.field("accel_bias_corr_time_s", o.accel_bias_corr_time_s, kNonNeg, "accel bias GM correlation time, 0 = auto [s]");
  b.field("accel_rrw_mg_sqrt_h", o.accel_rrw_mg_sqrt_h, kNonNeg, "accel random walk [mg/sqrt(h)]");
  b.field("accel_scale_factor_ppm", o.accel_scale_factor_ppm, kNonNeg, "accel scale-factor 1-sigma [ppm]");
  b.field("accel_misalignment_mrad", o.accel_misalignment_mrad, kNonNeg, "accel axis misalignment 1-sigma [mrad]");
  b.field("accel_quantization_mps", o.accel_quantization_mps, kNonNeg, "velocity increment LSB, 0 = off [m/s]");
  b.field("accel_saturation_g", o.accel_saturation_g, kPos, "accel range [g]");
  b.field("noise_scale", o.noise_scale, between(0.0, 100.0), "multiplies every random error sigma [-]");
  b.object("vibration", o.vibration, bind_vibration,
           "engine harmonics + speed-scaled road resonances, point-sampled with aliasing (off by default); "
           "vary or sweep one axis as imu.vibration.road1_gyro_rms_deg_s.1 once the whole array is set");
}

void bind_outage(Binder& b, sim::GnssOutage& o) {
  b.require("start_s");
  b.require("duration_s");
  b.field("start_s", o.start_s, kNonNeg, "outage start [s]");
  b.field("duration_s", o.duration_s, kPos, "outage length [s]");
}

void bind_state_error(Binder& b, sim::GnssStateError& e) {
  b.field("white_h_m", e.white_h_m, kNonNeg, "white noise per horizontal axis [m]");
  b.field("white_v_m", e.white_v_m, kNonNeg, "white noise vertical [m]");
  b.field("gm_h_m", e.gm_h_m, kNonNeg, "Gauss-Markov sigma per horizontal axis [m]");
  b.field("gm_v_m", e.gm_v_m, kNonNeg, "Gauss-Markov sigma vertical [m]");
  b.field("gm_tau_s", e.gm_tau_s, kPos, "Gauss-Markov correlation time [s]");
  b.field("ppm", e.ppm, kNonNeg, "baseline-dependent error [ppm]");
}

void bind_requirement(Binder& b, sim::GnssStateRequirement& r) {
  b.field("min_sats", r.min_sats, between(4, 100), "visible satellites needed [-]");
  b.field("max_pdop", r.max_pdop, kPos, "PDOP at most [-]");
}

void bind_burst(Binder& b, sim::GnssMultipathBurst& m) {
  b.require("start_s");
  b.require("duration_s");
  b.field("start_s", m.start_s, kNonNeg, "burst start [s]");
  b.field("duration_s", m.duration_s, kPos, "burst length [s]");
  b.field("bias_ned_m", m.bias_ned_m, "position bias during the burst, NED [m]");
}

void bind_gnss(Binder& b, sim::GnssOptions& o) {
  b.field("rate_hz", o.rate_hz, between(0.1, 20.0), "solution rate [Hz]");
  b.array("outages", o.outages, bind_outage, 0, "scheduled outages {start_s, duration_s}");
  b.object("fix", o.fix, bind_state_error, "error process of RTK fixed solutions");
  b.object("float", o.flt, bind_state_error, "error process of RTK float solutions");
  b.object("dgps", o.dgps, bind_state_error, "error process of DGPS solutions");
  b.object("single", o.single, bind_state_error, "error process of single-point solutions");
  b.field("base_n_m", o.base_n_m, "RTK base station position in n [m] (ppm term)");
  b.field("pdop_nominal", o.pdop_nominal, kPos, "PDOP at which the sigmas hold [-]");
  b.object("req_fix", o.req_fix, bind_requirement, "environment needed to hold FIX");
  b.object("req_float", o.req_float, bind_requirement, "environment needed for FLOAT");
  b.object("req_dgps", o.req_dgps, bind_requirement, "environment needed for DGPS");
  b.object("req_single", o.req_single, bind_requirement, "environment needed for SINGLE");
  b.field("dgps_available", o.dgps_available, "the state chain climbs through DGPS");
  b.field("dwell_single_s", o.dwell_single_s, kNonNeg, "time in SINGLE before climbing [s]");
  b.field("dwell_dgps_s", o.dwell_dgps_s, kNonNeg, "time in DGPS before climbing [s]");
  b.field("dwell_float_s", o.dwell_float_s, kNonNeg, "time to fix from FLOAT [s]");
  b.field("dwell_jitter", o.dwell_jitter, between(0.0, 0.99), "relative random jitter of each dwell [-]");
  b.field("sigma_optimism", o.sigma_optimism, between(0.01, 10.0), "reported/nominal sigma during multipath [-]");
  b.field("multipath_rate_per_min", o.multipath_rate_per_min, kNonNeg, "random multipath bursts per minute [1/min]");
  b.field("multipath_occlusion_gain", o.multipath_occlusion_gain, kNonNeg, "burst rate gain with sky blockage [-]");
  b.field("multipath_duration_min_s", o.multipath_duration_min_s, kPos, "burst duration min [s]");
  b.field("multipath_duration_max_s", o.multipath_duration_max_s, kPos, "burst duration max [s]");
  b.field("multipath_bias_h_m", o.multipath_bias_h_m, kNonNeg, "burst horizontal bias [m]");
  b.field("multipath_bias_v_m", o.multipath_bias_v_m, kNonNeg, "burst vertical bias 1-sigma [m]");
  b.array("multipath_bursts", o.multipath_scheduled, bind_burst, 0, "explicit multipath bursts");
  b.field("false_fix_rate_per_hour", o.false_fix_rate_per_hour, between(0.0, 1e6),
          "RTK false fixes (wrong ambiguities, flagged FIX with cm sigma) per hour of correct FIX, 0 = off [1/h]");
  b.field("false_fix_error_m", o.false_fix_error_m, between(0.0, 100.0),
          "false fix: constant position error, random direction within 30 deg of horizontal [m]");
  b.field("false_fix_duration_s", o.false_fix_duration_s, between(1e-3, 86400.0),
          "false fix: how long it lasts (ends early when FIX is lost) [s]");
  b.field("num_satellites", o.num_satellites, between(4, 200), "satellites in the sky model [-]");
  b.field("num_orbit_planes", o.num_orbit_planes, between(1, 50), "orbital planes of the sky model [-]");
  b.field("orbit_inclination_deg", o.orbit_inclination_deg, between(0.0, 90.0), "orbit inclination [deg]");
  b.field("start_converged", o.start_converged, "the receiver holds FIX at t = 0 (it was already running)");
  b.field("elevation_mask_deg", o.elevation_mask_deg, between(0.0, 60.0), "elevation mask [deg]");
  b.field("sat_period_s", o.sat_period_s, above(3600.0), "apparent orbital period [s]");
}

void bind_lidar(Binder& b, sim::LidarOptions& o) {
  b.choice("model", o.model,
           {{"vlp16", sim::LidarModel::Vlp16}, {"hdl32", sim::LidarModel::Hdl32}, {"os1-64", sim::LidarModel::Os1_64},
            {"custom", sim::LidarModel::Custom}, {"mid70", sim::LidarModel::Mid70}, {"mid360", sim::LidarModel::Mid360}},
           "scan pattern");
  b.field("scan_rate_hz", o.scan_rate_hz, between(1.0, 50.0), "sweeps per second [Hz]");
  b.field("os1_columns", o.os1_columns, between(512, 2048), "OS1-64 columns per revolution");
  if (b.reading()) {
    nlohmann::json elev = nlohmann::json::array();
    b.raw("custom_elevations_deg", elev, "custom: beam elevations [deg]");
    if (!elev.is_array()) b.fail("custom_elevations_deg", "an array of numbers", elev.dump());
    o.custom_elevations_deg.clear();
    for (std::size_t i = 0; i < elev.size(); ++i) {
      if (!elev[i].is_number() || std::fabs(elev[i].get<double>()) > 90.0)
        b.fail("custom_elevations_deg/" + std::to_string(i), "an elevation in [-90, 90] deg", elev[i].dump());
      o.custom_elevations_deg.push_back(elev[i].get<double>());
    }
  } else {
    nlohmann::json elev = o.custom_elevations_deg;
    b.raw("custom_elevations_deg", elev, "custom: beam elevations [deg]");
  }
  b.field("custom_azimuth_step_deg", o.custom_azimuth_step_deg, between(0.01, 10.0), "custom: azimuth step [deg]");
  b.field("point_rate_hz", o.point_rate_hz, between(0.0, 5e6), "Livox point rate, 0 = model default [1/s]");
  b.field("min_range_m", o.min_range_m, kNonNeg, "blind zone [m]");
  b.field("max_range_m", o.max_range_m, kNonNeg, "max range, 0 = model default [m]");
  b.field("range_sigma_m", o.range_sigma_m, between(0.0, 1.0), "range noise 1-sigma [m]");
  b.field("dropout_probability", o.dropout_probability, between(0.0, 0.99), "random dropout probability [-]");
  b.field("grazing_cutoff_deg", o.grazing_cutoff_deg, between(1.0, 90.0), "returns above this incidence are lost [deg]");
  b.field("beam_divergence_rad", o.beam_divergence_rad, between_below(0.0, 0.1), "full beam divergence [rad]");
  b.field("pose_knot_spacing_s", o.pose_knot_spacing_s, between(0.0, 0.01), "truth interpolation knot spacing [s]");
}

void bind_timing(Binder& b, sim::TimingOptions& o) {
  b.field("lidar_offset_s", o.lidar_offset_s, between(-1.0, 1.0),
          "LiDAR clock minus IMU clock: a sweep taken at IMU time t is stamped t + this [s]");
  b.field("gnss_latency_s", o.gnss_latency_s, between(0.0, 5.0),
          "GNSS solution latency: the epoch of t reaches the estimator at t + this [s]");
  b.choice("gnss_stamp", o.gnss_stamp,
           {{"measurement", sim::GnssStampTime::Measurement}, {"arrival", sim::GnssStampTime::Arrival}},
           "GNSS stamp: measurement (right; fused at its stamp, as a filter with a state history would) or "
           "arrival (t + latency, wrong by the latency)");
  b.field("imu_jitter_s", o.imu_jitter_s, between(0.0, 0.01),
          "IMU stamp jitter 1-sigma, at most 0.1 sample period; data stay at the true times [s]");
}

void bind_calibration_error(Binder& b, sim::CalibrationError& e) {
  b.field("lidar_rpy_deg", e.lidar_rpy_deg,
          "LiDAR rotation error: nominal = true * R(rpy), about the LiDAR's FLU axes, each within 10 [deg]");
  b.field("lidar_xyz_m", e.lidar_xyz_m, "LiDAR position error: nominal = true + this, vehicle frame, each within 1 [m]");
  b.field("gnss_lever_arm_m", e.gnss_lever_arm_m,
          "antenna position error: nominal = true + this, vehicle frame, each within 1 [m]");
  b.field("imu_rpy_deg", e.imu_rpy_deg,
          "IMU-to-vehicle rotation error: nominal R_v_b = true * R(rpy), each within 10 [deg]");
}

void bind_ekf(Binder& b, est::EkfOptions& o) {
  b.field("gyro_arw_deg_sqrt_h", o.gyro_arw_deg_sqrt_h, kPos, "gyro ARW assumed by the filter [deg/sqrt(h)]");
  b.field("accel_vrw_mps_sqrt_h", o.accel_vrw_mps_sqrt_h, kPos, "accel VRW assumed [m/s/sqrt(h)]");
  b.field("gyro_bias_sigma_deg_h", o.gyro_bias_sigma_deg_h, kPos, "gyro bias GM sigma [deg/h]");
  b.field("gyro_bias_tau_s", o.gyro_bias_tau_s, kAny, "gyro bias correlation time, <= 0 random walk [s]");
  b.field("accel_bias_sigma_mg", o.accel_bias_sigma_mg, kPos, "accel bias GM sigma [mg]");
  b.field("accel_bias_tau_s", o.accel_bias_tau_s, kAny, "accel bias correlation time [s]");
  b.field("estimate_scale_factors", o.estimate_scale_factors, "21-state filter with scale factors");
  b.field("gyro_scale_sigma_ppm", o.gyro_scale_sigma_ppm, kPos, "gyro scale-factor sigma [ppm]");
  b.field("accel_scale_sigma_ppm", o.accel_scale_sigma_ppm, kPos, "accel scale-factor sigma [ppm]");
  b.field("scale_tau_s", o.scale_tau_s, kPos, "scale-factor (and misalignment) correlation time [s]");
  b.field("estimate_accel_misalignment", o.estimate_accel_misalignment,
          "6 accelerometer cross-axis misalignment states (needs estimate_scale_factors)");
  b.field("accel_misalignment_sigma_mrad", o.accel_misalignment_sigma_mrad, kPos, "accel misalignment sigma [mrad]");
  b.field("estimate_gnss_error", o.estimate_gnss_error, "3 Gauss-Markov GNSS position-error states (N, E, D)");
  b.field("gnss_error_tau_s", o.gnss_error_tau_s, kPos, "GNSS-error correlation time [s]");
  b.field("gnss_error_fraction", o.gnss_error_fraction, between(0.01, 0.99), "correlated share of the reported GNSS variance [-]");
  b.field("init_position_sigma_m", o.init_position_sigma_m, kNonNeg, "initial position sigma, 0 = GNSS sigma [m]");
  b.field("init_velocity_sigma_mps", o.init_velocity_sigma_mps, kPos, "initial velocity sigma [m/s]");
  b.field("init_roll_pitch_sigma_deg", o.init_roll_pitch_sigma_deg, kPos, "initial roll/pitch sigma [deg]");
  b.field("init_gyro_bias_sigma_deg_h", o.init_gyro_bias_sigma_deg_h, kPos, "initial gyro bias sigma [deg/h]");
  b.field("init_accel_bias_sigma_mg", o.init_accel_bias_sigma_mg, kPos, "initial accel bias sigma [mg]");
  b.field("divergence_position_sigma_m", o.divergence_position_sigma_m, kPos, "position sigma that marks divergence [m]");
}

void bind_init(Binder& b, est::InitOptions& o) {
  b.field("static_window_s", o.static_window_s, between(0.05, 10.0), "static detector window [s]");
  b.field("static_gyro_max_rad_s", o.static_gyro_max_rad_s, kPos, "max mean gyro rate when static [rad/s]");
  b.field("static_accel_std_max_mps2", o.static_accel_std_max_mps2, kPos, "max std of |f| when static [m/s^2]");
  b.field("static_accel_dev_max_mps2", o.static_accel_dev_max_mps2, kPos, "max ||f|-g| when static [m/s^2]");
  b.field("static_noise_ratio", o.static_noise_ratio, kPos, "max per-axis sample std in a static window, in IMU white-noise sigmas [-]");
  b.field("static_accel_noise_floor_mps2", o.static_accel_noise_floor_mps2, kPos, "floor of that accel std bound [m/s^2]");
  b.field("static_gyro_noise_floor_rad_s", o.static_gyro_noise_floor_rad_s, kPos, "floor of that gyro std bound [rad/s]");
  b.field("static_onset_sigma", o.static_onset_sigma, kPos, "sigmas from the static mean that start the motion (onset to the sample) [-]");
  b.field("static_gnss_sigma_factor", o.static_gnss_sigma_factor, kPos, "GNSS displacement beyond this many combined sigmas shows motion [-]");
  b.field("static_gnss_motion_floor_m", o.static_gnss_motion_floor_m, kNonNeg, "GNSS displacement always tolerated as static [m]");
  b.field("static_tilt_ambiguity_deg", o.static_tilt_ambiguity_deg, kNonNeg, "GNSS must rule out an acceleration tilting the levelling by more than this [deg]");
  b.field("min_static_s", o.min_static_s, kNonNeg, "minimum static start used for levelling [s]");
  b.field("moving_roll_pitch_sigma_deg", o.moving_roll_pitch_sigma_deg, kPos, "roll/pitch sigma of the in-motion alignment [deg]");
  b.field("unlevelled_roll_pitch_sigma_deg", o.unlevelled_roll_pitch_sigma_deg, kPos, "roll/pitch sigma without any levelling [deg]");
  b.field("moving_velocity_sigma_mps", o.moving_velocity_sigma_mps, kPos, "initial velocity sigma when starting in motion [m/s]");
  b.field("alignment_max_gap_s", o.alignment_max_gap_s, kPos, "max gap between the 3 GNSS epochs of the in-motion alignment [s]");
  b.field("heading_from_course", o.heading_from_course, "in motion, initial yaw from the GNSS course instead of the prior");
  b.field("course_min_speed_mps", o.course_min_speed_mps, kNonNeg, "... above this speed [m/s]");
  b.field("course_yaw_sigma_deg", o.course_yaw_sigma_deg, kPos, "... with this yaw sigma [deg]");
  b.field("init_gyro_bias", o.init_gyro_bias, "initialise the gyro bias from the static mean");
  b.choice("min_first_fix_status", o.min_first_fix_status, kStatusTable, "worst status for the initial position");
}

void bind_winta(Binder& b, est::WintaOptions& o) {
  b.field("window_size", o.window_size, between(3, 1000), "N: GNSS epochs per window (Eq. 1-5)");
  b.field("tau_sigma_m", o.tau_sigma_m, kPos, "tau_sigma: max mean composite sigma (Eq. 2) [m]");
  b.field("tau_eta", o.tau_eta, between_below(-1.0, 1.0), "tau_eta: min Pearson correlation (Eq. 4) [-]");
  b.field("pcc_min_std_m", o.pcc_min_std_m, kNonNeg, "displacement std floor below which the PCC is undefined [m]");
  b.field("pcc_noise_factor", o.pcc_noise_factor, kNonNeg, "noise factor of that floor [-]");
  b.field("max_speed_mismatch_rel", o.max_speed_mismatch_rel, kPos, "LIO/GNSS displacement agreement (relative) [-]");
  b.field("max_speed_mismatch_abs_m", o.max_speed_mismatch_abs_m, kPos, "... or absolute per epoch [m]");
  b.field("min_window_distance_m", o.min_window_distance_m, kNonNeg, "min GNSS path length in a window [m]");
  b.field("periodic_retrigger_s", o.periodic_retrigger_s, kNonNeg, "steady-state re-trigger period, 0 = off [s]");
  b.field("outage_gap_s", o.outage_gap_s, kPos, "GNSS gap that counts as an outage [s]");
  b.field("quality_filter", o.quality_filter, "GNSS quality filter on (off = no_quality_filter ablation)");
  b.choice("min_status", o.min_status, kStatusTable, "worst accepted solution status");
  b.field("max_epoch_sigma_m", o.max_epoch_sigma_m, kPos, "max composite sigma of one epoch (Eq. 1) [m]");
  b.field("imu_compensation", o.imu_compensation, "IMU-compensated pairs (off = no_imu_comp ablation)");
  b.field("max_match_dt_s", o.max_match_dt_s, kPos, "max GNSS-LIO time difference of a pair [s]");
  b.field("lio_velocity_sigma_mps", o.lio_velocity_sigma_mps, kNonNeg, "LIO velocity sigma inflating Sigma_k [m/s]");
  b.field("skip_degenerate_lio", o.skip_degenerate_lio, "never match degenerate LIO samples");
  b.field("w_min", o.w_min, between(1e-6, 1.0), "lower bound of the weight factors (Eq. 9) [-]");
  b.field("ceres_max_iterations", o.ceres_max_iterations, between(1, 1000), "Ceres iterations");
  b.field("reliability_max_yaw_diff_rad", o.reliability_max_yaw_diff_rad, kPos, "half-window yaw agreement [rad]");
  b.field("reliability_sigma_factor", o.reliability_sigma_factor, kPos, "... or this many predicted sigmas [-]");
  b.field("reliability_max_residual_m", o.reliability_max_residual_m, kPos, "max residual RMS Delta P [m]");
  b.field("sigma0_rad_per_m", o.sigma0_rad_per_m, kPos, "sigma_0 of Eq. 12 [rad/m]");
  b.field("sigma_psi_min_rad", o.sigma_psi_min_rad, kPos, "floor of sigma_psi [rad]");
  b.field("injection_weight", o.injection_weight, between(1e-3, 1.0), "information scale of the injected heading [-]");
}

const std::vector<std::pair<std::string, est::LioFusion>> kLioFusionTable = {
    {"velocity", est::LioFusion::Velocity}, {"pose", est::LioFusion::Pose}};

void bind_baseline(Binder& b, est::EstimatorOptions& o) {
  b.choice("lio_fusion", o.lio_fusion, kLioFusionTable,
           "how baseline and the WinTA-GIL methods fuse the LIO: velocity (body velocity, no l->n yaw needed) | "
           "pose (LIO pose through an l->n transform anchored from the filter)");
  b.field("anchor_yaw_sigma_rad", o.lio_pose.anchor_yaw_sigma_rad, kPos, "pose: anchor l->n once the filter's yaw sigma is below [rad]");
  b.field("pose_position_sigma_floor_m", o.lio_pose.position_sigma_floor_m, kPos, "pose: per-axis LIO position sigma floor [m]");
  b.field("pose_yaw_sigma_floor_rad", o.lio_pose.yaw_sigma_floor_rad, kPos, "pose: LIO yaw sigma floor [rad]");
}

void bind_winta_consistent(Binder& b, est::WintaConsistency& o) {
  b.field("discount_reused_gnss", o.discount_reused_gnss, "inject only the yaw information the EKF lacks");
  b.field("informative_sigma_ratio", o.informative_sigma_ratio, kNonNeg, "inject only if sigma <= ratio * EKF yaw sigma, 0 = off");
  b.field("geometric_sigma_floor", o.geometric_sigma_floor, "floor sigma_psi at the window-geometry yaw sigma");
}

void bind_lio(Binder& b, est::LioOptions& o) {
  b.field("init_static_duration_s", o.init_static_duration_s, kPos, "static data that completes the init [s]");
  b.field("init_moving_sigma_vel_mps", o.init_moving_sigma_vel_mps, kPos,
          "start velocity sigma when the start is not a standstill (motion seen, or refuted by the first scans) [m/s]");
  b.field("init_moving_sigma_gravity_tilt_rad", o.init_moving_sigma_gravity_tilt_rad, between(1e-6, 0.99),
          "start gravity-direction sigma when the start is not a standstill (motion seen, or refuted by the first scans) [rad]");
  b.field("min_range_m", o.min_range_m, kNonNeg, "drop closer points [m]");
  b.field("max_range_m", o.max_range_m, kPos, "drop farther points [m]");
  b.field("point_stride", o.point_stride, between(1, 100), "keep every n-th raw point");
  b.field("scan_voxel_m", o.scan_voxel_m, between(0.01, 10.0), "scan downsampling voxel [m]");
  b.field("map_voxel_m", o.map_voxel_m, between(0.05, 10.0), "map voxel [m]");
  b.field("map_max_points_per_voxel", o.map_max_points_per_voxel, between(1, 1000), "map voxel capacity");
  b.field("map_radius_m", o.map_radius_m, between(5.0, 10000.0), "local map radius [m]");
  b.field("map_min_point_spacing_m", o.map_min_point_spacing_m, kNonNeg, "minimum spacing of points in a map voxel [m]");
  b.field("map_prune_travel_m", o.map_prune_travel_m, kPos, "prune the map after this much travel [m]");
  b.field("knn", o.knn, between(3, 16), "neighbours per plane fit");
  b.field("max_neighbour_dist_m", o.max_neighbour_dist_m, kPos, "reject a plane if the k-th neighbour is farther [m]");
  b.field("plane_min_extent_m", o.plane_min_extent_m, kNonNeg, "neighbours' std along the 2nd principal axis [m]");
  b.field("residual_gate", o.residual_gate, between_below(0.0, 1.0), "FAST-LIO residual score gate [-]");
  b.field("voxel_planes", o.voxel_planes, "match points to cached per-voxel planes before kNN");
  b.field("voxel_plane_min_points", o.voxel_plane_min_points, between(3, 255), "points a map voxel needs for its own plane [-]");
  b.field("voxel_plane_threshold_m", o.voxel_plane_threshold_m, kPos, "every point of a voxel within this of its plane [m]");
  b.field("max_registration_points", o.max_registration_points, between(0, 1000000), "points per registration, 0 = all");
  b.field("degeneracy_project_eig", o.degeneracy_project_eig, kNonNeg, "pose directions with less information are left to the IMU [-]");
  b.field("plane_threshold_m", o.plane_threshold_m, kPos, "plane fit threshold [m]");
  b.field("max_iterations", o.max_iterations, between(1, 20), "iterated-update iterations");
  b.field("point_sigma_m", o.point_sigma_m, kPos, "point-to-plane residual sigma [m]");
  b.field("degeneracy_min_eig", o.degeneracy_min_eig, kNonNeg, "degeneracy threshold on the information [-]");
  b.field("gyro_noise_rad_s_rthz", o.gyro_noise_rad_s_rthz, kPos, "gyro noise density [rad/s/sqrt(Hz)]");
  b.field("accel_noise_mps2_rthz", o.accel_noise_mps2_rthz, kPos, "accel noise density [m/s^2/sqrt(Hz)]");
}

void bind_estimator(Binder& b, EstimatorSection& e) {
  b.field("initial_heading_error_deg", e.initial_heading_error_deg, between(0.0, 180.0),
          "sigma of the initial heading error drawn per run [deg]; 0 = exact");
  nlohmann::json methods = e.methods;
  b.raw("methods", methods, "methods to run (empty = all eight)");
  if (b.reading()) {
    if (!methods.is_array()) b.fail("methods", "an array of method names", methods.dump());
    e.methods.clear();
    for (std::size_t i = 0; i < methods.size(); ++i) {
      const auto& m = methods[i];
      if (!m.is_string() || !est::method_from_name(m.get<std::string>())) {
        std::string names;
        for (const auto& n : est::method_names()) names += (names.empty() ? "" : ", ") + n;
        b.fail("methods/" + std::to_string(i), "a method name (" + names + ")", m.dump());
      }
      e.methods.push_back(m.get<std::string>());
    }
  }
  est::EstimatorOptions& o = e.options;
  b.field("output_rate_hz", o.output_rate_hz, between(0.1, 1000.0), "fused output rate [Hz]");
  b.choice("min_update_status", o.min_update_status, kStatusTable, "worst GNSS status used in updates");
  b.field("sigma_scale_fix", o.sigma_scale_fix, kPos, "reported sigma multiplier, FIX [-]");
  b.field("sigma_scale_float", o.sigma_scale_float, kPos, "... FLOAT [-]");
  b.field("sigma_scale_dgps", o.sigma_scale_dgps, kPos, "... DGPS [-]");
  b.field("sigma_scale_single", o.sigma_scale_single, kPos, "... SINGLE [-]");
  b.field("gnss_sigma_floor_m", o.gnss_sigma_floor_m, kPos, "floor of the GNSS sigma used [m]");
  b.field("gnss_nis_gate", o.gnss_nis_gate, kNonNeg, "NIS gate of GNSS updates, 0 = off [-]");
  b.field("zupt_static_start", o.zupt_static_start, "zero-velocity updates during the static start");
  b.field("zupt_sigma_mps", o.zupt_sigma_mps, kPos, "ZUPT sigma [m/s]");
  b.field("nhc_sigma_mps", o.nhc_sigma_mps, kNonNeg, "non-holonomic constraint sigma (body lateral/vertical velocity), 0 = off [m/s]");
  b.field("lio_velocity_sigma_mps", o.lio_velocity_sigma_mps, kPos, "floor of the LIO velocity update sigma [m/s]");
  b.field("lio_velocity_use_covariance", o.lio_velocity_use_covariance,
          "LIO velocity update uses the LIO's velocity covariance (floored); off = the floor alone");
  b.field("lio_velocity_correlation_s", o.lio_velocity_correlation_s, between(0.0, 1e3),
          "correlation time of the LIO velocity error: its covariance x (1+rho)/(1-rho) before the floor, 0 = off [s]");
  b.field("lio_drift_yaw_rad2_per_m", o.lio_drift_yaw_rad2_per_m, kNonNeg, "lio_only: yaw drift variance per metre [rad^2/m]");
  b.field("lio_drift_pos_h_m2_per_m", o.lio_drift_pos_h_m2_per_m, kNonNeg,
          "lio_only: horizontal position drift variance per axis per metre [m^2/m]");
  b.field("lio_drift_pos_v_m2_per_m", o.lio_drift_pos_v_m2_per_m, kNonNeg, "lio_only: vertical position drift variance per metre [m^2/m]");
  b.field("lio_drift_degenerate_factor", o.lio_drift_degenerate_factor, between(1.0, 1e6),
          "lio_only: weight of a metre covered by a degenerate scan in the drift model [-]");
  b.field("lio_drift_degenerate_scale_sigma", o.lio_drift_degenerate_scale_sigma, kNonNeg,
          "lio_only: 1-sigma distortion (a constant linear map per run) of the displacement a degenerate LIO reports [-]");
  b.field("lio_update_rate_hz", o.lio_update_rate_hz, kPos, "max LIO updates per second [Hz]");
  b.field("lio_skip_degenerate", o.lio_skip_degenerate, "skip degenerate LIO samples");
  b.field("lio_skip_settling", o.lio_skip_settling,
          "skip LIO samples flagged settling (registrations not yet consistent after a start in motion)");
  b.field("lio_velocity_nis_gate", o.lio_velocity_nis_gate, kNonNeg,
          "reject a LIO body-velocity update whose NIS (3 dof) exceeds this; 0 = off [-]");
  b.field("course_min_speed_mps", o.course_min_speed_mps, kPos, "gnss_only: course used above this speed [m/s]");
  b.object("ekf", o.ekf, bind_ekf, "INS/EKF noise model and initial uncertainty");
  b.object("init", o.init, bind_init, "initialization (static detection, levelling, in-motion alignment)");
  b.object("winta", o.winta, bind_winta, "WinTA-GIL parameters (paper Eq. 1-12), all WinTA-GIL methods");
  b.object("baseline", o, bind_baseline, "LIO fusion of the Baseline family (baseline, winta_gil and variants)");
  b.object("winta_consistent", o.winta_consistent, bind_winta_consistent, "what winta_gil_consistent adds to the paper's method");
  b.object("lio", e.lio, bind_lio, "LiDAR-inertial odometry");
}

void bind_divergence(Binder& b, eval::DivergenceOptions& d) {
  b.field("heading_bound_deg", d.heading_bound_deg, kPos, "heading error beyond which a method can count as diverged [deg]");
  b.field("position_bound_m", d.position_bound_m, kPos, "position error beyond which a method can count as diverged [m]");
  b.field("sigma_factor", d.sigma_factor, kPos, "... and beyond this many of its own sigmas [-]");
  b.field("min_duration_s", d.min_duration_s, kNonNeg, "... for at least this long, after it first came within the bound [s]");
}

void bind_evaluation(Binder& b, EvaluationSection& e) {
  b.field("startup_window_s", e.metrics.startup_window_s, kPos, "startup phase after motion onset [s]");
  b.field("recovery_window_s", e.metrics.recovery_window_s, kPos, "recovery window after GNSS returns [s]");
  b.field("divergence_position_m", e.metrics.divergence_position_m, kPos, "position error that marks divergence [m]");
  b.field("per_recovery_metrics", e.metrics.per_recovery_metrics, "emit recovery_<i>_* metrics");
  b.field("acting_delay_s", e.metrics.acting_delay_s, kNonNeg,
          "the *_acting_* startup/recovery windows start this long after motion onset / GNSS return "
          "(the span before a method's first window can act; 10 = N / rate of the paper's N 10 at 1 Hz) [s]");
  b.object("divergence", e.metrics.divergence, bind_divergence, "when a method counts as diverged (lost track, overconfident)");
  b.choice("outage_min_status", e.outages.min_status, kStatusTable, "GNSS below this status counts as an outage");
  b.field("outage_min_duration_s", e.outages.min_duration_s, kNonNeg, "ignore shorter outages [s]");
}

void bind_monte_carlo(Binder& b, MonteCarloOptions& m) {
  b.field("runs", m.runs, between(1, 10000000), "default number of runs");
  b.field("master_seed", m.master_seed, "default master seed");
  b.field("series_runs", m.series_runs, between(0, 1000), "runs whose time series are kept for reports");
  b.raw("vary", m.vary, "randomized keys: {\"route.cruise_speed_mps\": {\"uniform\": [lo, hi]}, ...}");
}

}  // namespace

void bind_scenario(Binder& b, Scenario& s) {
  b.field("name", s.name, {}, "scenario name");
  b.field("description", s.description, {}, "free text");
  b.field("duration_s", s.duration_s, between(1.0, 86400.0), "simulated duration [s]");
  b.field("seed", s.seed, "run seed of `winta run` without --seed");
  b.object("origin", s.origin, bind_origin, "geodetic origin of the navigation frame");
  b.object("physics", s.physics, bind_physics, "MuJoCo physics");
  b.object("world", s.world, bind_world, "world layout");
  b.object("vehicle", s.vehicle, bind_vehicle, "vehicle and sensor mounting");
  b.object("route", s.route, bind_route, "route and speed profile");
  b.object("imu", s.imu, bind_imu, "IMU model");
  b.object("gnss", s.gnss, bind_gnss, "RTK GNSS receiver model");
  b.object("lidar", s.lidar, bind_lidar, "LiDAR model");
  b.object("timing", s.timing, bind_timing, "sensor clocks: the stamps the estimator sees (all 0 = one perfect clock)");
  b.object("calibration_error", s.calibration_error, bind_calibration_error,
           "extrinsic calibration errors of the mounting given to the estimator (all 0 = the true mounting); "
           "vary or sweep one axis as calibration_error.lidar_rpy_deg.2 once the scenario or a --set holds the whole array");
  b.object("estimator", s.estimator, bind_estimator, "estimators");
  b.object("evaluation", s.evaluation, bind_evaluation, "metrics");
  b.object("monte_carlo", s.monte_carlo, bind_monte_carlo, "Monte-Carlo randomization");
}

}  // namespace winta::app

#include "app/replay_description.h"

#include <filesystem>

#include "app/scenario_error.h"
#include "core/rotation.h"

namespace winta::app {
using nlohmann::json;

namespace {

const Range kPos = positive();
const Range kNonNeg = at_least(0.0);

void bind_source(Binder& b, ReplaySource& s) {
  b.field("format", s.format, {"rtklibexplorer", "kfgins"}, "input format: raw rtklibexplorer car/walk log or KF-GINS text files");
  b.field("imu", s.imu, {}, "IMU file (raw CSV or KF-GINS imu.txt), relative to the description");
  b.field("imu_tag", s.imu_tag, {}, "RTKLIB .tag of the raw IMU CSV (rtklibexplorer)");
  b.field("gnss", s.gnss, {}, "KF-GINS gnss.txt (kfgins)");
  b.field("gnss_pos", s.gnss_pos, {}, "RTKLIB .pos receiver solution");
  b.field("truth_nav", s.truth_nav, {}, "optional KF-GINS .nav truth (kfgins)");
  b.field("odometry_tum", s.odometry_tum, {}, "optional external LIO trajectory (TUM, FLU world and body)");
  b.field("pcd_dir", s.pcd_dir, {}, "optional directory of PCD scans for winta's LIO (one file per sweep)");
  b.field("pcd_times", s.pcd_times, {}, "optional times file of the PCD scans: <file> <t_start> [<t_end>] per line");
  b.field("pcd_t0_s", s.pcd_t0_s, {}, "replay t = 0 on the PCD clock [s]; null = file_time_of_t0_s (scans on the IMU clock)");
  b.field("file_time_of_t0_s", s.file_time_of_t0_s, {}, "kfgins: file time of replay t = 0 [s]; null = first GNSS epoch");
  b.field("gps_week", s.gps_week, between(0, 10000), "kfgins: GPS week of the files");
}

void bind_real_log(Binder& b, RealLogSection& r) {
  b.field("time_mapping", r.time_mapping, {"tag_envelope", "repository_linear"}, "IMU counter -> GPST mapping");
  b.field("imu_time_offset_s", r.imu_time_offset_s, between(-5.0, 5.0), "added to mapped IMU times [s]");
  b.field("imu_to_body_rpy_deg", r.imu_to_body_rpy_deg, "IMU -> body FRD roll, pitch, yaw [deg]");
  b.field("accel_unit_mps2", r.accel_unit_mps2, between(9.7, 9.9), "value of the accelerometer's g unit [m/s^2]");
  b.field("accel_scale_correction", r.accel_scale_correction, between(0.9, 1.1),
          "multiplier on every velocity increment (static accelerometer scale calibration) [-]");
  b.field("drop_repeated_rows", r.drop_repeated_rows, "drop stale repeated IMU rows");
  b.field("geoid_separation_m", r.geoid_separation_m, between(-120.0, 120.0), "geoid separation N: h_ell = h_MSL + N [m]");
  b.field("height_is_msl", r.height_is_msl, "the .pos height column is MSL");
  b.field("gnss_round_time_to_s", r.gnss_round_time_to_s, kNonNeg, "round GNSS stamps to this grid [s]; 0 = off");
}

void bind_mounting(Binder& b, ReplayDescription& d) {
  b.field("p_b_antenna_m", d.mounting.p_b_antenna_m, "GNSS antenna in the body frame (FRD) [m]");
  b.field("p_b_lidar_m", d.mounting.p_b_lidar_m, "LiDAR origin in the body frame (FRD) [m]");
  b.field("rpy_lidar_deg", d.lidar_rpy_deg, "LiDAR rotation on top of an upright forward mounting, LiDAR frame [deg]");
}

void bind_heading(Binder& b, ReplayHeading& h) {
  b.field("source", h.source, {"course", "prior", "truth"}, "initial yaw from the GNSS course, a given prior or the .nav truth");
  b.field("yaw_deg", h.yaw_deg, between(-360.0, 360.0), "prior body yaw [deg] (source prior)");
  b.field("sigma_deg", h.sigma_deg, between(0.0, 180.0), "1-sigma of the initial yaw [deg]");
  b.field("course_min_speed_mps", h.course_min_speed_mps, kPos, "course used above this speed [m/s]");
}

void bind_outage(Binder& b, ScheduledOutage& o) {
  b.field("start_s", o.start_s, kNonNeg, "outage start, seconds from the first GNSS epoch [s]");
  b.field("duration_s", o.duration_s, kPos, "outage length [s]");
}

void bind_evaluation(Binder& b, ReplayEvaluation& e) {
  b.field("heading_min_speed_mps", e.heading_min_speed_mps, kPos, "heading vs course compared above this speed [m/s]");
  b.field("course_window_s", e.course_window_s, kPos, "course from GNSS positions over this window [s]");
}

// The `estimator` object uses the scenario's own bindings (one list of keys): it is bound
// through bind_scenario on a wrapper document that holds only `estimator`.
void bind_estimator_section(Binder& b, EstimatorSection& e) {
  Scenario s;
  s.estimator = e;
  json wrapper = json::object();
  if (!b.reading()) {
    Binder wb(Binder::Mode::Write, wrapper, "", nullptr);
    bind_scenario(wb, s);
    json est = wrapper["estimator"];
    b.raw("estimator", est, "estimators: the same keys as a scenario's `estimator`");
    return;
  }
  json est = json::object();
  b.raw("estimator", est, "estimators");  // read mode is finished in parse_replay_description
}

}  // namespace

void bind_replay(Binder& b, ReplayDescription& d) {
  b.field("name", d.name, {}, "replay name");
  b.field("description", d.description, {}, "free text");
  b.object("source", d.source, bind_source, "input files");
  b.object("real_log", d.real_log, bind_real_log, "rtklibexplorer raw-log decoding");
  b.field("origin_lat_deg", d.origin_lat_deg, between(-90.0, 90.0), "origin of n [deg]; null = first GNSS epoch");
  b.field("origin_lon_deg", d.origin_lon_deg, between(-180.0, 180.0), "origin of n [deg]; null = first GNSS epoch");
  b.field("origin_h_m", d.origin_h_m, between(-1000.0, 10000.0), "ellipsoidal height of the origin [m]");
  b.object("mounting", d, bind_mounting, "lever arms and LiDAR rotation");
  b.object("initial_heading", d.initial_heading, bind_heading, "initial yaw of every fused method");
  b.object("gnss", d.outages, [](Binder& gb, std::vector<ScheduledOutage>& o) {
    gb.array("outages", o, bind_outage, 0, "simulated GNSS outages [{start_s, duration_s}] from the first GNSS epoch");
  }, "GNSS stream edits");
  bind_estimator_section(b, d.estimator);
  b.object("evaluation", d.evaluation, bind_evaluation, "replay metrics");
}

ReplayDescription parse_replay_description(const ScenarioDocument& doc_in) {
  ScenarioDocument doc = doc_in;
  if (!doc.resolved.is_object()) throw ScenarioError(doc.file, "", "a JSON object", doc.resolved.dump().substr(0, 40));
  ReplayDescription d;
  d.file = doc.file;
  Binder b(Binder::Mode::Read, doc.resolved, "", &doc);
  b.require("source");
  bind_replay(b, d);
  b.finish();
  {
    const Eigen::Vector3d r = d.lidar_rpy_deg * kDegToRad;
    const Eigen::Matrix3d R_b_lidar = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal() *
                                      quat_from_euler(r.x(), r.y(), r.z()).toRotationMatrix();
    d.mounting.q_b_lidar = Eigen::Quaterniond(R_b_lidar).normalized();
  }

  // Estimator: bound by the scenario bindings on a wrapper that keeps the pointers (/estimator/...).
  {
    json wrapper = json::object();
    if (doc.resolved.contains("estimator")) wrapper["estimator"] = doc.resolved["estimator"];
    Scenario s;
    Binder wb(Binder::Mode::Read, wrapper, "", &doc);
    bind_scenario(wb, s);
    wb.finish();
    d.estimator = s.estimator;
    const auto problems = d.estimator.options.validate();
    if (!problems.empty()) {
      std::string all;
      for (const auto& p : problems) all += (all.empty() ? "" : "; ") + p;
      throw ScenarioError(doc.source_of("/estimator"), "/estimator", "consistent options", all);
    }
  }

  // Paths are relative to the file that set them.
  auto resolve = [&](std::string& path, const char* key) {
    if (path.empty()) return;
    std::filesystem::path p(path);
    if (p.is_relative()) {
      const std::string src = doc.source_of(std::string("/source/") + key);
      std::filesystem::path base = std::filesystem::path(src.rfind("--set", 0) == 0 ? doc.file : src).parent_path();
      p = base / p;
    }
    path = p.lexically_normal().string();
  };
  ReplaySource& s = d.source;
  resolve(s.imu, "imu");
  resolve(s.imu_tag, "imu_tag");
  resolve(s.gnss, "gnss");
  resolve(s.gnss_pos, "gnss_pos");
  resolve(s.truth_nav, "truth_nav");
  resolve(s.odometry_tum, "odometry_tum");
  resolve(s.pcd_dir, "pcd_dir");
  resolve(s.pcd_times, "pcd_times");
  if (!s.pcd_dir.empty() && !s.odometry_tum.empty())
    throw ScenarioError(doc.source_of("/source/pcd_dir"), "/source/pcd_dir", "either pcd_dir or odometry_tum",
                        "both given");
  if (!s.pcd_times.empty() && s.pcd_dir.empty())
    throw ScenarioError(doc.source_of("/source/pcd_times"), "/source/pcd_times", "a source.pcd_dir for the times file",
                        "no pcd_dir");
  auto need = [&](const std::string& v, const char* key, const char* why) {
    if (v.empty()) throw ScenarioError(doc.source_of("/source"), std::string("/source/") + key, why, "absent");
  };
  need(s.imu, "imu", "an IMU file");
  if (s.format == "rtklibexplorer") {
    need(s.imu_tag, "imu_tag", "the IMU .tag file (format rtklibexplorer)");
    need(s.gnss_pos, "gnss_pos", "the receiver .pos (format rtklibexplorer)");
  } else if (s.gnss.empty() && s.gnss_pos.empty()) {
    need(s.gnss, "gnss", "a KF-GINS gnss.txt or a gnss_pos (format kfgins)");
  }
  if (d.initial_heading.source == "truth" && s.truth_nav.empty())
    throw ScenarioError(doc.source_of("/initial_heading/source"), "/initial_heading/source",
                        "a source.truth_nav file for initial_heading.source \"truth\"", "\"truth\"");
  const int n_origin = d.origin_lat_deg.has_value() + d.origin_lon_deg.has_value() + d.origin_h_m.has_value();
  if (n_origin != 0 && n_origin != 3)
    throw ScenarioError(doc.source_of("/origin_lat_deg"), "/origin_lat_deg", "all of origin_lat_deg, origin_lon_deg, origin_h_m or none",
                        std::to_string(n_origin) + " of 3 given");
  return d;
}

ReplayDescription load_replay_description(const std::string& path, const std::vector<SetOverride>& overrides) {
  return parse_replay_description(load_scenario_document(path, overrides));
}

json replay_to_json(const ReplayDescription& d) { return bound_json(d, bind_replay); }

}  // namespace winta::app

#include "app/load_streams.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "app/scenario_error.h"
#include "core/rotation.h"
#include "estimator/lio/lidar_inertial_odometry.h"
#include "evaluation/fix_reference_metrics.h"
#include "io/input_error.h"
#include "io/kfgins.h"
#include "io/pcd_directory.h"
#include "io/rtklib_pos.h"
#include "io/rtklibexplorer_log.h"
#include "io/tum.h"

namespace winta::app {
namespace {

constexpr double kSecondsPerWeek = 604800.0;

// What the files hold, before the outages are withheld.
struct ReplayData {
  std::vector<ImuSample> imu;
  std::vector<GnssSample> gnss;        // every epoch of the log
  std::vector<OdometrySample> lio;     // external LIO, or winta's LIO on source.pcd_dir (may be empty)
  TruthTrajectory truth;               // only with a .nav truth
  bool has_truth = false;
  Geodetic origin;                     // origin of n
  double file_time_of_t0_s = 0.0;
  nlohmann::json info = nlohmann::json::object();
};

ReplayData load_rtklibexplorer(const ReplayDescription& d) {
  io::RealLogOptions o;
  o.imu_csv_path = d.source.imu;
  o.imu_tag_path = d.source.imu_tag;
  o.gnss_pos_path = d.source.gnss_pos;
  const RealLogSection& r = d.real_log;
  o.time_mapping = r.time_mapping == "repository_linear" ? io::ImuTimeMapping::RepositoryLinear : io::ImuTimeMapping::TagEnvelope;
  o.imu_time_offset_s = r.imu_time_offset_s;
  o.imu_to_body_rpy_deg = r.imu_to_body_rpy_deg;
  o.accel_unit_mps2 = r.accel_unit_mps2;
  o.repeated_rows = r.drop_repeated_rows ? io::RepeatedRowPolicy::Drop : io::RepeatedRowPolicy::Keep;
  o.geoid_separation_m = r.height_is_msl ? r.geoid_separation_m : 0.0;
  o.gnss_round_time_to_s = r.gnss_round_time_to_s;
  if (d.origin_lat_deg)
    o.ned_origin = Geodetic{*d.origin_lat_deg * kDegToRad, *d.origin_lon_deg * kDegToRad, *d.origin_h_m};
  const auto problems = o.validate();
  if (!problems.empty()) throw ScenarioError(d.file, "/real_log", "valid log options", problems.front());
  io::RealLog log = io::read_rtklibexplorer_log(o);
  ReplayData out;
  out.imu = std::move(log.imu);
  out.gnss = std::move(log.gnss);
  out.origin = log.ned_origin;
  out.file_time_of_t0_s = log.t0_gps_s;
  out.info = {{"imu_lines", log.imu_lines},
              {"imu_rows_repeated", log.imu_rows_repeated},
              {"imu_rows_skipped_truncated", log.imu_rows_skipped_truncated},
              {"envelope_rms_latency_s", log.envelope_rms_latency_s},
              {"time_map_scale", log.time_map.scale},
              {"t0_gps_s", log.t0_gps_s}};
  return out;
}

ReplayData load_kfgins(const ReplayDescription& d) {
  const ReplaySource& s = d.source;
  ReplayData out;
  const double week_s = s.gps_week * kSecondsPerWeek;
  // GNSS first in absolute file time (t0 = 0), then origin and t0 are fixed from it.
  std::vector<GnssSample> gnss;
  if (!s.gnss.empty()) {
    gnss = io::read_kfgins_gnss(s.gnss);
  } else {
    io::RtklibPosReadOptions po;
    po.height_is_msl = d.real_log.height_is_msl;
    po.geoid_separation_m = d.real_log.geoid_separation_m;
    po.round_time_to_s = d.real_log.gnss_round_time_to_s;
    gnss = io::read_rtklib_pos(s.gnss_pos, po).gnss;
    for (auto& g : gnss) g.t_s -= week_s;  // .pos times are GPS seconds since 1980; files here use SOW
  }
  if (gnss.empty()) throw ScenarioError(d.file, "/source/gnss", "a GNSS file with at least one epoch", "none");
  out.file_time_of_t0_s = s.file_time_of_t0_s.value_or(gnss.front().t_s);
  out.origin = d.origin_lat_deg ? Geodetic{*d.origin_lat_deg * kDegToRad, *d.origin_lon_deg * kDegToRad, *d.origin_h_m}
                                : Geodetic{gnss.front().lat_rad, gnss.front().lon_rad, gnss.front().h_m};
  const LocalNedFrame frame(out.origin);
  for (auto& g : gnss) {
    g.t_s -= out.file_time_of_t0_s;
    g.p_n_m = frame.to_ned({g.lat_rad, g.lon_rad, g.h_m});
  }
  out.gnss = std::move(gnss);
  out.imu = io::read_kfgins_imu(s.imu, out.file_time_of_t0_s);
  if (!s.truth_nav.empty()) {
    out.truth = io::read_kfgins_nav_truth(s.truth_nav, frame, week_s + out.file_time_of_t0_s);
    out.has_truth = !out.truth.samples.empty();
  }
  out.info = {{"file_time_of_t0_s", out.file_time_of_t0_s}};
  return out;
}

est::InitialHeading initial_heading(const ReplayDescription& d, const ReplayData& data,
                                    const std::vector<GnssSample>& gnss, std::string& note) {
  const ReplayHeading& h = d.initial_heading;
  est::InitialHeading out;
  out.sigma_rad = h.sigma_deg * kDegToRad;
  if (h.source == "prior") {
    out.yaw_rad = wrap_pi(h.yaw_deg * kDegToRad);
    note = "given prior";
    return out;
  }
  const double t_start = gnss.empty() ? 0.0 : gnss.front().t_s;
  if (h.source == "truth") {
    out.yaw_rad = yaw_from_quat(data.truth.interpolate(t_start).q_n_b);
    out.t_s = t_start;
    note = "truth .nav yaw at the first GNSS epoch";
    return out;
  }
  // Course: the first epoch faster than course_min_speed_mps gives the course; the yaw change
  // between the filter start and that epoch is taken from the body z gyro (yaw rate for a
  // near-level body), so a car that turns while pulling away still gets its start heading.
  for (std::size_t i = 0; i < gnss.size(); ++i) {
    double course = 0, speed = 0;
    if (gnss[i].status != GnssStatus::Fix && gnss[i].status != GnssStatus::Float) continue;
    if (!eval::course_over_ground(gnss, i, d.evaluation.course_window_s, course, speed) || speed < h.course_min_speed_mps) continue;
    double dyaw = 0.0;
    for (const auto& s : data.imu)
      if (s.t_s > t_start && s.t_s <= gnss[i].t_s) dyaw += s.dtheta_b_rad.z();
    out.yaw_rad = wrap_pi(course - dyaw);
    out.t_s = t_start;
    std::ostringstream os;
    os << std::fixed << std::setprecision(2) << "GNSS course " << course * kRadToDeg << " deg at t = " << gnss[i].t_s
       << " s (" << speed << " m/s) minus gyro yaw change " << dyaw * kRadToDeg << " deg since the filter start";
    note = os.str();
    return out;
  }
  throw std::invalid_argument("initial_heading.source \"course\": the log never exceeds course_min_speed_mps");
}

ReplayData load_files(const ReplayDescription& d) {
  ReplayData data = d.source.format == "kfgins" ? load_kfgins(d) : load_rtklibexplorer(d);
  if (d.real_log.accel_scale_correction != 1.0)
    for (auto& s : data.imu) s.dvel_b_mps *= d.real_log.accel_scale_correction;
  if (!d.source.odometry_tum.empty()) {
    io::TumOdometryOptions o;
    o.t0_s = data.file_time_of_t0_s;
    // FAST-LIO style: FLU world and FLU body.
    o.R_l_file = Eigen::Vector3d(1, -1, -1).asDiagonal();
    o.R_filebody_b = Eigen::Vector3d(1, -1, -1).asDiagonal();
    data.lio = io::read_tum_odometry(d.source.odometry_tum, o);
  }
  if (data.imu.empty()) throw ScenarioError(d.file, "/source/imu", "an IMU file with samples", "none");
  if (!d.source.pcd_dir.empty()) {
    data.lio = run_lio_on_pcd(d, data.imu, d.source.pcd_t0_s.value_or(data.file_time_of_t0_s));
    data.info["lio_outputs_from_pcd"] = data.lio.size();
  }
  if (data.gnss.empty()) throw ScenarioError(d.file, "/source", "GNSS epochs", "none");
  return data;
}

}  // namespace

std::vector<OdometrySample> run_lio_on_pcd(const ReplayDescription& d, const std::vector<ImuSample>& imu,
                                           double pcd_t0_s) {
  const std::vector<io::PcdScanFile> files = io::list_pcd_scans(d.source.pcd_dir, d.source.pcd_times);
  est::LidarInertialOdometry lio(d.estimator.lio, d.mounting);
  std::vector<OdometrySample> out;
  std::size_t next_imu = 0;
  double t_prev = -std::numeric_limits<double>::infinity();
  for (const auto& f : files) {
    const LidarScan scan = io::read_pcd_scan(f, pcd_t0_s);
    if (!(scan.t_start_s > t_prev))
      throw io::InputError(f.path, 0, "expected scan start times to increase, found " + std::to_string(scan.t_start_s) +
                                          " s after " + std::to_string(t_prev) + " s");
    t_prev = scan.t_start_s;
    while (next_imu < imu.size() && imu[next_imu].t_s <= scan.t_end_s + 1e-9) lio.add_imu(imu[next_imu++]);
    if (auto o = lio.add_scan(scan)) out.push_back(*o);
  }
  return out;
}

LoadedStreams load_streams(const ReplayDescription& d) {
  ReplayData data = load_files(d);
  LoadedStreams out;
  SensorStreams& s = out.streams;
  Reference& ref = out.reference;
  ref.kind = ReferenceKind::HeldBackFixes;
  const double t_first = data.gnss.front().t_s;
  for (const auto& o : d.outages) ref.gnss_outages_s.emplace_back(t_first + o.start_s, t_first + o.start_s + o.duration_s);
  for (const auto& g : data.gnss) {
    bool inside = false;
    for (const auto& [a, b] : ref.gnss_outages_s) inside = inside || (g.t_s >= a && g.t_s < b);
    if (!inside) s.gnss.push_back(g);
    else if (g.status == GnssStatus::Fix) ref.held_back.push_back(g);
  }
  if (s.gnss.empty()) throw std::invalid_argument("gnss.outages withhold every GNSS epoch of the log");
  s.heading_prior = initial_heading(d, data, s.gnss, s.heading_note);
  s.origin = data.origin;
  s.mounting = d.mounting;
  s.odometry = !d.source.pcd_dir.empty() ? OdometrySource::Pcd
               : !d.source.odometry_tum.empty() ? OdometrySource::External : OdometrySource::None;
  s.imu = std::move(data.imu);
  s.lio = std::move(data.lio);
  ref.all_gnss = std::move(data.gnss);
  ref.truth = std::move(data.truth);
  ref.has_truth = data.has_truth;
  out.file_time_of_t0_s = data.file_time_of_t0_s;
  out.info = std::move(data.info);
  return out;
}

}  // namespace winta::app

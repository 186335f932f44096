#include "app/replay.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "app/scenario_error.h"
#include "core/rotation.h"
#include "estimator/methods/method_id.h"
#include "estimator/methods/run_method.h"
#include "io/atomic_file.h"
#include "estimator/lio/lidar_inertial_odometry.h"
#include "io/input_error.h"
#include "io/kfgins.h"
#include "io/pcd_directory.h"
#include "io/rtklib_pos.h"
#include "io/rtklibexplorer_log.h"
#include "io/tum.h"

namespace winta::app {
using nlohmann::json;

namespace {

constexpr double kSecondsPerWeek = 604800.0;

json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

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

// Horizontal course velocity from the reference positions, central difference over +-w/2.
bool course_at(const std::vector<GnssSample>& g, std::size_t i, double window_s, double& course_rad, double& speed_mps) {
  std::size_t a = i, b = i;
  while (a > 0 && g[i].t_s - g[a - 1].t_s <= window_s / 2 + 1e-6) --a;
  while (b + 1 < g.size() && g[b + 1].t_s - g[i].t_s <= window_s / 2 + 1e-6) ++b;
  if (b == a || g[b].t_s <= g[a].t_s) return false;
  const Eigen::Vector3d v = (g[b].p_n_m - g[a].p_n_m) / (g[b].t_s - g[a].t_s);
  speed_mps = v.head<2>().norm();
  course_rad = std::atan2(v.y(), v.x());
  return true;
}

// Pose of a trajectory at t (linear position, slerp attitude); false outside its span.
bool pose_at(const Trajectory& tr, double t, Eigen::Vector3d& p, Eigen::Quaterniond& q) {
  const auto& s = tr.samples;
  if (s.empty() || t < s.front().t_s - 1e-9 || t > s.back().t_s + 1e-9) return false;
  auto it = std::lower_bound(s.begin(), s.end(), t, [](const PoseSample& x, double tt) { return x.t_s < tt; });
  if (it == s.end()) it = s.end() - 1;
  if (it == s.begin() || std::abs(it->t_s - t) < 1e-9) {
    p = it->p_n_m;
    q = it->q_n_b;
    return true;
  }
  const PoseSample& b = *it;
  const PoseSample& a = *(it - 1);
  const double u = (t - a.t_s) / (b.t_s - a.t_s);
  p = a.p_n_m + u * (b.p_n_m - a.p_n_m);
  q = a.q_n_b.slerp(u, b.q_n_b);
  return true;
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
    note = "truth .nav yaw at the first GNSS epoch";
    return out;
  }
  // Course: the first epoch faster than course_min_speed_mps gives the course; the yaw change
  // between the filter start and that epoch is taken from the body z gyro (yaw rate for a
  // near-level body), so a car that turns while pulling away still gets its start heading.
  for (std::size_t i = 0; i < gnss.size(); ++i) {
    double course = 0, speed = 0;
    if (gnss[i].status != GnssStatus::Fix && gnss[i].status != GnssStatus::Float) continue;
    if (!course_at(gnss, i, d.evaluation.course_window_s, course, speed) || speed < h.course_min_speed_mps) continue;
    double dyaw = 0.0;
    for (const auto& s : data.imu)
      if (s.t_s > t_start && s.t_s <= gnss[i].t_s) dyaw += s.dtheta_b_rad.z();
    out.yaw_rad = wrap_pi(course - dyaw);
    std::ostringstream os;
    os << std::fixed << std::setprecision(2) << "GNSS course " << course * kRadToDeg << " deg at t = " << gnss[i].t_s
       << " s (" << speed << " m/s) minus gyro yaw change " << dyaw * kRadToDeg << " deg since the filter start";
    note = os.str();
    return out;
  }
  throw std::invalid_argument("initial_heading.source \"course\": the log never exceeds course_min_speed_mps");
}

bool needs_lio(const std::string& name) { return name != "gnss_only" && name != "gnss_ins"; }

json method_metrics(const ReplayDescription& d, const ReplayResult& r, const est::MethodResult& res, const Mounting& m) {
  json mm = json::object();
  const Trajectory& tr = res.trajectory;
  auto antenna = [&](double t, Eigen::Vector3d& out) {
    Eigen::Vector3d p;
    Eigen::Quaterniond q;
    if (!pose_at(tr, t, p, q)) return false;
    out = p + q * m.p_b_antenna_m;
    return true;
  };
  // Held-back drift, overall and per window.
  double max3 = 0, sum3 = 0, maxh = 0, sumh = 0;
  int n = 0, missing = 0;
  std::vector<double> per(r.outages_s.size(), 0.0);
  for (const auto& g : r.reference) {
    Eigen::Vector3d a;
    if (!antenna(g.t_s, a)) {
      ++missing;
      continue;
    }
    const Eigen::Vector3d e = a - g.p_n_m;
    const double e3 = e.norm(), eh = e.head<2>().norm();
    max3 = std::max(max3, e3);
    maxh = std::max(maxh, eh);
    sum3 += e3 * e3;
    sumh += eh * eh;
    ++n;
    for (std::size_t k = 0; k < r.outages_s.size(); ++k)
      if (g.t_s >= r.outages_s[k].first && g.t_s < r.outages_s[k].second) per[k] = std::max(per[k], e3);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  mm["outage_reference_epochs"] = n;
  mm["outage_reference_missing"] = missing;
  mm["outage_max_drift_m"] = num(n ? max3 : nan);
  mm["outage_rms_drift_m"] = num(n ? std::sqrt(sum3 / n) : nan);
  mm["outage_max_drift_horizontal_m"] = num(n ? maxh : nan);
  mm["outage_rms_drift_horizontal_m"] = num(n ? std::sqrt(sumh / n) : nan);
  for (std::size_t k = 0; k < per.size(); ++k) mm["outage_" + std::to_string(k) + "_max_drift_m"] = num(n ? per[k] : nan);

  // Residual at the epochs the estimators saw.
  double sr = 0;
  int nr = 0;
  for (const auto& g : r.gnss_used) {
    Eigen::Vector3d a;
    if (g.status != GnssStatus::Fix || !antenna(g.t_s, a)) continue;
    sr += (a - g.p_n_m).squaredNorm();
    ++nr;
  }
  mm["gnss_residual_rms_m"] = num(nr ? std::sqrt(sr / nr) : nan);

  // Heading against the course over ground (all Q=1 epochs of the log, withheld ones too).
  const bool has_att = !tr.samples.empty() && tr.samples.front().has_attitude;
  std::vector<double> diffs;
  if (has_att) {
    const auto& g = r.data.gnss;
    for (std::size_t i = 0; i < g.size(); ++i) {
      double course = 0, speed = 0;
      Eigen::Vector3d p;
      Eigen::Quaterniond q;
      if (g[i].status != GnssStatus::Fix) continue;
      if (!course_at(g, i, d.evaluation.course_window_s, course, speed) || speed < d.evaluation.heading_min_speed_mps) continue;
      if (!pose_at(tr, g[i].t_s, p, q)) continue;
      diffs.push_back(wrap_pi(yaw_from_quat(q) - course) * kRadToDeg);
    }
  }
  if (diffs.empty()) {
    mm["heading_vs_course_rms_deg"] = nullptr;
    mm["heading_vs_course_median_deg"] = nullptr;
    mm["heading_vs_course_median_abs_deg"] = nullptr;
  } else {
    double s2 = 0;
    std::vector<double> ab;
    for (double x : diffs) {
      s2 += x * x;
      ab.push_back(std::abs(x));
    }
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      const std::size_t k = v.size() / 2;
      return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
    };
    mm["heading_vs_course_rms_deg"] = num(std::sqrt(s2 / diffs.size()));
    mm["heading_vs_course_median_deg"] = num(median(diffs));
    mm["heading_vs_course_median_abs_deg"] = num(median(ab));
  }
  mm["heading_vs_course_count"] = diffs.size();

  if (r.data.has_truth) {
    double sp = 0, sy = 0;
    int nt = 0;
    for (const auto& s : tr.samples) {
      if (s.t_s < r.data.truth.t_begin() || s.t_s > r.data.truth.samples.back().t_s) continue;
      const TruthSample ts = r.data.truth.interpolate(s.t_s);
      sp += (s.p_n_m - ts.p_n_m).squaredNorm();
      const double dy = wrap_pi(yaw_from_quat(s.q_n_b) - yaw_from_quat(ts.q_n_b)) * kRadToDeg;
      sy += dy * dy;
      ++nt;
    }
    mm["truth_position_rms_m"] = num(nt ? std::sqrt(sp / nt) : nan);
    mm["truth_yaw_rms_deg"] = num(nt && has_att ? std::sqrt(sy / nt) : nan);
  }
  return mm;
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

ReplayData load_replay_data(const ReplayDescription& d) {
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
    data.lio_from_pcd = true;
    data.info["lio_outputs_from_pcd"] = data.lio.size();
  }
  if (data.gnss.empty()) throw ScenarioError(d.file, "/source", "GNSS epochs", "none");
  return data;
}

ReplayResult execute_replay(const ReplayDescription& d) { return execute_replay(d, load_replay_data(d)); }

ReplayResult execute_replay(const ReplayDescription& d, ReplayData data) {
  ReplayResult r;
  r.data = std::move(data);
  const double t_first = r.data.gnss.front().t_s;
  for (const auto& o : d.outages) r.outages_s.emplace_back(t_first + o.start_s, t_first + o.start_s + o.duration_s);
  for (const auto& g : r.data.gnss) {
    bool inside = false;
    for (const auto& [a, b] : r.outages_s) inside = inside || (g.t_s >= a && g.t_s < b);
    if (!inside) r.gnss_used.push_back(g);
    else if (g.status == GnssStatus::Fix) r.reference.push_back(g);
  }
  if (r.gnss_used.empty()) throw std::invalid_argument("gnss.outages withhold every GNSS epoch of the log");
  r.heading = initial_heading(d, r.data, r.gnss_used, r.heading_note);

  est::EstimatorInput input;
  input.origin = r.data.origin;
  input.imu = r.data.imu;
  input.gnss = r.gnss_used;
  input.lio = r.data.lio;
  input.mounting = d.mounting;
  input.heading_prior = r.heading;

  std::vector<std::string> names = est::method_names();
  if (!d.estimator.methods.empty()) {
    std::vector<std::string> sel;
    for (const auto& n : names)
      if (std::find(d.estimator.methods.begin(), d.estimator.methods.end(), n) != d.estimator.methods.end()) sel.push_back(n);
    names = sel;
  }
  for (const auto& name : names) {
    ReplayMethod m;
    m.name = name;
    if (needs_lio(name) && input.lio.empty()) {
      m.applicable = false;
      m.note = "needs LiDAR odometry; the replay has no odometry source (source.odometry_tum or source.pcd_dir)";
      m.metrics = {{"applicable", 0}, {"note", m.note}};
      r.methods.push_back(std::move(m));
      continue;
    }
    try {
      m.result = est::run_method(*est::method_from_name(name), input, d.estimator.options);
    } catch (const std::exception& e) {
      m.result.failed = true;
      m.result.failure_reason = e.what();
    }
    m.metrics = method_metrics(d, r, m.result, d.mounting);
    m.metrics["applicable"] = 1;
    m.metrics["failed"] = m.result.failed ? 1 : 0;
    if (m.result.failed) m.metrics["failure_reason"] = m.result.failure_reason;
    r.methods.push_back(std::move(m));
  }
  return r;
}

void write_replay_outputs(const std::string& dir, const ReplayDescription& d, const ReplayResult& r) {
  io::TumWriteOptions tum;
  tum.with_covariance = true;
  for (const auto& m : r.methods)
    if (m.applicable) io::write_tum(dir + "/" + m.name + ".tum", m.result.trajectory, tum);
  if (r.data.lio_from_pcd) {
    // The LIO's own trajectory: body b in its local frame l (gravity-aligned, z down, yaw 0 and
    // origin at the start pose), replay time.
    Trajectory lio;
    for (const auto& o : r.data.lio) {
      PoseSample p;
      p.t_s = o.t_s;
      p.p_n_m = o.p_l_m;
      p.q_n_b = o.q_l_b;
      p.has_attitude = true;
      lio.samples.push_back(p);
    }
    io::write_tum(dir + "/lio.tum", lio);
  }

  json metrics = json::object();
  json outages = json::array();
  for (const auto& [a, b] : r.outages_s) outages.push_back({num(a), num(b)});
  metrics["run"] = {{"replay", d.name},
                    {"imu_samples", r.data.imu.size()},
                    {"gnss_epochs", r.data.gnss.size()},
                    {"gnss_epochs_used", r.gnss_used.size()},
                    {"outage_reference_epochs", r.reference.size()},
                    {"lio_samples", r.data.lio.size()},
                    {"gnss_outages_s", outages},
                    {"initial_heading_deg", num(r.heading.yaw_rad * kRadToDeg)},
                    {"initial_heading_sigma_deg", num(r.heading.sigma_rad * kRadToDeg)},
                    {"initial_heading_note", r.heading_note},
                    {"origin_lat_deg", num(r.data.origin.lat_rad * kRadToDeg)},
                    {"origin_lon_deg", num(r.data.origin.lon_rad * kRadToDeg)},
                    {"origin_h_m", num(r.data.origin.h_m)},
                    {"file_time_of_t0_s", num(r.data.file_time_of_t0_s)},
                    {"decoding", r.data.info}};
  json methods = json::object();
  for (const auto& m : r.methods) methods[m.name] = m.metrics;
  metrics["methods"] = methods;
  io::write_file_atomic(dir + "/metrics.json", metrics.dump(2) + "\n");

  std::ostringstream ev;
  for (const auto& m : r.methods) {
    for (const auto& e : m.result.events) {
      json j = {{"t_s", e.t_s}, {"method", e.method.empty() ? m.name : e.method}, {"kind", e.kind}};
      json values = json::object();
      for (const auto& [k, v] : e.values) values[k] = num(v);
      j["values"] = values;
      if (!e.note.empty()) j["note"] = e.note;
      ev << j.dump() << "\n";
    }
  }
  io::write_file_atomic(dir + "/events.jsonl", ev.str());

  std::ostringstream gn;
  for (const auto& g : r.data.gnss) {
    bool withheld = false;
    for (const auto& [a, b] : r.outages_s) withheld = withheld || (g.t_s >= a && g.t_s < b);
    gn << json{{"t_s", g.t_s}, {"n_m", g.p_n_m.x()}, {"e_m", g.p_n_m.y()}, {"d_m", g.p_n_m.z()},
               {"sigma_ned_m", {g.sigma_ned_m.x(), g.sigma_ned_m.y(), g.sigma_ned_m.z()}},
               {"status", std::string(to_string(g.status))}, {"num_sats", g.num_sats}, {"withheld", withheld}}
              .dump()
       << "\n";
  }
  io::write_file_atomic(dir + "/gnss.jsonl", gn.str());
  io::write_file_atomic(dir + "/replay.resolved.json", replay_to_json(d).dump(2) + "\n");
}

void print_replay_table(std::ostream& os, const ReplayResult& r) {
  auto f = [](const json& v) {
    std::ostringstream s;
    if (v.is_number()) s << std::fixed << std::setprecision(3) << v.get<double>();
    else s << "-";
    return s.str();
  };
  os << std::left << std::setw(18) << "method" << std::right << std::setw(14) << "out_max_m" << std::setw(14) << "out_rms_m"
     << std::setw(14) << "hdg_rms_deg" << std::setw(14) << "hdg_med_deg" << "\n";
  for (const auto& m : r.methods) {
    os << std::left << std::setw(18) << m.name << std::right;
    if (!m.applicable) {
      os << "  not applicable (" << m.note << ")\n";
      continue;
    }
    os << std::setw(14) << f(m.metrics.value("outage_max_drift_m", json())) << std::setw(14)
       << f(m.metrics.value("outage_rms_drift_m", json())) << std::setw(14) << f(m.metrics.value("heading_vs_course_rms_deg", json()))
       << std::setw(14) << f(m.metrics.value("heading_vs_course_median_deg", json()))
       << (m.result.failed ? "  FAILED: " + m.result.failure_reason : "") << "\n";
  }
}

}  // namespace winta::app

#include "app/run_outputs.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "io/atomic_file.h"
#include "io/tum.h"

namespace winta::app {
using nlohmann::json;

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::string events_jsonl(const std::vector<MethodRun>& methods) {
  std::ostringstream ev;
  for (const auto& m : methods) {
    for (const auto& e : m.result.events) {
      json j = {{"t_s", e.t_s}, {"method", e.method.empty() ? m.name : e.method}, {"kind", e.kind}};
      json values = json::object();
      for (const auto& [k, v] : e.values) values[k] = number_or_null(v);
      j["values"] = values;
      if (!e.note.empty()) j["note"] = e.note;
      ev << j.dump() << "\n";
    }
  }
  return ev.str();
}

std::string gnss_jsonl(const std::vector<GnssSample>& epochs, const std::vector<TimeWindow>* withheld_windows) {
  std::ostringstream gn;
  for (const auto& g : epochs) {
    json j = {{"t_s", g.t_s}, {"n_m", g.p_n_m.x()}, {"e_m", g.p_n_m.y()}, {"d_m", g.p_n_m.z()},
              {"sigma_ned_m", {g.sigma_ned_m.x(), g.sigma_ned_m.y(), g.sigma_ned_m.z()}},
              {"status", std::string(to_string(g.status))}, {"num_sats", g.num_sats}};
    if (withheld_windows) {
      bool withheld = false;
      for (const auto& [a, b] : *withheld_windows) withheld = withheld || (g.t_s >= a && g.t_s < b);
      j["withheld"] = withheld;
    }
    gn << j.dump() << "\n";
  }
  return gn.str();
}

Trajectory truth_as_trajectory(const TruthTrajectory& truth, double rate_hz) {
  Trajectory t;
  t.method = "truth";
  double next = truth.empty() ? 0.0 : truth.t_begin();
  for (const auto& s : truth.samples) {
    if (s.t_s + 1e-9 < next) continue;
    PoseSample p;
    p.t_s = s.t_s;
    p.p_n_m = s.p_n_m;
    p.q_n_b = s.q_n_b;
    p.v_n_mps = s.v_n_mps;
    t.samples.push_back(p);
    next = s.t_s + 1.0 / rate_hz;
  }
  return t;
}

Trajectory lio_as_trajectory(const std::vector<OdometrySample>& lio) {
  Trajectory t;
  t.method = "lio";
  for (const auto& o : lio) {
    PoseSample p;
    p.t_s = o.t_s;
    p.p_n_m = o.p_l_m;  // the LIO's own frame l (level, yaw 0 at start), not n
    p.q_n_b = o.q_l_b;
    p.v_n_mps = o.v_l_mps;
    p.has_covariance = true;
    p.cov_attitude_rad2 = o.cov_pose.topLeftCorner<3, 3>();
    p.cov_position_m2 = o.cov_pose.bottomRightCorner<3, 3>();
    t.samples.push_back(p);
  }
  return t;
}

namespace {

// Per-scan health of the LIO: what the TUM file cannot carry.
std::string lio_health_csv(const std::vector<OdometrySample>& lio) {
  std::ostringstream os;
  // velocity in l and the diagonal of its covariance (what the fused velocity update starts from)
  os << "t_s,degeneracy_min_eig,degenerate,trace_position_cov_m2,v_x_mps,v_y_mps,v_z_mps,var_v_x_m2ps2,var_v_y_m2ps2,"
        "var_v_z_m2ps2,settling\n";
  char buf[256];
  for (const auto& o : lio) {
    std::snprintf(buf, sizeof buf, "%.6f,%.6g,%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%d\n", o.t_s, o.degeneracy_min_eig,
                  o.degenerate ? 1 : 0, o.cov_pose.bottomRightCorner<3, 3>().trace(), o.v_l_mps.x(), o.v_l_mps.y(),
                  o.v_l_mps.z(), o.cov_vel_l(0, 0), o.cov_vel_l(1, 1), o.cov_vel_l(2, 2), o.settling ? 1 : 0);
    os << buf;
  }
  return os.str();
}

json truth_metrics_json(const MethodRun& m) {
  json mm = json::object();
  for (const auto& [k, v] : m.metrics.values) mm[k] = number_or_null(v);
  mm["failed"] = m.metrics.failed ? 1 : 0;
  if (m.metrics.failed) mm["failure_reason"] = m.metrics.failure_reason;
  return mm;
}

json fix_metrics_json(const MethodRun& m) {
  const eval::FixReferenceMetrics& f = m.fix_metrics;
  json mm = json::object();
  mm["outage_reference_epochs"] = f.outage_reference_epochs;
  mm["outage_reference_missing"] = f.outage_reference_missing;
  mm["outage_max_drift_m"] = number_or_null(f.outage_max_drift_m);
  mm["outage_rms_drift_m"] = number_or_null(f.outage_rms_drift_m);
  mm["outage_max_drift_horizontal_m"] = number_or_null(f.outage_max_drift_horizontal_m);
  mm["outage_rms_drift_horizontal_m"] = number_or_null(f.outage_rms_drift_horizontal_m);
  for (std::size_t k = 0; k < f.outage_max_drift_per_window_m.size(); ++k)
    mm["outage_" + std::to_string(k) + "_max_drift_m"] = number_or_null(f.outage_max_drift_per_window_m[k]);
  mm["gnss_residual_rms_m"] = number_or_null(f.gnss_residual_rms_m);
  mm["heading_vs_course_rms_deg"] = number_or_null(f.heading_vs_course_rms_deg);
  mm["heading_vs_course_median_deg"] = number_or_null(f.heading_vs_course_median_deg);
  mm["heading_vs_course_median_abs_deg"] = number_or_null(f.heading_vs_course_median_abs_deg);
  mm["heading_vs_course_count"] = f.heading_vs_course_count;
  if (f.has_truth) {
    mm["truth_position_rms_m"] = number_or_null(f.truth_position_rms_m);
    mm["truth_yaw_rms_deg"] = number_or_null(f.truth_yaw_rms_deg);
  }
  mm["applicable"] = 1;
  mm["failed"] = m.result.failed ? 1 : 0;
  if (m.result.failed) mm["failure_reason"] = m.result.failure_reason;
  return mm;
}

void write_lio(const std::string& dir, const SensorStreams& streams) {
  if (streams.odometry == OdometrySource::Simulated && !streams.lio.empty()) {
    io::TumWriteOptions tum;
    tum.with_covariance = true;
    io::write_tum(dir + "/lio.tum", lio_as_trajectory(streams.lio), tum);
    io::write_file_atomic(dir + "/lio.csv", lio_health_csv(streams.lio));
  } else if (streams.odometry == OdometrySource::Pcd) {
    // body b in the LIO's level frame l, replay time; pose columns only
    io::write_tum(dir + "/lio.tum", lio_as_trajectory(streams.lio));
  }
}

}  // namespace

json methods_json(const Reference& reference, const std::vector<MethodRun>& methods) {
  json out = json::object();
  for (const auto& m : methods) {
    if (!m.applicable) out[m.name] = {{"applicable", 0}, {"note", m.note}};
    else out[m.name] = reference.kind == ReferenceKind::Truth ? truth_metrics_json(m) : fix_metrics_json(m);
  }
  return out;
}

void write_outputs(const std::string& dir, const RunOutputs& out) {
  io::TumWriteOptions tum;
  tum.with_covariance = true;
  for (const auto& m : out.methods)
    if (m.applicable) io::write_tum(dir + "/" + m.name + ".tum", m.result.trajectory, tum);
  const bool truth_reference = out.reference.kind == ReferenceKind::Truth;
  if (truth_reference) io::write_tum(dir + "/truth.tum", truth_as_trajectory(out.reference.truth, 50.0));
  write_lio(dir, out.streams);

  json metrics = out.header;
  metrics["methods"] = methods_json(out.reference, out.methods);
  io::write_file_atomic(dir + "/metrics.json", metrics.dump(2) + "\n");
  io::write_file_atomic(dir + "/events.jsonl", events_jsonl(out.methods));
  // a replay lists every epoch of the log, the withheld ones marked
  io::write_file_atomic(dir + "/gnss.jsonl", truth_reference ? gnss_jsonl(out.streams.gnss, nullptr)
                                                             : gnss_jsonl(out.reference.all_gnss, &out.reference.gnss_outages_s));
  io::write_file_atomic(dir + "/" + out.resolved_file, out.resolved.dump(2) + "\n");
}

}  // namespace winta::app

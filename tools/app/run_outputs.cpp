#include "app/run_outputs.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "evaluation/run_record.h"
#include "io/atomic_file.h"
#include "io/tum.h"

namespace winta::app {
using nlohmann::json;

namespace {
json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
}  // namespace

std::string events_jsonl(const RunResult& run) {
  std::ostringstream ev;
  for (const auto& m : run.methods) {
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
        "var_v_z_m2ps2\n";
  char buf[256];
  for (const auto& o : lio) {
    std::snprintf(buf, sizeof buf, "%.6f,%.6g,%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", o.t_s, o.degeneracy_min_eig,
                  o.degenerate ? 1 : 0, o.cov_pose.bottomRightCorner<3, 3>().trace(), o.v_l_mps.x(), o.v_l_mps.y(),
                  o.v_l_mps.z(), o.cov_vel_l(0, 0), o.cov_vel_l(1, 1), o.cov_vel_l(2, 2));
    os << buf;
  }
  return os.str();
}
}  // namespace

void write_resolved_scenario(const std::string& dir, const Scenario& scenario) {
  io::write_file_atomic(dir + "/scenario.resolved.json", scenario_to_json(scenario).dump(2) + "\n");
}

void write_run_outputs(const std::string& dir, const Scenario& scenario, const RunResult& run) {
  io::TumWriteOptions tum;
  tum.with_covariance = true;
  for (const auto& m : run.methods) io::write_tum(dir + "/" + m.name + ".tum", m.result.trajectory, tum);
  io::write_tum(dir + "/truth.tum", truth_as_trajectory(run.drive.truth, 50.0));
  if (!run.lio.empty()) {
    io::write_tum(dir + "/lio.tum", lio_as_trajectory(run.lio), tum);
    io::write_file_atomic(dir + "/lio.csv", lio_health_csv(run.lio));
  }

  json metrics = json::object();
  metrics["seed"] = run.seed;
  metrics["status"] = run.failed ? "failed" : "ok";
  metrics["reason"] = run.failure_reason;
  metrics["scenario"] = scenario.name;
  metrics["run"] = {{"distance_m", run.drive.distance_m},
                    {"motion_onset_s", run.drive.motion_onset_s},
                    {"cross_track_max_m", run.drive.cross_track_max_m},
                    {"gnss_epochs", run.gnss.size()},
                    {"lio_outputs", run.lio.size()},
                    {"lidar_points", run.lidar_points},
                    {"initial_heading_error_deg", number_or_null(run.heading_prior_error_deg)}};
  json outages = json::array();
  for (const auto& [a, b] : run.eval_context.gnss_outages_s) outages.push_back({number_or_null(a), number_or_null(b)});
  metrics["run"]["gnss_outages_s"] = outages;
  json methods = json::object();
  for (const auto& m : run.methods) {
    json mm = json::object();
    for (const auto& [k, v] : m.metrics.values) mm[k] = number_or_null(v);
    mm["failed"] = m.metrics.failed ? 1 : 0;
    if (m.metrics.failed) mm["failure_reason"] = m.metrics.failure_reason;
    methods[m.name] = mm;
  }
  metrics["methods"] = methods;
  io::write_file_atomic(dir + "/metrics.json", metrics.dump(2) + "\n");

  io::write_file_atomic(dir + "/events.jsonl", events_jsonl(run));

  std::ostringstream gn;
  for (const auto& g : run.gnss)
    gn << json{{"t_s", g.t_s}, {"n_m", g.p_n_m.x()}, {"e_m", g.p_n_m.y()}, {"d_m", g.p_n_m.z()},
               {"sigma_ned_m", {g.sigma_ned_m.x(), g.sigma_ned_m.y(), g.sigma_ned_m.z()}},
               {"status", std::string(to_string(g.status))}, {"num_sats", g.num_sats}}
              .dump()
       << "\n";
  io::write_file_atomic(dir + "/gnss.jsonl", gn.str());
  write_resolved_scenario(dir, scenario);
}

void print_run_table(std::ostream& os, const RunResult& run) {
  const char* cols[] = {"heading_rmse_deg", "position_rmse_m", "startup_heading_rmse_deg", "recovery_heading_rmse_deg",
                        "convergence_time_s"};
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-21s %12s %12s %12s %12s %12s  %s\n", "method", "heading[deg]", "pos[m]",
                "startup[deg]", "recov[deg]", "conv0.1[s]", "status");
  os << buf;
  for (const auto& m : run.methods) {
    os << (std::snprintf(buf, sizeof buf, "%-21s", m.name.c_str()), buf);
    for (const char* c : cols) {
      const auto it = m.metrics.values.find(c);
      if (it == m.metrics.values.end()) std::snprintf(buf, sizeof buf, " %12s", "-");
      else std::snprintf(buf, sizeof buf, " %12.4f", it->second);
      os << buf;
    }
    os << "  " << (m.metrics.failed ? "FAILED: " + m.metrics.failure_reason : "ok") << "\n";
  }
}

}  // namespace winta::app

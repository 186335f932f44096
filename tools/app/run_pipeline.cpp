#include "app/run_pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/random.h"
#include "core/rotation.h"
#include "estimator/lio/lidar_inertial_odometry.h"
#include "estimator/methods/method_id.h"
#include "estimator/methods/run_method.h"
#include "evaluation/gnss_outages.h"
#include "evaluation/heading_observations.h"
#include "evaluation/odometry_drift.h"
#include "evaluation/run_evaluation.h"
#include "sim/gnss/gnss_generator.h"
#include "sim/imu/imu_generator.h"
#include "sim/lidar/lidar_simulator.h"
#include "sim/timing/sensor_stamps.h"
#include "sim/world/calibration_error.h"

namespace winta::app {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Runs the LIO over every sweep of the run, generating each sweep on demand so that memory
// holds one scan at a time. The simulator mounts the LiDAR truly and sweeps on the IMU clock;
// the LIO gets the nominal mounting and the sweep stamped on the LiDAR clock (timing.lidar_offset_s),
// and only sweeps whose stamps lie inside the IMU log.
void run_lidar_and_lio(const Scenario& s, const WorldAssets& world, RunResult& r, const RunOptions& opt) {
  const sim::LidarSimulator lidar(*world.scene, s.lidar, r.drive.mounting);
  est::LidarInertialOdometry lio(s.estimator.lio, r.nominal_mounting);
  const double period = 1.0 / s.lidar.scan_rate_hz;
  const double offset = s.timing.lidar_offset_s;
  std::size_t next_imu = 0;
  for (std::size_t k = 0;; ++k) {
    const double t_start = static_cast<double>(k) * period;
    if (std::max(t_start, t_start + offset) + period > r.drive.truth.t_end() + 1e-9) break;
    if (t_start + offset < r.drive.truth.t_begin() - 1e-9) continue;  // stamped before the log starts
    auto t0 = Clock::now();
    const LidarScan scan = sim::offset_scan_stamps(lidar.scan(r.drive.truth, t_start, r.seed, k), offset);
    r.times.lidar_s += seconds_since(t0);
    r.lidar_points += scan.points.size();
    if (opt.on_scan) opt.on_scan(k, scan);
    t0 = Clock::now();
    while (next_imu < r.imu.size() && r.imu[next_imu].t_s <= scan.t_end_s + 1e-9) lio.add_imu(r.imu[next_imu++]);
    if (auto out = lio.add_scan(scan)) r.lio.push_back(*out);
    r.times.lio_s += seconds_since(t0);
  }
  r.lio_timings = lio.timings();
}

// Heading prior of every method: truth yaw at the first GNSS epoch + N(0, sigma). Low-cost
// IMUs cannot gyrocompass, so a real system starts from a coarse external heading; the error
// is drawn per run from its own stream. Also records the drawn error in the result.
est::InitialHeading draw_heading_prior(const Scenario& s, RunResult& r) {
  const double t0 = r.gnss.empty() ? r.drive.truth.t_begin() : r.gnss.front().t_s;
  const double yaw_true = yaw_from_quat(r.drive.truth.interpolate(t0).q_n_b);
  Rng rng(r.seed, RandomStream::InitialHeading);
  const double sigma = s.estimator.initial_heading_error_deg * kDegToRad;
  est::InitialHeading h;
  const double error_rad = sigma * rng.normal();
  h.yaw_rad = wrap_pi(yaw_true + error_rad);
  h.sigma_rad = sigma;
  r.heading_prior_error_deg = wrap_pi(error_rad) * kRadToDeg;
  return h;
}

// What WinTA-GIL decided (counts per reason, zeros included) and how good its injections were.
void add_winta_decision_metrics(const est::WintaDecisions& d, const RunResult& r, std::map<std::string, double>& v) {
  v["winta_windows"] = d.windows;
  v["winta_injections"] = d.injections;
  int rejected = 0;
  for (const auto& reason : est::winta_rejection_reasons()) {
    const auto it = d.rejections.find(reason);
    const int n = it == d.rejections.end() ? 0 : it->second;
    v["winta_rejections_" + reason] = n;
    rejected += n;
  }
  for (const auto& [reason, n] : d.rejections)  // a reason the list does not know still counts
    if (!v.count("winta_rejections_" + reason)) { v["winta_rejections_" + reason] = n; rejected += n; }
  v["winta_rejections"] = rejected;
  std::vector<eval::HeadingObservationRecord> obs;
  for (const auto& i : d.injected) obs.push_back({i.t_s, i.yaw_rad, i.sigma_rad, i.crb_sigma_rad});
  eval::add_heading_observation_metrics(obs, r.drive.truth, r.eval_context, v);
}

}  // namespace

std::vector<std::string> selected_methods(const Scenario& s) {
  if (s.estimator.methods.empty()) return est::method_names();
  std::vector<std::string> out;
  for (const auto& name : est::method_names())
    for (const auto& m : s.estimator.methods)
      if (m == name) out.push_back(name);
  return out;
}

RunResult execute_run(const Scenario& s, const WorldAssets& world, std::uint64_t run_seed, const RunOptions& opt) {
  RunResult r;
  r.seed = run_seed;
  const LocalNedFrame frame(s.origin.geodetic());
  try {
    auto t0 = Clock::now();
    r.drive = sim::drive(*world.model, s.route, s.duration_s, run_seed);
    r.times.drive_s = seconds_since(t0);

    t0 = Clock::now();
    r.imu = sim::jitter_imu_stamps(sim::generate_imu(r.drive.truth, frame, s.imu, run_seed), s.timing.imu_jitter_s,
                                   run_seed);
    r.times.imu_s = seconds_since(t0);
    r.nominal_mounting = sim::nominal_mounting(s.vehicle, s.calibration_error);

    t0 = Clock::now();
    const auto gnss = sim::generate_gnss(r.drive.truth, r.drive.mounting, frame, s.gnss,
                                         world.scene->occlusion_function(), run_seed);
    r.gnss = sim::stamp_gnss(gnss.samples, s.timing.gnss_latency_s, s.timing.gnss_stamp, r.drive.truth.t_end());
    r.times.gnss_s = seconds_since(t0);

    if (opt.run_lidar) run_lidar_and_lio(s, world, r, opt);
  } catch (const std::exception& e) {
    r.failed = true;
    r.failure_reason = std::string("simulation: ") + e.what();
    return r;
  }
  if (!opt.run_estimators) return r;

  r.heading_prior = draw_heading_prior(s, r);
  est::EstimatorInput input;
  input.origin = s.origin.geodetic();
  input.imu = r.imu;
  input.gnss = r.gnss;
  input.lio = r.lio;
  input.mounting = r.nominal_mounting;
  input.heading_prior = r.heading_prior;

  r.eval_context.motion_onset_s = r.drive.motion_onset_s < 0 ? r.drive.truth.t_end() : r.drive.motion_onset_s;
  r.eval_context.opts = s.evaluation.metrics;
  eval::GnssOutageOptions outage_opts = s.evaluation.outages;
  outage_opts.rate_hz = s.gnss.rate_hz;
  r.eval_context.gnss_outages_s = eval::derive_gnss_outages(r.gnss, outage_opts);
  eval::GnssOutageOptions any_opts = outage_opts;
  any_opts.min_status = GnssStatus::Single;
  r.eval_context.gnss_gaps_any_s = eval::derive_gnss_outages(r.gnss, any_opts);

  for (const auto& name : selected_methods(s)) {
    MethodRun m;
    m.name = name;
    auto t0 = Clock::now();
    try {
      m.result = est::run_method(*est::method_from_name(name), input, s.estimator.options);
    } catch (const std::exception& e) {
      m.result.failed = true;
      m.result.failure_reason = e.what();
    }
    r.times.methods_s += seconds_since(t0);
    t0 = Clock::now();
    m.metrics = eval::evaluate_trajectory(m.result.trajectory, r.drive.truth, r.eval_context);
    if (m.result.failed) {
      m.metrics.failed = true;
      m.metrics.failure_reason = m.result.failure_reason;
    }
    if (m.result.winta) add_winta_decision_metrics(*m.result.winta, r, m.metrics.values);
    if (name == "lio_only" && !r.lio.empty()) {
      // The odometry's own health, so that runs.jsonl says when the LIO was degenerate and how
      // far it drifted (frame tied to the truth once, at its first output; evaluation/odometry_drift.h).
      const eval::OdometryDrift d = eval::odometry_drift(r.drive.truth, r.lio);
      m.metrics.values["lio_degenerate_fraction"] = static_cast<double>(d.degenerate_samples) / std::max(1, d.samples);
      m.metrics.values["lio_final_drift_pct"] = d.final_position_error_pct;
      m.metrics.values["lio_segment_drift_pct"] = d.segment_translation_drift_pct;
      m.metrics.values["lio_max_abs_yaw_error_deg"] = d.max_abs_yaw_error_deg;
      // what the lio_only drift model is calibrated from (math.md, "lio_only drift model")
      m.metrics.values["lio_distance_m"] = d.distance_m;
      m.metrics.values["lio_final_position_error_m"] = d.final_position_error_m;
      m.metrics.values["lio_final_yaw_error_deg"] = d.final_yaw_error_deg;
      m.metrics.values["lio_segment_yaw_drift_deg_per_100m"] = d.segment_yaw_drift_deg_per_100m;
    }
    r.times.metrics_s += seconds_since(t0);
    r.methods.push_back(std::move(m));
  }
  return r;
}

eval::RunRecord to_run_record(const RunResult& r, std::uint64_t run_index) {
  std::vector<eval::NamedMethodMetrics> methods;
  methods.reserve(r.methods.size());
  for (const auto& m : r.methods) methods.push_back({m.name, m.metrics});
  return eval::run_record(run_index, r.seed, methods, r.failed ? std::optional<std::string>(r.failure_reason) : std::nullopt);
}

}  // namespace winta::app

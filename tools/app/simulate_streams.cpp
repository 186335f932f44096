#include "app/simulate_streams.h"

#include <algorithm>
#include <chrono>

#include "core/random.h"
#include "core/rotation.h"
#include "estimator/lio/lidar_inertial_odometry.h"
#include "evaluation/gnss_outages.h"
#include "sim/gnss/gnss_generator.h"
#include "sim/imu/imu_generator.h"
#include "sim/lidar/lidar_simulator.h"
#include "sim/timing/sensor_stamps.h"
#include "sim/world/calibration_error.h"
#include "sim/world/dynamic_crowd.h"

namespace winta::app {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Runs the LIO over every sweep of the run, generating each sweep on demand so that memory
// holds one scan at a time. The simulator mounts the LiDAR truly and sweeps on the IMU clock;
// the LIO gets the nominal mounting and the sweep stamped on the LiDAR clock (timing.lidar_offset_s),
// and only sweeps whose stamps lie inside the IMU log.
void run_lidar_and_lio(const Scenario& s, const WorldAssets& world, SimulatedRun& r, const SimulationOptions& opt) {
  const sim::LidarSimulator lidar(*world.scene, s.lidar, r.drive.mounting, r.dynamic_objects);
  est::LidarInertialOdometry lio(s.estimator.lio, r.streams.mounting);
  const double period = 1.0 / s.lidar.scan_rate_hz;
  const double offset = s.timing.lidar_offset_s;
  const auto& imu = r.streams.imu;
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
    while (next_imu < imu.size() && imu[next_imu].t_s <= scan.t_end_s + 1e-9) lio.add_imu(imu[next_imu++]);
    if (auto out = lio.add_scan(scan)) r.streams.lio.push_back(*out);
    r.times.lio_s += seconds_since(t0);
  }
  r.lio_timings = lio.timings();
}

// Heading prior of every method: truth yaw at the first GNSS epoch + N(0, sigma). Low-cost
// IMUs cannot gyrocompass, so a real system starts from a coarse external heading; the error
// is drawn per run from its own stream. Also records the drawn error.
void draw_heading_prior(const Scenario& s, SimulatedRun& r) {
  const auto& gnss = r.streams.gnss;
  const double t0 = gnss.empty() ? r.drive.truth.t_begin() : gnss.front().t_s;
  const double yaw_true = yaw_from_quat(r.drive.truth.interpolate(t0).q_n_b);
  Rng rng(r.seed, RandomStream::InitialHeading);
  const double sigma = s.estimator.initial_heading_error_deg * kDegToRad;
  const double error_rad = sigma * rng.normal();
  r.streams.heading_prior.yaw_rad = wrap_pi(yaw_true + error_rad);
  r.streams.heading_prior.sigma_rad = sigma;
  r.streams.heading_prior.t_s = t0;
  r.heading_prior_error_deg = wrap_pi(error_rad) * kRadToDeg;
}

}  // namespace

SimulatedRun simulate_streams(const Scenario& s, const WorldAssets& world, std::uint64_t run_seed,
                              const SimulationOptions& opt) {
  SimulatedRun r;
  r.seed = run_seed;
  r.streams.origin = s.origin.geodetic();
  r.streams.odometry = opt.run_lidar ? OdometrySource::Simulated : OdometrySource::None;
  const LocalNedFrame frame(r.streams.origin);
  try {
    auto t0 = Clock::now();
    r.drive = sim::drive(*world.model, s.route, s.duration_s, run_seed);
    r.times.drive_s = seconds_since(t0);

    t0 = Clock::now();
    r.streams.imu = sim::jitter_imu_stamps(sim::generate_imu(r.drive.truth, frame, s.imu, run_seed),
                                           s.timing.imu_jitter_s, run_seed);
    r.times.imu_s = seconds_since(t0);
    r.streams.mounting = sim::nominal_mounting(s.vehicle, s.calibration_error);
    r.dynamic_objects = sim::dynamic_objects_for_run(s.world.dynamic_objects, s.world.dynamic_objects_random,
                                                     world.model->layout(), run_seed);

    t0 = Clock::now();
    const auto gnss = sim::generate_gnss(r.drive.truth, r.drive.mounting, frame, s.gnss,
                                         world.scene->occlusion_function(), run_seed);
    r.streams.gnss = sim::stamp_gnss(gnss.samples, s.timing.gnss_latency_s, s.timing.gnss_stamp, r.drive.truth.t_end());
    r.times.gnss_s = seconds_since(t0);

    if (opt.run_lidar) run_lidar_and_lio(s, world, r, opt);
  } catch (const std::exception& e) {
    r.failed = true;
    r.failure_reason = std::string("simulation: ") + e.what();
    return r;
  }
  draw_heading_prior(s, r);
  return r;
}

Reference truth_reference(const Scenario& s, const SimulatedRun& run) {
  Reference ref;
  ref.kind = ReferenceKind::Truth;
  ref.truth = run.drive.truth;
  ref.has_truth = true;
  ref.motion_onset_s = run.drive.motion_onset_s < 0 ? run.drive.truth.t_end() : run.drive.motion_onset_s;
  eval::GnssOutageOptions outage_opts = s.evaluation.outages;
  outage_opts.rate_hz = s.gnss.rate_hz;
  ref.gnss_outages_s = eval::derive_gnss_outages(run.streams.gnss, outage_opts);
  eval::GnssOutageOptions any_opts = outage_opts;
  any_opts.min_status = GnssStatus::Single;
  ref.gnss_gaps_any_s = eval::derive_gnss_outages(run.streams.gnss, any_opts);
  return ref;
}

}  // namespace winta::app

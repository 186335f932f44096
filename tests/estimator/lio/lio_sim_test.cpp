// LIO on the simulator's streams (MuJoCo drive -> truth, IMU generator, Embree LiDAR) in a city
// world: short routes with mid360 and vlp16, drift against the truth. The LIO sees only the
// scans, the IMU and the mounting; the truth is used here only to score it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <stdexcept>
#include <string>

#include "core/geodesy.h"
#include "core/rotation.h"
#include "estimator/lio/lidar_inertial_odometry.h"
#include "sim/imu/imu_generator.h"
#include "sim/lidar/embree_scene.h"
#include "sim/lidar/lidar_simulator.h"
#include "sim/world/drive.h"
#include "sim/world/sim_model.h"
#include "sim/world/vehicle.h"

namespace winta::est {
namespace {

struct SimRunResult {
  double distance_m = 0, pos_err_m = 0, max_pos_err_m = 0, yaw_err_deg = 0, ms_per_scan = 0, pts_per_scan = 0;
  int scans = 0, degenerate = 0;
  bool finite = true;
};

const char* route_for(const std::string& world) {
  if (world == "open_field") return "figure_eight";
  if (world == "street_canyon") return "street";
  if (world == "campus") return "campus_drive";
  return "block_loop";
}

SimRunResult run(const std::string& world_type, sim::LidarModel model, double duration_s, int laps = 1,
                 double street_length_m = 0.0) {
  sim::WorldOptions w;
  w.type = world_type;
  if (street_length_m > 0.0) w.street_length_m = street_length_m;
  const sim::SimModel sm(w, sim::default_vehicle_options("suv"));
  sim::RouteOptions r;
  r.type = route_for(world_type);
  if (r.type == "block_loop") r.laps = laps;
  r.static_start_s = 2.0;
  r.cruise_speed_mps = 8.0;
  const sim::DriveResult drive = sim::drive(sm, r, duration_s, 1);
  const LocalNedFrame frame(Geodetic{30.5 * kDegToRad, 114.3 * kDegToRad, 20.0});
  const auto imu = sim::generate_imu(drive.truth, frame, sim::imu_preset("adis16465"), 1);
  const sim::EmbreeScene scene(sm.model(), sm.vehicle_root_body());
  sim::LidarOptions lo;
  lo.model = model;
  const sim::LidarSimulator lidar(scene, lo, drive.mounting);

  LidarInertialOdometry lio(LioOptions{}, drive.mounting);
  SimRunResult res;
  std::size_t k = 0;
  OdometrySample last;
  double t_init = -1;
  double cpu_s = 0;  // process CPU time of add_scan: robust to a loaded machine, unlike steady_clock
  for (int s = 0; (s + 1) * 0.1 <= duration_s - 0.05; ++s) {
    const LidarScan scan = lidar.scan(drive.truth, s * 0.1, 1, static_cast<std::uint64_t>(s));
    while (k < imu.size() && imu[k].t_s <= scan.t_end_s + 1e-9) lio.add_imu(imu[k++]);
    const std::clock_t c0 = std::clock();
    const auto o = lio.add_scan(scan);
    cpu_s += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    if (!o) continue;
    if (t_init < 0) t_init = o->t_s;
    {
      const TruthSample a = drive.truth.interpolate(t_init), b = drive.truth.interpolate(o->t_s);
      const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw_from_quat(a.q_n_b), Eigen::Vector3d::UnitZ()).toRotationMatrix();
      res.max_pos_err_m = std::max(res.max_pos_err_m, (a.p_n_m + R * o->p_l_m - b.p_n_m).norm());
    }
    res.finite = res.finite && o->p_l_m.allFinite() && o->cov_pose.allFinite();
    res.degenerate += o->degenerate;
    ++res.scans;
    last = *o;
  }
  // l is level with yaw 0 at the start pose: n = p0 + Rz(yaw0) l.
  const TruthSample t0 = drive.truth.interpolate(t_init);
  const TruthSample t1 = drive.truth.interpolate(last.t_s);
  const double yaw0 = yaw_from_quat(t0.q_n_b);
  const Eigen::Matrix3d R_n_l = Eigen::AngleAxisd(yaw0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d p_n_est = t0.p_n_m + R_n_l * last.p_l_m;
  res.pos_err_m = (p_n_est - t1.p_n_m).norm();
  res.yaw_err_deg = wrap_pi(yaw0 + yaw_from_quat(last.q_l_b) - yaw_from_quat(t1.q_n_b)) * kRadToDeg;
  double dist = 0;
  for (std::size_t i = 1; i < drive.truth.samples.size(); ++i) {
    if (drive.truth.samples[i].t_s < t_init || drive.truth.samples[i].t_s > last.t_s) continue;
    dist += (drive.truth.samples[i].p_n_m - drive.truth.samples[i - 1].p_n_m).norm();
  }
  res.distance_m = dist;
  res.ms_per_scan = lio.timings().ms_per_scan();
  res.pts_per_scan = static_cast<double>(lio.timings().raw_points) / std::max<std::uint64_t>(1, lio.timings().scans);
  const LioTimings& T = lio.timings();
  std::printf("[lio sim %s %s] %.1f m in %.0f s: final pos err %.3f m (%.3f %%), max %.3f m, yaw err %.3f deg, degenerate %d/%d, "
              "%.0f pts/scan, %.2f ms/scan cpu, %.2f ms/scan wall (prop %.2f deskew %.2f ds %.2f corr %.2f solve %.2f map %.2f)\n",
              world_type.c_str(), sim::lidar_model_name(model).c_str(), res.distance_m, duration_s, res.pos_err_m,
              100 * res.pos_err_m / std::max(1.0, res.distance_m), res.max_pos_err_m, res.yaw_err_deg, res.degenerate, res.scans,
              res.pts_per_scan, 1e3 * cpu_s / std::max(1, res.scans), res.ms_per_scan, 1e3 * T.propagate_s / T.scans, 1e3 * T.deskew_s / T.scans,
              1e3 * T.downsample_s / T.scans, 1e3 * T.correspondences_s / T.scans, 1e3 * T.solve_s / T.scans,
              1e3 * T.map_update_s / T.scans);
  return res;
}

class LioSimCity : public ::testing::TestWithParam<sim::LidarModel> {};

TEST_P(LioSimCity, ShortRouteDriftWithinBound) {
  const SimRunResult r = run("city", GetParam(), 40.0);
  ASSERT_GT(r.scans, 300);
  EXPECT_TRUE(r.finite);
  ASSERT_GT(r.distance_m, 100.0);
  // Bounds at ~3x the measured drift of this fixed-seed 184 m route, so that a LIO that drifts
  // several times more fails (measured: Mid-360 final 0.007 m, max 0.052 m, yaw -0.007 deg;
  // VLP-16 final 0.020 m, max 0.142 m, yaw -0.001 deg). The yaw bound is floored at 0.05 deg: the
  // measured yaw errors are at the level of the run-to-run noise.
  const bool mid360 = GetParam() == sim::LidarModel::Mid360;
  EXPECT_LT(r.pos_err_m, mid360 ? 0.021 : 0.060);
  EXPECT_LT(r.max_pos_err_m, mid360 ? 0.16 : 0.43);
  EXPECT_LT(std::abs(r.yaw_err_deg), 0.05);
}

INSTANTIATE_TEST_SUITE_P(Models, LioSimCity, ::testing::Values(sim::LidarModel::Mid360, sim::LidarModel::Vlp16),
                         [](const auto& info) { return sim::lidar_model_name(info.param); });

// Bench-style: a >= 500 m route per model and world when LIO_SIM_LONG is set (prints drift and
// ms/scan): the city loop 5 laps, a 600 m canyon street, the campus drive, the open-field figure eight.
TEST(LioSimBench, LongRoutePrintsDrift) {
  if (std::getenv("LIO_SIM_LONG") == nullptr) GTEST_SKIP() << "set LIO_SIM_LONG=1 for the 500 m runs";
  // LIO_SIM_ONLY=<world>:<model> runs one case (e.g. street_canyon:vlp16) with the default options.
  const char* only = std::getenv("LIO_SIM_ONLY");
  for (const auto m : {sim::LidarModel::Mid360, sim::LidarModel::Vlp16}) {
    for (const char* world : {"city", "street_canyon", "campus", "open_field"}) {
      if (only != nullptr && std::string(only) != std::string(world) + ":" + sim::lidar_model_name(m)) continue;
      try {
        const bool canyon = std::string(world) == "street_canyon";
        run(world, m, canyon ? 80.0 : 110.0, 5, canyon ? 600.0 : 0.0);
      } catch (const std::exception& e) {
        std::printf("[lio sim %s] skipped: %s\n", world, e.what());
      }
    }
  }
}

TEST(LioSimOpenField, NoNaNAndDegeneracyReported) {
  const SimRunResult r = run("open_field", sim::LidarModel::Mid360, 30.0);
  ASSERT_GT(r.scans, 200);
  EXPECT_TRUE(r.finite);
  EXPECT_GT(r.degenerate, r.scans / 2);
}

}  // namespace
}  // namespace winta::est

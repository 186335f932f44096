// LidarSimulator: closed-form ranges, box faces, motion distortion, noise, determinism, PCD.
#include "sim/lidar/lidar_simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "lidar_test_world.h"
#include "io/pcd.h"

namespace winta::sim {
namespace {

using test::linear_truth;
using test::load_mjcf;
using test::upright_mounting;
using test::wrap_world;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

LidarOptions ideal(LidarModel model) {
  LidarOptions o;
  o.model = model;
  o.range_sigma_m = 0.0;
  o.dropout_probability = 0.0;
  o.grazing_cutoff_deg = 90.0;  // off
  return o;
}

TEST(LidarSimulator, PlaneRangeIsHeightOverSinDepression) {
  auto m = load_mjcf(wrap_world("<geom type='plane' size='0 0 1'/>"));
  const EmbreeScene scene(m.get(), -1);
  const double h = 1.5;
  const auto truth = linear_truth({3, -2, -h}, Eigen::Vector3d::Zero(), 0.4);
  const LidarSimulator sim(scene, ideal(LidarModel::Vlp16), upright_mounting());
  const LidarScan s = sim.scan(truth, 0.2, 1, 0);
  EXPECT_DOUBLE_EQ(s.t_start_s, 0.2);
  EXPECT_NEAR(s.t_end_s, 0.3, 1e-12);
  ASSERT_EQ(s.points.size(), 8u * 1800u);  // the 8 downward beams, every column (-1 deg: 86 m < 100 m)
  for (const LidarPoint& p : s.points) {
    const double el = (-15.0 + 2.0 * p.ring) * kDeg;
    ASSERT_LT(el, 0.0);
    const double expected = h / std::sin(-el);
    EXPECT_NEAR(p.range_m, expected, 1e-4 * expected);
    EXPECT_NEAR(p.z_m, -h, 1e-4 * expected);
    EXPECT_NEAR(std::hypot(p.x_m, p.y_m, p.z_m), p.range_m, 1e-4);
    EXPECT_NEAR(p.intensity, std::sin(-el), 1e-4);  // |cos(incidence)| on a level plane
  }
}

TEST(LidarSimulator, PlaneRangeLivoxTiltedDown) {
  // Mid-70 pitched 40 deg down: every ray below the horizon hits the plane at h / sin(depression)
  auto m = load_mjcf(wrap_world("<geom type='plane' size='0 0 1'/>"));
  const EmbreeScene scene(m.get(), -1);
  const double h = 2.0;
  Mounting mount = upright_mounting();
  const double pitch = 40.0 * kDeg;
  // nose down = negative rotation about the FRD y (right) axis
  mount.q_b_lidar = Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitY()) * mount.q_b_lidar;
  const auto truth = linear_truth({0, 0, -h}, Eigen::Vector3d::Zero(), 0.0);
  const LidarSimulator sim(scene, ideal(LidarModel::Mid70), mount);
  const LidarScan s = sim.scan(truth, 0.0, 1, 0);
  EXPECT_EQ(s.points.size(), 10000u);  // every ray is 4.8..75.2 deg below the horizon
  for (const LidarPoint& p : s.points) {
    const Eigen::Vector3d d_b = mount.q_b_lidar * Eigen::Vector3d(p.x_m, p.y_m, p.z_m).normalized();
    const double sin_dep = d_b.z();  // level body, FRD z down
    ASSERT_GT(sin_dep, 0.0);
    EXPECT_NEAR(p.range_m, h / sin_dep, 1e-4 * p.range_m);
  }
}

TEST(LidarSimulator, DistancesToBoxFace) {
  // box face 9.5 m north of the sensor, 6 m wide: horizontal beam, 0.5 deg steps
  auto m = load_mjcf(wrap_world("<geom type='box' size='3 0.5 3' pos='0 10 1'/>"));
  const EmbreeScene scene(m.get(), -1);
  LidarOptions o = ideal(LidarModel::Custom);
  o.custom_elevations_deg = {0.0, 10.0};
  o.custom_azimuth_step_deg = 0.5;
  // sensor at w = (0, 0, 1), i.e. n = (0, 0, -1), facing north
  const auto truth0 = linear_truth({0, 0, -1}, Eigen::Vector3d::Zero(), 0.0);
  const LidarSimulator sim(scene, o, upright_mounting());
  const LidarScan s = sim.scan(truth0, 0.0, 1, 0);
  int n_front = 0;
  for (const LidarPoint& p : s.points) {
    EXPECT_NEAR(p.x_m, 9.5, 2e-4);  // the front face, whatever the azimuth
    EXPECT_LE(std::abs(p.y_m), 3.0 + 1e-4);
    if (p.ring == 0) ++n_front;
  }
  // rays with |azimuth| < atan(3 / 9.5) = 17.52 deg: -17.5 .. 17.5 in 0.5 deg steps
  EXPECT_EQ(n_front, 71);
}

TEST(LidarSimulator, HeadingAndLeverArmAreApplied) {
  // vehicle heading east (yaw 90 deg in NED), IMU 0.5 m above ground, LiDAR 1 m above the IMU
  // (FRD z = -1) and 0.4 m ahead of it: a box face 9.5 m east of the LiDAR
  auto m = load_mjcf(wrap_world("<geom type='plane' size='0 0 1'/><geom type='box' size='0.5 3 3' pos='10.4 0 1.5'/>"));
  const EmbreeScene scene(m.get(), -1);
  LidarOptions o = ideal(LidarModel::Custom);
  o.custom_elevations_deg = {0.0, -20.0};
  o.custom_azimuth_step_deg = 0.5;
  Mounting mount = upright_mounting();
  mount.p_b_lidar_m = {0.4, 0.0, -1.0};
  const auto truth = linear_truth({0, 0, -0.5}, Eigen::Vector3d::Zero(), 3.14159265358979323846 / 2);
  const LidarScan s = LidarSimulator(scene, o, mount).scan(truth, 0.0, 1, 0);
  int n_face = 0, n_ground = 0;
  for (const LidarPoint& p : s.points) {
    if (p.ring == 0) {
      EXPECT_NEAR(p.x_m, 9.5, 2e-4);
      ++n_face;
    } else if (p.x_m < 0) {  // behind: the ground, 1.5 m below the LiDAR
      EXPECT_NEAR(p.z_m, -1.5, 2e-4);
      ++n_ground;
    }
  }
  EXPECT_EQ(n_face, 71);
  EXPECT_GT(n_ground, 300);
}

TEST(LidarSimulator, MotionDistortionMatchesVelocityTimesOffset) {
  // wall across the road 19.5 m ahead; the sensor drives at it with 10 m/s
  auto m = load_mjcf(wrap_world("<geom type='box' size='60 0.5 20' pos='0 20 0'/>"));
  const EmbreeScene scene(m.get(), -1);
  LidarOptions o = ideal(LidarModel::Custom);
  o.custom_elevations_deg = {-2.0, 0.0, 3.0};
  o.custom_azimuth_step_deg = 0.5;
  const double v = 10.0;
  const LidarSimulator sim(scene, o, upright_mounting());
  const LidarScan still = sim.scan(linear_truth({0, 0, -1}, Eigen::Vector3d::Zero(), 0.0), 0.0, 1, 0);
  const LidarScan moving = sim.scan(linear_truth({-v * 0.2, 0, -1}, {v, 0, 0}, 0.0), 0.2, 1, 0);  // at n=0 at t=0.2
  std::map<std::pair<float, int>, LidarPoint> still_by_ray;
  for (const LidarPoint& p : still.points) still_by_ray[{p.t_offset_s, p.ring}] = p;
  int matched = 0;
  for (const LidarPoint& p : moving.points) {
    const auto it = still_by_ray.find({p.t_offset_s, p.ring});
    if (it == still_by_ray.end()) continue;
    ++matched;
    const LidarPoint& q = it->second;
    // same ray direction, sensor v*t closer to the wall: x shrinks by exactly v * t_offset
    EXPECT_NEAR(p.x_m, q.x_m - v * p.t_offset_s, 1e-3);
    EXPECT_NEAR(p.y_m * q.x_m, q.y_m * p.x_m, 1e-2);  // same bearing
  }
  EXPECT_GT(matched, 3 * 200);
}

TEST(LidarSimulator, MotionAlongWallDisplacesPointsInStartFrame) {
  // wall 19.5 m north, a 0.2 m post 9.9 m north and 3 m east; the sensor drives east at 8 m/s
  auto m = load_mjcf(wrap_world(
      "<geom type='box' size='200 0.5 20' pos='0 20 0'/><geom type='box' size='0.1 0.1 5' pos='3 10 0'/>"));
  const EmbreeScene scene(m.get(), -1);
  const double v = 8.0;
  const LidarSimulator sim(scene, ideal(LidarModel::Vlp16), upright_mounting());
  const LidarScan still = sim.scan(linear_truth({0, 0, -1}, Eigen::Vector3d::Zero(), 0.0), 0.0, 1, 0);
  const LidarScan moving = sim.scan(linear_truth({0, 0, -1}, {0, v, 0}, 0.0), 0.0, 1, 0);
  int n_wall = 0, n_post = 0;
  for (const LidarPoint& p : moving.points) {
    // the sweep-start frame: the sensor has moved v * t east (= -y of the sensor frame)
    const double y_start = p.y_m - v * p.t_offset_s;
    if (p.x_m > 19.0) {
      // a wall parallel to the motion: same x from every pose of the sweep
      EXPECT_NEAR(p.x_m, 19.5, 2e-4);
      ++n_wall;
    } else if (std::abs(p.x_m - 9.9) < 1e-3) {  // front face (the west side face is at x > 9.9)
      // the post is where it stands in the world once each point is put back at its own time
      EXPECT_GT(y_start, -3.1 - 1e-3);
      EXPECT_LT(y_start, -2.9 + 1e-3);
      EXPECT_GT(v * p.t_offset_s, 0.3);  // displaced far more than the post is wide
      ++n_post;
    }
  }
  EXPECT_GT(n_wall, 1000);
  EXPECT_GT(n_post, 20);
  EXPECT_NE(still.points.size(), 0u);
}

TEST(LidarSimulator, YawDuringSweepIsUndoneByDeskew) {
  // square room, inner walls 10 m from the sensor; the vehicle yaws at 2 rad/s (NED, clockwise
  // seen from above) during the sweep
  auto m = load_mjcf(wrap_world(
      "<geom type='box' size='20 0.5 5' pos='0 10.5 0'/><geom type='box' size='20 0.5 5' pos='0 -10.5 0'/>"
      "<geom type='box' size='0.5 20 5' pos='10.5 0 0'/><geom type='box' size='0.5 20 5' pos='-10.5 0 0'/>"));
  const EmbreeScene scene(m.get(), -1);
  const double omega = 2.0;
  TruthTrajectory truth;
  for (int k = 0; k <= 500; ++k) {
    TruthSample ts;
    ts.t_s = k * 1e-3;
    ts.q_n_b = Eigen::AngleAxisd(omega * ts.t_s, Eigen::Vector3d::UnitZ());
    ts.omega_nb_b_rad_s = {0, 0, omega};
    truth.samples.push_back(ts);
  }
  const LidarScan s = LidarSimulator(scene, ideal(LidarModel::Vlp16), upright_mounting()).scan(truth, 0.0, 1, 0);
  ASSERT_GT(s.points.size(), 10000u);
  double worst_raw = 0.0;
  for (const LidarPoint& p : s.points) {
    // the sensor frame at t is the start frame turned by -omega t about z (up)
    const Eigen::Vector3d p_start = Eigen::AngleAxisd(-omega * p.t_offset_s, Eigen::Vector3d::UnitZ()) *
                                    Eigen::Vector3d(p.x_m, p.y_m, p.z_m);
    EXPECT_NEAR(std::max(std::abs(p_start.x()), std::abs(p_start.y())), 10.0, 2e-3);
    worst_raw = std::max(worst_raw, std::abs(std::max(std::abs(p.x_m), std::abs(p.y_m)) - 10.0));
  }
  EXPECT_GT(worst_raw, 0.5);  // without deskew the sweep is visibly distorted
}

TEST(LidarSimulator, RangeNoiseDropoutAndGrazing) {
  auto m = load_mjcf(wrap_world("<geom type='plane' size='0 0 1'/>"));
  const EmbreeScene scene(m.get(), -1);
  const double h = 1.5;
  const auto truth = linear_truth({0, 0, -h}, Eigen::Vector3d::Zero(), 0.0);
  LidarOptions o = ideal(LidarModel::Vlp16);
  o.range_sigma_m = 0.02;
  const LidarScan s = LidarSimulator(scene, o, upright_mounting()).scan(truth, 0.0, 7, 3);
  double sum = 0, sum2 = 0;
  for (const LidarPoint& p : s.points) {
    const double e = p.range_m - h / std::sin((15.0 - 2.0 * p.ring) * kDeg);
    sum += e;
    sum2 += e * e;
  }
  const double n = static_cast<double>(s.points.size());
  EXPECT_NEAR(sum / n, 0.0, 4 * 0.02 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.02, 0.02 * 0.05);

  o.range_sigma_m = 0.0;
  o.grazing_cutoff_deg = 80.0;  // drops incidence > 80 deg = depression < 10 deg
  const LidarScan g = LidarSimulator(scene, o, upright_mounting()).scan(truth, 0.0, 7, 3);
  EXPECT_EQ(g.points.size(), 3u * 1800u);  // -15, -13, -11 deg beams only

  o.grazing_cutoff_deg = 90.0;
  o.dropout_probability = 0.3;
  const LidarScan d = LidarSimulator(scene, o, upright_mounting()).scan(truth, 0.0, 7, 3);
  EXPECT_NEAR(d.points.size() / (8.0 * 1800.0), 0.7, 0.02);

  o.dropout_probability = 0.0;
  o.min_range_m = 5.0;  // drops the -15 deg beam (5.8 m kept), -13 (6.7 m kept): none below 5 m
  o.max_range_m = 20.0;  // keeps depression > asin(1.5/20) = 4.3 deg: -15..-5 (6 beams)
  const LidarScan r = LidarSimulator(scene, o, upright_mounting()).scan(truth, 0.0, 7, 3);
  EXPECT_EQ(r.points.size(), 6u * 1800u);
}

TEST(LidarSimulator, DeterministicPerSeedAndScanIndexAcrossThreads) {
  auto m = load_mjcf(test::box_city_xml(30));
  const EmbreeScene scene(m.get(), -1);
  LidarOptions o;
  o.model = LidarModel::Mid360;
  o.dropout_probability = 0.05;
  o.beam_divergence_rad = 0.003;
  const auto truth = linear_truth({0, 0, -1.8}, {3, 1, 0}, 0.3);
  const LidarSimulator sim(scene, o, upright_mounting());
  const std::string a = io::format_pcd(sim.scan(truth, 0.1, 42, 1));
  const std::string b = io::format_pcd(sim.scan(truth, 0.1, 42, 1));
  EXPECT_EQ(a, b);
  EXPECT_NE(a, io::format_pcd(sim.scan(truth, 0.1, 43, 1)));
  EXPECT_NE(a, io::format_pcd(sim.scan(truth, 0.1, 42, 2)));
  o.num_threads = 2;
  const LidarSimulator sim2(scene, o, upright_mounting());
  EXPECT_EQ(a, io::format_pcd(sim2.scan(truth, 0.1, 42, 1)));
  o.num_threads = 1;
  o.pose_knot_spacing_s = 0.0;  // exact per-ray interpolation: same points to float precision
  const LidarScan exact = LidarSimulator(scene, o, upright_mounting()).scan(truth, 0.1, 42, 1);
  const LidarScan knots = sim.scan(truth, 0.1, 42, 1);
  ASSERT_EQ(exact.points.size(), knots.points.size());
  for (std::size_t i = 0; i < exact.points.size(); ++i) EXPECT_NEAR(exact.points[i].range_m, knots.points[i].range_m, 1e-3);
}

}  // namespace
}  // namespace winta::sim

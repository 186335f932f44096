// Driving the MuJoCo vehicles: rest, circle kinematics, route following, truth consistency and
// determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <thread>

#include "core/rotation.h"
#include "sim/world/drive.h"

namespace winta::sim {
namespace {

// A small city so the robot finishes a block loop quickly.
WorldOptions small_city() {
  WorldOptions w;
  w.type = "city";
  w.blocks_x = 2;
  w.blocks_y = 2;
  w.block_size_m = 16.0;
  w.street_width_m = 6.0;
  w.setback_m = 1.5;
  w.pole_spacing_m = 10.0;
  return w;
}

RouteOptions robot_route(const std::string& type) {
  RouteOptions r;
  r.type = type;
  r.static_start_s = 2.0;
  r.cruise_speed_mps = 1.5;
  r.accel_limit_mps2 = 0.5;
  r.decel_limit_mps2 = 0.5;
  r.lat_accel_limit_mps2 = 0.6;
  r.corner_radius_m = 2.5;
  return r;
}

RouteOptions suv_route(const std::string& type) {
  RouteOptions r;
  r.type = type;
  r.static_start_s = 2.0;
  r.cruise_speed_mps = 10.0;
  return r;
}

double yaw_deg(const Eigen::Quaterniond& q) { return yaw_from_quat(q) * kRadToDeg; }

class StaticRest : public ::testing::TestWithParam<const char*> {};

TEST_P(StaticRest, VehicleStandsStillOnItsWheels) {
  WorldOptions w;
  w.type = "open_field";
  VehicleOptions v = default_vehicle_options(GetParam());
  const SimModel sm(w, v);
  RouteOptions r;
  r.type = "static";
  r.waypoints = {{10.0, 20.0}, {10.0, 30.0}};  // parked facing north
  const DriveResult res = drive(sm, r, 10.0, 1);
  ASSERT_EQ(res.truth.samples.size(), 5001u);
  const TruthSample& s0 = res.truth.samples.front();
  // NED position of the IMU: vehicle origin at ENU (10, 20) plus the forward lever arm (north)
  EXPECT_NEAR(s0.p_n_m.x(), 20.0 + v.p_v_imu_m.x(), 0.01);
  EXPECT_NEAR(s0.p_n_m.y(), 10.0 - v.p_v_imu_m.y(), 0.01);
  const double axle_h = sm.geometry().wheel_radius_m;
  EXPECT_NEAR(s0.p_n_m.z(), -(axle_h - v.p_v_imu_m.z()), 0.01);
  EXPECT_LT(res.motion_onset_s, 0.0);
  EXPECT_LT(res.distance_m, 1e-4);
  for (const TruthSample& s : res.truth.samples) {
    EXPECT_LT(s.v_n_mps.norm(), 1e-4);
    EXPECT_LT(s.a_n_mps2.norm(), 1e-3);
    EXPECT_LT(s.omega_nb_b_rad_s.norm(), 1e-4);
    const Eigen::Vector3d rpy = euler_from_quat(s.q_n_b) * kRadToDeg;
    EXPECT_LT(std::abs(rpy.x()), 0.2);
    EXPECT_LT(std::abs(rpy.y()), 0.2);
    EXPECT_NEAR(rpy.z(), 0.0, 0.01);  // north
  }
  // attitude constant up to tiny settling
  const double drift = so3_log(s0.q_n_b.conjugate() * res.truth.samples.back().q_n_b).norm();
  EXPECT_LT(drift, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(BothVehicles, StaticRest, ::testing::Values("suv", "robot"));

TEST(Drive, ImuMountingRotationShowsInTheTruthAttitude) {
  WorldOptions w;
  w.type = "open_field";
  VehicleOptions v = default_vehicle_options("suv");
  v.rpy_v_imu_deg = {0.0, 0.0, 90.0};
  const SimModel sm(w, v);
  RouteOptions r;
  r.type = "static";
  r.waypoints = {{0.0, 0.0}, {10.0, 0.0}};  // facing east: vehicle yaw 90 deg in NED
  const DriveResult res = drive(sm, r, 1.0, 1);
  EXPECT_NEAR(yaw_deg(res.truth.samples.back().q_n_b), 180.0, 0.02);
}

TEST(Drive, CircleAtConstantSpeedGivesYawRateVOverR) {
  WorldOptions w;
  w.type = "open_field";
  const SimModel sm(w, default_vehicle_options("suv"));
  // tangent polygon of a 25 m circle: filleting with r = 25 gives the exact circle
  const double R = 25.0;
  RouteOptions r;
  r.type = "waypoints";
  r.closed = true;
  r.laps = 3;
  r.corner_radius_m = R;
  const int n = 36;
  for (int k = 0; k < n; ++k) {
    const double a = (k + 0.5) * 2.0 * kPi / n;
    r.waypoints.emplace_back(R / std::cos(kPi / n) * std::cos(a), R / std::cos(kPi / n) * std::sin(a));
  }
  r.static_start_s = 1.0;
  r.cruise_speed_mps = 5.0;
  r.lat_accel_limit_mps2 = 2.0;
  const DriveResult res = drive(sm, r, 40.0, 1);
  // steady state from 20 s on: IMU at x_imu ahead of the rear axle runs on radius sqrt(R^2 + x^2)
  const double r_imu = std::hypot(R, sm.vehicle().p_v_imu_m.x());
  double sum_w = 0, sum_v = 0, sum_a = 0;
  int count = 0;
  for (const TruthSample& s : res.truth.samples) {
    if (s.t_s < 20.0) continue;
    sum_w += s.omega_nb_b_rad_s.z();
    sum_v += s.v_n_mps.head<2>().norm();
    sum_a += s.a_n_mps2.head<2>().norm();
    ++count;
    // the body is level and moves forward-left (no large side slip), CCW seen from above
    EXPECT_LT(std::abs(s.omega_nb_b_rad_s.x()) + std::abs(s.omega_nb_b_rad_s.y()), 0.01);
  }
  const double w_mean = sum_w / count, v_mean = sum_v / count, a_mean = sum_a / count;
  EXPECT_NEAR(v_mean, 5.0 * r_imu / R, 0.1);
  // counter-clockwise in ENU = turning left = negative rate about FRD down
  EXPECT_LT(w_mean, 0.0);
  EXPECT_NEAR(-w_mean, v_mean / r_imu, 0.01 * v_mean / r_imu);
  EXPECT_NEAR(a_mean, v_mean * v_mean / r_imu, 0.02 * v_mean * v_mean / r_imu);
  EXPECT_LT(res.cross_track_max_m, 0.5);
}

struct FollowCase {
  const char* vehicle;
  const char* route;
};

class RouteFollowing : public ::testing::TestWithParam<FollowCase> {};

TEST_P(RouteFollowing, CrossTrackBelowHalfAMetre) {
  const FollowCase c = GetParam();
  const bool robot = std::string(c.vehicle) == "robot";
  WorldOptions w = robot ? small_city() : WorldOptions{};
  const SimModel sm(w, default_vehicle_options(c.vehicle));
  const RouteOptions r = robot ? robot_route(c.route) : suv_route(c.route);
  const Route route = make_route(sm.layout(), r);
  const double duration = std::min(150.0, r.static_start_s + route.length_m() / r.cruise_speed_mps * 1.6 + 15.0);
  const DriveResult res = drive(sm, r, duration, 1);
  EXPECT_TRUE(res.route_finished) << "distance " << res.distance_m << " of " << route.length_m();
  EXPECT_LT(res.cross_track_max_m, 0.5);
  EXPECT_LT(res.cross_track_rms_m, 0.2);
  EXPECT_NEAR(res.motion_onset_s, r.static_start_s, 0.2);
  EXPECT_NEAR(res.distance_m, route.length_m(), 0.02 * route.length_m() + 2.0);
  // the end is the start of the loop: the vehicle came back
  const TruthSample& a = res.truth.samples.front();
  const TruthSample& b = res.truth.samples.back();
  EXPECT_LT((a.p_n_m - b.p_n_m).head<2>().norm(), 3.0);
  EXPECT_LT(b.v_n_mps.norm(), 0.01);
}

INSTANTIATE_TEST_SUITE_P(BothVehicles, RouteFollowing,
                         ::testing::Values(FollowCase{"suv", "block_loop"}, FollowCase{"suv", "figure_eight"},
                                           FollowCase{"robot", "block_loop"}, FollowCase{"robot", "figure_eight"}));

// The robot drives over a hill of known height and grade: the truth height follows the ramp
// (h/2 half-way up, h on the top, back to the start level after it) and the body pitch on the
// ramps is atan(grade), nose up going up and down going down.
TEST(Drive, RobotOverAHillFollowsTheRampHeightAndGrade) {
  WorldOptions w;
  w.type = "hill";
  w.street_length_m = 160.0;  // >= tunnel_length_m + 40 (validated for every world type)
  w.hill_height_m = 1.5;
  w.hill_grade = 0.08;
  w.hill_top_length_m = 10.0;
  const SimModel sm(w, default_vehicle_options("robot"));
  const RouteOptions r = robot_route("street");
  const DriveResult res = drive(sm, r, 115.0, 1);
  EXPECT_TRUE(res.route_finished);
  EXPECT_LT(res.cross_track_max_m, 0.5);
  const double run = w.hill_height_m / w.hill_grade, foot = -(run + 0.5 * w.hill_top_length_m);
  const double z0 = -res.truth.samples.front().p_n_m.z();
  const double pitch_deg = std::atan(w.hill_grade) * kRadToDeg;
  int up = 0, top = 0, down = 0;
  for (const TruthSample& s : res.truth.samples) {
    const double east = s.p_n_m.y(), rise = -s.p_n_m.z() - z0;
    const double pitch = euler_from_quat(s.q_n_b).y() * kRadToDeg;
    ASSERT_TRUE(std::isfinite(rise));
    if (std::abs(east - (foot + 0.5 * run)) < 0.05) {
      ++up;
      EXPECT_NEAR(rise, 0.5 * w.hill_height_m, 0.05);
      EXPECT_NEAR(pitch, pitch_deg, 0.5);
    } else if (std::abs(east) < 0.05) {
      ++top;
      EXPECT_NEAR(rise, w.hill_height_m, 0.03);
      EXPECT_NEAR(pitch, 0.0, 0.5);
    } else if (std::abs(east + foot + 0.5 * run) < 0.05) {
      ++down;
      EXPECT_NEAR(rise, 0.5 * w.hill_height_m, 0.05);
      EXPECT_NEAR(pitch, -pitch_deg, 0.5);
    }
  }
  EXPECT_GT(up, 0);
  EXPECT_GT(top, 0);
  EXPECT_GT(down, 0);
  EXPECT_NEAR(-res.truth.samples.back().p_n_m.z() - z0, 0.0, 0.03);
}

// Integrating the recorded rates and accelerations reproduces attitude, velocity and position.
TEST(Drive, TruthRatesIntegrateToTheTruthPoses) {
  const SimModel sm(WorldOptions{}, default_vehicle_options("suv"));
  const DriveResult res = drive(sm, suv_route("figure_eight"), 60.0, 1);
  const auto& S = res.truth.samples;
  const double dt = S[1].t_s - S[0].t_s;
  Eigen::Quaterniond q = S[0].q_n_b;
  Eigen::Vector3d v = S[0].v_n_mps, p = S[0].p_n_m;
  double max_att = 0, max_v = 0, max_p = 0, max_fd = 0;
  for (std::size_t k = 0; k + 1 < S.size(); ++k) {
    const Eigen::Vector3d v_next = v + S[k].a_n_mps2 * dt;
    p += 0.5 * (v + v_next) * dt;
    v = v_next;
    q = (q * so3_exp(S[k].omega_nb_b_rad_s * dt)).normalized();
    max_att = std::max(max_att, so3_log(q.conjugate() * S[k + 1].q_n_b).norm());
    max_v = std::max(max_v, (v - S[k + 1].v_n_mps).norm());
    max_p = std::max(max_p, (p - S[k + 1].p_n_m).norm());
    // the velocity really is the derivative of the position
    max_fd = std::max(max_fd, ((S[k + 1].p_n_m - S[k].p_n_m) / dt - 0.5 * (S[k].v_n_mps + S[k + 1].v_n_mps)).norm());
  }
  EXPECT_GT(res.distance_m, 250.0);
  EXPECT_LT(max_att, 1e-8);
  EXPECT_LT(max_v, 1e-8);
  EXPECT_LT(max_p, 0.01);
  EXPECT_LT(max_fd, 0.01);
  // body-frame velocity points forward (the IMU is aligned with the vehicle)
  for (const TruthSample& s : S) {
    const Eigen::Vector3d v_b = s.q_n_b.conjugate() * s.v_n_mps;
    if (v_b.norm() > 1.0) {
      EXPECT_GT(v_b.x(), 0.97 * v_b.norm());
    }
  }
  // and the truth interpolates between physics steps
  const TruthSample mid = res.truth.interpolate(0.5 * (S[1000].t_s + S[1001].t_s));
  EXPECT_NEAR((mid.p_n_m - 0.5 * (S[1000].p_n_m + S[1001].p_n_m)).norm(), 0.0, 1e-12);
}

TEST(Drive, SameSeedGivesIdenticalTruthBytes) {
  const SimModel sm(WorldOptions{}, default_vehicle_options("suv"));
  const RouteOptions r = suv_route("block_loop");
  const DriveResult a = drive(sm, r, 15.0, 42);
  const DriveResult b = drive(sm, r, 15.0, 42);
  ASSERT_EQ(a.truth.samples.size(), b.truth.samples.size());
  for (std::size_t k = 0; k < a.truth.samples.size(); ++k) {
    const TruthSample& x = a.truth.samples[k];
    const TruthSample& y = b.truth.samples[k];
    ASSERT_EQ(std::memcmp(x.p_n_m.data(), y.p_n_m.data(), sizeof(double) * 3), 0) << k;
    ASSERT_EQ(std::memcmp(x.v_n_mps.data(), y.v_n_mps.data(), sizeof(double) * 3), 0) << k;
    ASSERT_EQ(std::memcmp(x.q_n_b.coeffs().data(), y.q_n_b.coeffs().data(), sizeof(double) * 4), 0) << k;
    ASSERT_EQ(std::memcmp(x.omega_nb_b_rad_s.data(), y.omega_nb_b_rad_s.data(), sizeof(double) * 3), 0) << k;
    ASSERT_EQ(std::memcmp(x.a_n_mps2.data(), y.a_n_mps2.data(), sizeof(double) * 3), 0) << k;
  }
}

TEST(Drive, ThreadsShareOneModel) {
  const SimModel sm(WorldOptions{}, default_vehicle_options("robot"));
  RouteOptions r = robot_route("block_loop");
  const DriveResult sequential = drive(sm, r, 8.0, 3);
  DriveResult a, b;
  std::thread ta([&] { a = drive(sm, r, 8.0, 3); });
  std::thread tb([&] { b = drive(sm, r, 8.0, 3); });
  ta.join();
  tb.join();
  ASSERT_EQ(a.truth.samples.size(), sequential.truth.samples.size());
  for (std::size_t k = 0; k < a.truth.samples.size(); k += 97) {
    EXPECT_EQ(a.truth.samples[k].p_n_m, sequential.truth.samples[k].p_n_m);
    EXPECT_EQ(b.truth.samples[k].p_n_m, sequential.truth.samples[k].p_n_m);
  }
}

TEST(Drive, RefusesARouteThroughABuilding) {
  const SimModel sm(WorldOptions{}, default_vehicle_options("suv"));
  RouteOptions r;
  r.type = "waypoints";
  const StreetGrid& g = sm.layout().grid;
  r.waypoints = {{g.x_m[1], g.y_m[1]}, {g.x_m[2], g.y_m[2]}};
  EXPECT_THROW(drive(sm, r, 5.0, 1), std::runtime_error);
}

}  // namespace
}  // namespace winta::sim

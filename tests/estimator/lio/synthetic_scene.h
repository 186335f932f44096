#pragma once
// Analytic test worlds for the LIO unit tests: axis-aligned boxes in the local frame l (NED-like,
// z down), a ground vehicle with a smooth speed profile on a constant-curvature path, exact IMU
// increments from the analytic derivatives, and scans ray-cast against the boxes with per-point
// times. Known-answer inputs, not mocks: every quantity has a closed form or a fine quadrature.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/imu_sample.h"
#include "core/lidar_scan.h"
#include "core/mounting.h"

namespace winta::test {

struct Box {
  Eigen::Vector3d lo, hi;
  bool inside = false;  // true: a room, rays from inside hit its inner walls
};

struct BoxWorld {
  std::vector<Box> boxes;
  // Distance along unit dir to the first surface, or a negative value on a miss.
  double raycast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir) const;
};

// A room 80 x 60 x 10 m (ground at z = +1.2 below the body start) with pillars and blocks.
BoxWorld structured_room();
// Only the ground plane (an open field).
BoxWorld open_field();

// Planar vehicle motion: speed ramps smoothly 0 -> v_max between t_move and t_move + t_ramp
// (smoothstep), yaw rate = curvature * speed. Starts at the origin with yaw 0, level. With
// start_accel_mps2 > 0 the speed is instead a step of constant acceleration from t = 0 up to v_max
// (what an IMU cannot tell from a standstill: its specific force is constant).
struct PlanarMotion {
  double t_move_s = 1.0, t_ramp_s = 2.0, v_max_mps = 5.0, curvature_1pm = 0.0;
  double start_accel_mps2 = 0.0;
  double t_table_end_s = 60.0;

  void build_table();  // call once after setting the parameters
  double speed(double t) const;
  double accel(double t) const;
  double distance(double t) const;  // integral of speed
  double yaw(double t) const { return curvature_1pm * distance(t); }
  Eigen::Matrix3d R_l_b(double t) const;
  Eigen::Vector3d p_l_m(double t) const;
  Eigen::Vector3d v_l_mps(double t) const;

  std::vector<double> table_t_;
  std::vector<Eigen::Vector3d> table_p_;
};

// Exact increments over [t0, t1] (dtheta exact, dvel by 16-interval Simpson quadrature).
winta::ImuSample imu_increment(const PlanarMotion& m, double t0, double t1, double gravity_mps2 = 9.81);
std::vector<winta::ImuSample> imu_stream(const PlanarMotion& m, double t_end_s, double rate_hz);

// A spinning LiDAR: `beams` elevations in [elev_lo, elev_hi] deg, `columns` azimuths per sweep
// of period_s; points carry their column time. range_sigma_m adds Gaussian range noise (seeded).
struct SpinningLidar {
  int beams = 16;
  int columns = 720;
  double elev_lo_deg = -25.0, elev_hi_deg = 25.0;
  double period_s = 0.1;
  double max_range_m = 100.0;
  double range_sigma_m = 0.0;
};

// Body pose b(t) comes from `pose_at`; the LiDAR pose is b(t) * mounting.
winta::LidarScan synth_scan(const BoxWorld& world, const SpinningLidar& lidar, const winta::Mounting& mounting,
                            const PlanarMotion& motion, double t_start_s, unsigned seed);
// The true l-frame hit points of the same scan (for deskew checks), same order as scan.points.
std::vector<Eigen::Vector3d> synth_scan_hits_l(const BoxWorld& world, const SpinningLidar& lidar,
                                               const winta::Mounting& mounting, const PlanarMotion& motion,
                                               double t_start_s);

winta::Mounting test_mounting();  // LiDAR 0.5 m above, 0.3 m ahead of the IMU, upright (FLU)

}  // namespace winta::test

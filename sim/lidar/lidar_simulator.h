#pragma once
// Ray-cast LiDAR sweeps with per-point time and motion distortion.
//
// Every ray is cast from the sensor pose at its own firing time (truth of the IMU frame b in n,
// interpolated, then T_n_lidar = T_n_b * T_b_lidar, then n (NED) -> w (ENU)), and the return is
// expressed in the sensor frame at that same time, as a real sensor reports it: a moving
// sensor yields a distorted sweep that the LIO must deskew.
//
// Measurement model per ray (fixed number of random draws per ray, so one stream
// Rng(run_seed, Lidar, scan_index) makes every sweep reproducible on its own):
//  - beam divergence (optional): the cast direction is jittered uniformly within the cone of
//    half the divergence; the point is reported along the nominal (encoder) direction;
//  - miss (nothing within max range) -> no point; true range < min range -> no point;
//  - incidence angle > grazing cutoff -> no point; random dropout with the given probability;
//  - range noise N(0, sigma); intensity = |cos(incidence)| (Lambertian-like, 0..1).
//
// Moving objects (optional, sim/world/dynamic_objects.h) are cast after the static scene, each
// placed at the ray's own firing time (dynamic_scene.h); the measurement model and its draws are
// the same for their returns. Without objects no second cast is made.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/lidar_scan.h"
#include "core/mounting.h"
#include "core/truth.h"
#include "sim/lidar/dynamic_scene.h"
#include "sim/lidar/embree_scene.h"
#include "sim/lidar/lidar_options.h"
#include "sim/lidar/scan_pattern.h"
#include "sim/world/dynamic_objects.h"

namespace winta::sim {

// Sensor pose in the MuJoCo world frame w (ENU): x_w = R_w_s * x_s + p_w_s.
struct SensorPoseW {
  Eigen::Vector3d p_w_s = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_w_s = Eigen::Quaterniond::Identity();
};

// T_w_lidar from the truth of b in n and the mounting.
SensorPoseW sensor_pose_w(const TruthSample& truth_b, const Mounting& mounting);

class LidarSimulator {
 public:
  // Keeps a reference to `scene` (must outlive the simulator). Throws std::invalid_argument
  // when options.validate() is not empty. `moving_objects` move through the scene on the
  // truth's clock (none by default).
  LidarSimulator(const EmbreeScene& scene, const LidarOptions& options, const Mounting& mounting,
                 std::vector<DynamicObject> moving_objects = {});

  // The sweep starting at t_start_s. Thread-safe (const; scratch memory is per call).
  LidarScan scan(const TruthTrajectory& truth, double t_start_s, std::uint64_t run_seed,
                 std::uint64_t scan_index) const;

  const ScanPattern& pattern() const { return pattern_; }
  const LidarOptions& options() const { return options_; }
  const std::vector<DynamicObject>& moving_objects() const { return moving_objects_; }

 private:
  const EmbreeScene& scene_;
  LidarOptions options_;
  Mounting mounting_;
  ScanPattern pattern_;
  std::vector<DynamicObject> moving_objects_;
};

// The moving objects of a sweep for cast_rays_packets: each packet, once cast against the static
// scene, is cast again against them (DynamicSweepScene::intersect16) unless all its rays ended
// nearer than nearest_m (no object within reach).
struct MovingObjectsCast {
  const DynamicSweepScene* scene = nullptr;
  const double* t_s = nullptr;  // firing time of ray i on the run's clock [s]
  float nearest_m = 0.0f;       // a lower bound of every ray origin's distance to every object [m]
};

// Casts rays (origins/directions in w, SoA float) with rtcIntersect16 packets: packet p holds
// rays first + j * stride (j < 16) of its block of 16 * stride rays. Outputs per ray the hit
// distance (+inf on a miss) and |cos(incidence)|. num_threads > 1 splits packets with OpenMP.
void cast_rays_packets(const EmbreeScene& scene, const std::vector<float>& origin_w, const std::vector<float>& dir_w,
                       int stride, float tfar, int num_threads, std::vector<float>& t_hit,
                       std::vector<float>& cos_incidence);
// The same on n rays in caller-owned buffers (origin_w, dir_w: 3 n floats; t_hit, cos_incidence: n),
// with the moving objects when `moving` is not null.
void cast_rays_packets(const EmbreeScene& scene, const float* origin_w, const float* dir_w, std::size_t n, int stride,
                       float tfar, int num_threads, float* t_hit, float* cos_incidence,
                       const MovingObjectsCast* moving = nullptr);

}  // namespace winta::sim

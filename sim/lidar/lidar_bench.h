#pragma once
// Embree vs MuJoCo mj_ray on the SAME rays: speed and agreement (for `winta bench lidar`).
// Timings are CPU time of the calling thread (one core), best of `repeats`.
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>

#include "sim/lidar/embree_scene.h"
#include "sim/lidar/lidar_options.h"
#include "sim/world/dynamic_objects.h"

namespace winta::sim {

struct LidarBenchOptions {
  LidarOptions lidar = [] {  // pattern to cast, default hdl32 (32 beams x 1800 azimuths)
    LidarOptions o;
    o.model = LidarModel::Hdl32;
    return o;
  }();
  Eigen::Vector3d p_w_sensor_m = Eigen::Vector3d(0, 0, 1.8);          // sensor origin in w (ENU) [m]
  Eigen::Quaterniond q_w_sensor = Eigen::Quaterniond::Identity();      // sensor -> w, default level facing east
  int mj_body_exclude = -1;  // body whose whole SUBTREE mj_ray ignores, like the EmbreeScene's
                             // exclude_root_body (-1 none), default -1
  int repeats = 3;           // timing repeats, best taken, default 3
  bool mj_ray_all_rays = true;  // cast every ray with mj_ray too (slow, ~2 Mrays/s), default true
  int moving_objects = 0;  // > 0: the full scan again with this many moving objects around the
                           // sensor (bench_moving_objects), default 0 (not measured)
};

struct LidarBenchResult {
  std::size_t n_rays = 0;
  double embree16_mrays_s = 0.0;  // rtcIntersect16 packets, one thread [Mrays/s]
  double embree1_mrays_s = 0.0;   // rtcIntersect1 loop, one thread [Mrays/s]
  double mjray_mrays_s = 0.0;     // mj_ray loop [Mrays/s]
  double full_scan_mrays_s = 0.0; // LidarSimulator::scan end to end (pattern, poses, cast, noise), one thread [Mrays/s]
  double ratio_embree16_over_mjray = 0.0;
  double max_abs_distance_diff_m = 0.0;  // over rays both casters hit
  std::size_t n_hits_embree = 0;
  std::size_t n_hits_mjray = 0;
  std::size_t n_hit_miss_disagreements = 0;
  // with options.moving_objects > 0: the same full scan with the objects, its CPU time over the
  // scan's without them, and the share of the returns that came from the objects
  double full_scan_moving_mrays_s = 0.0;
  double moving_cost_ratio = 0.0;
  double moving_points_fraction = 0.0;
};

// `count` moving objects around p_w_sensor, all within LiDAR range: every third a pedestrian
// (1.4 m/s), the others cars at 4..10 m/s, on straight 30 m paths across the sensor's view at
// 8..38 m (deterministic).
std::vector<DynamicObject> bench_moving_objects(const Eigen::Vector3d& p_w_sensor, int count);

// d may be null (a scratch mjData at qpos0 is made). Rays have no max range on either side.
LidarBenchResult bench_embree_vs_mjray(const mjModel* m, const mjData* d, const EmbreeScene& scene,
                                       const LidarBenchOptions& options = {});

}  // namespace winta::sim

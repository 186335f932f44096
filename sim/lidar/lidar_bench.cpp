#include "sim/lidar/lidar_bench.h"

#include <algorithm>
#include <ctime>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <vector>

#include "core/rotation.h"
#include "core/truth.h"
#include "sim/lidar/lidar_simulator.h"
#include "sim/lidar/scan_pattern.h"

namespace winta::sim {
namespace {

// CPU time of the calling thread: on a shared machine this measures "Mrays/s on one core"
// without counting the time other processes hold the core.
struct Clock {
  using time_point = double;
  static double now() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  }
};

double seconds_since(double t0) { return std::max(1e-9, Clock::now() - t0); }

// Best CPU time of `repeats` full scans of a parked sensor (same sweep, new noise each time).
double best_scan_seconds(const LidarSimulator& sim, const TruthTrajectory& truth, int repeats, LidarScan& last) {
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    last = sim.scan(truth, 0.0, 1, static_cast<std::uint64_t>(r));
    best = std::min(best, seconds_since(t0));
  }
  return best;
}

}  // namespace

LidarBenchResult bench_embree_vs_mjray(const mjModel* m, const mjData* d, const EmbreeScene& scene,
                                       const LidarBenchOptions& options) {
  if (m == nullptr) throw std::invalid_argument("bench_embree_vs_mjray: null mjModel");
  std::unique_ptr<mjData, void (*)(mjData*)> scratch(nullptr, mj_deleteData);
  if (d == nullptr) {
    scratch.reset(mj_makeData(m));
    mj_forward(m, scratch.get());
    d = scratch.get();
  }
  const ScanPattern pattern(options.lidar);
  std::vector<ScanRay> rays;
  pattern.generate(0.0, rays);
  const std::size_t n = rays.size();
  const Eigen::Matrix3d R = options.q_w_sensor.normalized().toRotationMatrix();
  std::vector<float> origin_w(3 * n), dir_w(3 * n);
  std::vector<Eigen::Vector3d> dir_w_d(n);
  for (std::size_t i = 0; i < n; ++i) {
    dir_w_d[i] = R * rays[i].dir_s;
    for (int k = 0; k < 3; ++k) {
      origin_w[3 * i + k] = static_cast<float>(options.p_w_sensor_m[k]);
      dir_w[3 * i + k] = static_cast<float>(dir_w_d[i][k]);
    }
  }
  const float inf = std::numeric_limits<float>::infinity();
  const int repeats = std::max(1, options.repeats);
  LidarBenchResult res;
  res.n_rays = n;

  // Embree packets
  std::vector<float> t16, cos16;
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    cast_rays_packets(scene, origin_w, dir_w, pattern.packet_stride(), inf, 1, t16, cos16);
    best = std::min(best, seconds_since(t0));
  }
  res.embree16_mrays_s = n / best * 1e-6;

  // Embree single rays
  std::vector<float> t1(n);
  best = std::numeric_limits<double>::infinity();
  {
    const FpModeGuard fp_mode;
    for (int r = 0; r < repeats; ++r) {
      const auto t0 = Clock::now();
      for (std::size_t i = 0; i < n; ++i) t1[i] = scene.intersect(options.p_w_sensor_m, dir_w_d[i]).t_m;
      best = std::min(best, seconds_since(t0));
    }
  }
  res.embree1_mrays_s = n / best * 1e-6;

  // the whole simulated sweep from a static truth at the same sensor pose (identity mounting)
  {
    TruthTrajectory truth;
    Eigen::Matrix3d C_ned_enu;
    C_ned_enu << 0, 1, 0, 1, 0, 0, 0, 0, -1;
    for (double t : {0.0, 10.0}) {
      TruthSample ts;
      ts.t_s = t;
      ts.p_n_m = ned_from_enu(options.p_w_sensor_m);
      ts.q_n_b = Eigen::Quaterniond(C_ned_enu * R).normalized();
      truth.samples.push_back(ts);
    }
    LidarOptions lo = options.lidar;
    lo.num_threads = 1;
    LidarScan without, with;
    const double t_static = best_scan_seconds(LidarSimulator(scene, lo, Mounting{}), truth, repeats, without);
    res.full_scan_mrays_s = n / t_static * 1e-6;
    if (options.moving_objects > 0) {
      const LidarSimulator moving(scene, lo, Mounting{}, bench_moving_objects(options.p_w_sensor_m, options.moving_objects));
      const double t_moving = best_scan_seconds(moving, truth, repeats, with);
      res.full_scan_moving_mrays_s = n / t_moving * 1e-6;
      res.moving_cost_ratio = t_moving / t_static;
      // same rays and draws: a return of a ray (time, ring) that differs came from an object
      std::map<std::pair<float, int>, float> static_range;
      for (const LidarPoint& p : without.points) static_range[{p.t_offset_s, p.ring}] = p.range_m;
      std::size_t moved = 0;
      for (const LidarPoint& p : with.points) {
        const auto it = static_range.find({p.t_offset_s, p.ring});
        moved += it == static_range.end() || it->second != p.range_m;
      }
      res.moving_points_fraction = with.points.empty() ? 0.0 : static_cast<double>(moved) / with.points.size();
    }
  }

  // mj_ray on the same rays (double precision, bodyexclude as given)
  const std::size_t n_mj = options.mj_ray_all_rays ? n : std::min<std::size_t>(n, 20000);
  std::vector<double> tm(n_mj);
  const auto t0 = Clock::now();
  for (std::size_t i = 0; i < n_mj; ++i) {
    // mj_ray's bodyexclude skips one body; the rest of the vehicle subtree is skipped by
    // re-casting from just past a hit on it, so both casters ignore the same geoms
    Eigen::Vector3d p = options.p_w_sensor_m;
    double travelled = 0.0;
    tm[i] = -1.0;
    for (int pass = 0; pass < 16; ++pass) {
      int geomid = -1;
      const double t = mj_ray(m, d, p.data(), dir_w_d[i].data(), nullptr, 1, options.mj_body_exclude, &geomid);
      if (t < 0.0) break;
      if (options.mj_body_exclude < 0 || !body_in_subtree(m, m->geom_bodyid[geomid], options.mj_body_exclude)) {
        tm[i] = travelled + t;
        break;
      }
      travelled += t + 1e-6;
      p = options.p_w_sensor_m + travelled * dir_w_d[i];
    }
  }
  res.mjray_mrays_s = n_mj / seconds_since(t0) * 1e-6;
  res.ratio_embree16_over_mjray = res.embree16_mrays_s / res.mjray_mrays_s;

  for (std::size_t i = 0; i < n_mj; ++i) {
    const bool hit_e = std::isfinite(t16[i]);
    const bool hit_m = tm[i] >= 0.0;
    res.n_hits_embree += hit_e;
    res.n_hits_mjray += hit_m;
    if (hit_e != hit_m) {
      ++res.n_hit_miss_disagreements;
    } else if (hit_e) {
      res.max_abs_distance_diff_m = std::max(res.max_abs_distance_diff_m, std::abs(t16[i] - tm[i]));
    }
  }
  return res;
}

std::vector<DynamicObject> bench_moving_objects(const Eigen::Vector3d& p_w_sensor, int count) {
  std::vector<DynamicObjectOptions> objects;
  for (int i = 0; i < count; ++i) {
    const double frac = std::fmod(0.618034 * i, 1.0);
    const double bearing = 2.0 * kPi * i / count + 0.3;
    const double dist = 8.0 + 30.0 * frac;
    const Eigen::Vector2d centre = p_w_sensor.head<2>() + dist * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
    const Eigen::Vector2d across(-std::sin(bearing), std::cos(bearing));
    DynamicObjectOptions o;
    o.waypoints = {centre - 15.0 * across, centre + 15.0 * across};
    o.start_offset_m = 15.0;  // at the centre at t = 0
    if (i % 3 == 2) {
      o.kind = "cylinder";
      o.size_m = {0.5, 0.5, 1.75};
      o.speed_mps = 1.4;
      o.label = "pedestrian";
    } else {
      o.speed_mps = 4.0 + 6.0 * frac;
      o.label = "car";
    }
    objects.push_back(o);
  }
  return make_dynamic_objects(objects);
}

}  // namespace winta::sim

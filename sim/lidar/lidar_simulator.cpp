#include "sim/lidar/lidar_simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "core/random.h"
#include "core/rotation.h"
#include "sim/lidar/dynamic_scene.h"
#include "sim/lidar/rotate3.h"

namespace winta::sim {
namespace {

// C_w_n: NED -> ENU (a symmetric permutation with a sign flip).
Eigen::Matrix3d C_enu_ned() {
  Eigen::Matrix3d C;
  C << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  return C;
}

// Sensor poses at the rays' times: exact truth interpolation at knots spaced `spacing_s`, and
// linear in position and in the rotation MATRIX between knots (or exact at every distinct time
// when spacing_s == 0). Over a knot interval the rotation changes by delta = |omega| * spacing
// (3e-4 rad at 1.5 rad/s and 0.2 ms), so the matrix lerp leaves the rotation orthonormal to
// O(delta^2 / 8) ~ 1e-8: far below float ray precision, and it saves a slerp per Livox ray.
struct PoseRt {
  Eigen::Vector3d p_w_s = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_w_s = Eigen::Matrix3d::Zero();
};

class PoseSampler {
 public:
  PoseSampler(const TruthTrajectory& truth, const Mounting& mounting, double t_start_s, double span_s, double spacing_s)
      : truth_(truth), mounting_(mounting), t_start_(t_start_s), spacing_(spacing_s) {
    if (spacing_ > 0.0) {
      const int n = static_cast<int>(std::ceil(span_s / spacing_)) + 2;
      knots_.reserve(n);
      for (int k = 0; k < n; ++k) knots_.push_back({exact(t_start_ + k * spacing_), PoseRt{}});
      // the differences to the next knot once per knot, not once per ray (same bits: b - a is
      // what the lerp computed every time)
      for (int k = 0; k + 1 < n; ++k) {
        knots_[k].delta.p_w_s = knots_[k + 1].pose.p_w_s - knots_[k].pose.p_w_s;
        knots_[k].delta.R_w_s = knots_[k + 1].pose.R_w_s - knots_[k].pose.R_w_s;
      }
    }
  }

  // Linear between knots (false: exact truth at every time, spacing_s == 0).
  bool interpolates() const { return spacing_ > 0.0; }

  PoseRt at(double t_offset_s) const {
    if (!interpolates()) return exact(t_start_ + t_offset_s);
    const Lerp l = locate(t_offset_s);
    return {l.knot->pose.p_w_s + l.f * l.knot->delta.p_w_s, l.knot->pose.R_w_s + l.f * l.knot->delta.R_w_s};
  }

  // The ray from the pose at t_offset_s (interpolates() only), the matrix never formed in memory:
  // the same numbers as at() followed by R * dir_s.
  void cast_ray(double t_offset_s, const Eigen::Vector3d& dir_s, Eigen::Vector3d& origin_w, Eigen::Vector3d& dir_w) const {
    const Lerp l = locate(t_offset_s);
    origin_w = l.knot->pose.p_w_s + l.f * l.knot->delta.p_w_s;
    dir_w = rotate3_lerped(l.knot->pose.R_w_s, l.knot->delta.R_w_s, l.f, dir_s);
  }

 private:
  struct Knot {
    PoseRt pose;
    PoseRt delta;  // next knot's pose minus this one (zero at the last knot)
  };
  struct Lerp {
    const Knot* knot;
    double f;  // fraction of the way to the next knot
  };

  Lerp locate(double t_offset_s) const {
    const double u = std::max(0.0, t_offset_s) / spacing_;
    const std::size_t k = std::min(static_cast<std::size_t>(u), knots_.size() - 2);
    return {&knots_[k], u - static_cast<double>(k)};
  }

  PoseRt exact(double t_s) const {
    const SensorPoseW pose = sensor_pose_w(truth_.interpolate(t_s), mounting_);
    return {pose.p_w_s, pose.q_w_s.toRotationMatrix()};
  }

  const TruthTrajectory& truth_;
  const Mounting& mounting_;
  double t_start_;
  double spacing_;
  std::vector<Knot> knots_;
};

// Unit vectors e1, e2 completing d to an orthonormal basis.
void orthonormal_basis(const Eigen::Vector3d& d, Eigen::Vector3d& e1, Eigen::Vector3d& e2) {
  const Eigen::Vector3d a = std::abs(d.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  e1 = d.cross(a).normalized();
  e2 = d.cross(e1);
}

// Beam divergence: `dir` tilted by r = half_angle * sqrt(u1) (uniform over the cone's disc)
// towards the azimuth phi = 2 pi u2 around it.
Eigen::Vector3d jittered_direction(const Eigen::Vector3d& dir, double half_angle_rad, double u1, double u2) {
  const double r = half_angle_rad * std::sqrt(u1);
  const double phi = 2.0 * kPi * u2;
  Eigen::Vector3d e1, e2;
  orthonormal_basis(dir, e1, e2);
  return (dir + std::tan(r) * (std::cos(phi) * e1 + std::sin(phi) * e2)).normalized();
}

// Rays per block of the sweep pipeline (pattern -> cast directions -> Embree -> measurement):
// a whole number of packet blocks (16 * stride rays, so the packets are the same as for the
// whole sweep at once) of about 2 k rays. Their buffers (~130 kB) stay in the L2 cache between
// the stages; the whole Mid-360 sweep at once is ~2 MB, streamed through memory stage by stage.
std::size_t pipeline_block_rays(int stride) {
  const std::size_t packet_block = 16u * static_cast<std::size_t>(stride);
  return packet_block * std::max<std::size_t>(1, 2048 / packet_block);
}

// Cast origin and direction in w (float, xyz interleaved) of rays[0, m): the sensor pose at
// each ray's own time; jitter_u (2 uniforms per ray) tilts the beam when not null.
void cast_directions(const PoseSampler& poses, const ScanRay* rays, std::size_t m, const double* jitter_u,
                     double half_div, float* origin_w, float* dir_w) {
  const auto store = [&](std::size_t i, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
    for (int k = 0; k < 3; ++k) {
      origin_w[3 * i + k] = static_cast<float>(o[k]);
      dir_w[3 * i + k] = static_cast<float>(d[k]);
    }
  };
  const auto cast_dir_s = [&](std::size_t i) {
    return jitter_u ? jittered_direction(rays[i].dir_s, half_div, jitter_u[2 * i], jitter_u[2 * i + 1]) : rays[i].dir_s;
  };
  for (std::size_t i = 0; i < m;) {
    // rays fired at the same time share one pose (spinning: a column; Livox: a single ray)
    const double t = rays[i].t_offset_s;
    std::size_t end = i + 1;
    while (end < m && rays[end].t_offset_s == t) ++end;
    if (end == i + 1 && poses.interpolates()) {  // Livox: a pose per ray, kept in registers
      Eigen::Vector3d o, d;
      poses.cast_ray(t, cast_dir_s(i), o, d);
      store(i++, o, d);
      continue;
    }
    const PoseRt pose = poses.at(t);
    for (; i < end; ++i) store(i, pose.p_w_s, rotate3(pose.R_w_s, cast_dir_s(i)));
  }
}

// The reported point: measured range r along the nominal (encoder) direction, in the sensor
// frame at the ray's own time.
LidarPoint make_point(const ScanRay& ray, double r, float cos_incidence) {
  const Eigen::Vector3d p_s = r * ray.dir_s;
  LidarPoint pt;
  pt.x_m = static_cast<float>(p_s.x());
  pt.y_m = static_cast<float>(p_s.y());
  pt.z_m = static_cast<float>(p_s.z());
  pt.t_offset_s = static_cast<float>(ray.t_offset_s);
  pt.range_m = static_cast<float>(r);
  pt.intensity = std::min(1.0f, cos_incidence);
  pt.ring = ray.ring;
  return pt;
}

// The packet again against the moving objects, straight after its static cast: tfar already
// holds each lane's static hit (or the max range), so only a nearer object replaces it.
void cast_moving_packet(const MovingObjectsCast& moving, std::size_t first, int stride, const int* valid,
                        RTCRayHit16& rh, float* t_hit, float* cos_incidence) {
  float reach = 0.0f;
  for (int j = 0; j < 16; ++j) {
    if (valid[j] == 0) continue;
    reach = std::max(reach, rh.ray.tfar[j]);
    rh.hit.geomID[j] = RTC_INVALID_GEOMETRY_ID;
    rh.ray.id[j] = static_cast<unsigned>(first + static_cast<std::size_t>(j) * stride);  // index into t_s
  }
  if (reach < moving.nearest_m) return;  // every ray ends before any object could begin
  moving.scene->intersect16(valid, rh, moving.t_s);
  for (int j = 0; j < 16; ++j) {
    if (valid[j] == 0 || rh.hit.geomID[j] == RTC_INVALID_GEOMETRY_ID) continue;
    const std::size_t i = first + static_cast<std::size_t>(j) * stride;
    const float nx = rh.hit.Ng_x[j], ny = rh.hit.Ng_y[j], nz = rh.hit.Ng_z[j];
    t_hit[i] = rh.ray.tfar[j];
    cos_incidence[i] = std::abs(rh.ray.dir_x[j] * nx + rh.ray.dir_y[j] * ny + rh.ray.dir_z[j] * nz) /
                       std::sqrt(nx * nx + ny * ny + nz * nz);
  }
}

// Bounding box of n ray origins (3 n floats).
void origin_box(const float* origin_w, std::size_t n, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  hi = -lo;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d o(origin_w[3 * i], origin_w[3 * i + 1], origin_w[3 * i + 2]);
    lo = lo.cwiseMin(o);
    hi = hi.cwiseMax(o);
  }
}

}  // namespace

SensorPoseW sensor_pose_w(const TruthSample& truth_b, const Mounting& mounting) {
  // T_n_lidar = T_n_b * T_b_lidar, then n (NED) -> w (ENU); the sensor frame itself is kept.
  const Eigen::Matrix3d R_n_b = truth_b.q_n_b.toRotationMatrix();
  const Eigen::Vector3d p_n_s = truth_b.p_n_m + R_n_b * mounting.p_b_lidar_m;
  const Eigen::Matrix3d R_n_s = R_n_b * mounting.q_b_lidar.toRotationMatrix();
  SensorPoseW pose;
  pose.p_w_s = enu_from_ned(p_n_s);
  pose.q_w_s = Eigen::Quaterniond(C_enu_ned() * R_n_s).normalized();
  return pose;
}

LidarSimulator::LidarSimulator(const EmbreeScene& scene, const LidarOptions& options, const Mounting& mounting,
                               std::vector<DynamicObject> moving_objects)
    : scene_(scene), options_(options), mounting_(mounting), pattern_(options), moving_objects_(std::move(moving_objects)) {}

void cast_rays_packets(const EmbreeScene& scene, const float* origin_w, const float* dir_w, std::size_t n, int stride,
                       float tfar, int num_threads, float* t_hit, float* cos_incidence,
                       const MovingObjectsCast* moving) {
  std::fill(t_hit, t_hit + n, std::numeric_limits<float>::infinity());
  std::fill(cos_incidence, cos_incidence + n, 0.0f);
  if (n == 0) return;
  const std::size_t block = 16u * static_cast<std::size_t>(stride);
  const std::size_t n_blocks = (n + block - 1) / block;
  const long n_packets = static_cast<long>(n_blocks * static_cast<std::size_t>(stride));
#pragma omp parallel num_threads(num_threads) if (num_threads > 1)
  {
    const FpModeGuard fp_mode;  // FTZ/DAZ per thread, restored afterwards
    RTCRayHit16 rh;
    alignas(64) int valid[16];
    for (int j = 0; j < 16; ++j) {  // fields that never change between packets
      rh.ray.tnear[j] = 0.0f;
      rh.ray.time[j] = 0.0f;
      rh.ray.mask[j] = 0xFFFFFFFFu;
      rh.ray.id[j] = static_cast<unsigned>(j);
      rh.ray.flags[j] = 0;
    }
#pragma omp for schedule(static)
    for (long p = 0; p < n_packets; ++p) {
      const std::size_t first = static_cast<std::size_t>(p / stride) * block + static_cast<std::size_t>(p % stride);
      for (int j = 0; j < 16; ++j) {
        const std::size_t i = std::min(first + static_cast<std::size_t>(j) * stride, n - 1);
        valid[j] = first + static_cast<std::size_t>(j) * stride < n ? -1 : 0;
        rh.ray.org_x[j] = origin_w[3 * i];
        rh.ray.org_y[j] = origin_w[3 * i + 1];
        rh.ray.org_z[j] = origin_w[3 * i + 2];
        rh.ray.dir_x[j] = dir_w[3 * i];
        rh.ray.dir_y[j] = dir_w[3 * i + 1];
        rh.ray.dir_z[j] = dir_w[3 * i + 2];
        rh.ray.tfar[j] = tfar;  // reset before every cast
        rh.hit.geomID[j] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][j] = RTC_INVALID_GEOMETRY_ID;
      }
      scene.intersect16_raw(valid, rh);
      for (int j = 0; j < 16; ++j) {
        if (valid[j] == 0 || rh.hit.geomID[j] == RTC_INVALID_GEOMETRY_ID) continue;
        const std::size_t i = first + static_cast<std::size_t>(j) * stride;
        const float nx = rh.hit.Ng_x[j], ny = rh.hit.Ng_y[j], nz = rh.hit.Ng_z[j];
        const float dot = rh.ray.dir_x[j] * nx + rh.ray.dir_y[j] * ny + rh.ray.dir_z[j] * nz;
        t_hit[i] = rh.ray.tfar[j];
        cos_incidence[i] = std::abs(dot) / std::sqrt(nx * nx + ny * ny + nz * nz);
      }
      if (moving) cast_moving_packet(*moving, first, stride, valid, rh, t_hit, cos_incidence);
    }
  }
}

void cast_rays_packets(const EmbreeScene& scene, const std::vector<float>& origin_w, const std::vector<float>& dir_w,
                       int stride, float tfar, int num_threads, std::vector<float>& t_hit,
                       std::vector<float>& cos_incidence) {
  const std::size_t n = origin_w.size() / 3;
  t_hit.resize(n);
  cos_incidence.resize(n);
  cast_rays_packets(scene, origin_w.data(), dir_w.data(), n, stride, tfar, num_threads, t_hit.data(), cos_incidence.data());
}

LidarScan LidarSimulator::scan(const TruthTrajectory& truth, double t_start_s, std::uint64_t run_seed,
                               std::uint64_t scan_index) const {
  if (truth.empty()) throw std::invalid_argument("LidarSimulator::scan: empty truth");
  LidarScan out;
  out.t_start_s = t_start_s;
  out.t_end_s = t_start_s + pattern_.period_s();

  ScanPattern::Sweep sweep = pattern_.sweep(t_start_s);
  const std::size_t n = sweep.size();
  Rng rng(run_seed, RandomStream::Lidar, scan_index);

  // The stream: first the beam-divergence draws (two per ray, in ray order), then the
  // measurement draws (two per ray, in ray order). The divergence draws are taken up front so
  // that the rest runs block by block.
  const double half_div = 0.5 * options_.beam_divergence_rad;
  std::vector<double> jitter_u(half_div > 0.0 ? 2 * n : 0);
  for (double& u : jitter_u) u = rng.uniform();
  // The measurement stream continues in a local copy whose address never escapes, so the
  // generator state can stay in registers; `rng` itself went through calls (constructor),
  // which kept the state in memory and put a store and a reload on every draw's dependency chain.
  Rng noise_rng = rng;

  const PoseSampler poses(truth, mounting_, t_start_s, pattern_.period_s(), options_.pose_knot_spacing_s);
  const int stride = pattern_.packet_stride();
  const float tfar = static_cast<float>(options_.effective_max_range_m());
  const double cos_cutoff = std::cos(options_.grazing_cutoff_deg * kDegToRad);
  const bool grazing_cutoff_on = options_.grazing_cutoff_deg < 90.0;
  const double min_range = options_.min_range_m, dropout = options_.dropout_probability;
  const double sigma = options_.range_sigma_m;
  const std::size_t block = pipeline_block_rays(stride);
  std::vector<ScanRay> rays;
  std::vector<float> origin_w(3 * block), dir_w(3 * block), t_hit(block), cos_inc(block);
  // moving objects: their bounds over this sweep, and each ray's firing time on the truth's clock
  std::unique_ptr<DynamicSweepScene> moving;
  if (!moving_objects_.empty())
    moving = std::make_unique<DynamicSweepScene>(scene_.device(), moving_objects_, t_start_s, out.t_end_s);
  std::vector<double> t_fire(moving ? block : 0);
  out.points.reserve(n);
  for (std::size_t b0 = 0; b0 < n; b0 += block) {
    // 0) the block's rays from the scan pattern
    sweep.next(block, rays);
    const std::size_t m = rays.size();
    const ScanRay* rb = rays.data();
    // 1) each ray's cast direction from the sensor pose at its own time, in w
    cast_directions(poses, rb, m, jitter_u.empty() ? nullptr : jitter_u.data() + 2 * b0, half_div, origin_w.data(),
                    dir_w.data());
    // 2) cast in coherent packets
    //    (and the moving objects at each ray's own time, where nearer than the static hit)
    MovingObjectsCast moving_cast;
    if (moving) {
      for (std::size_t i = 0; i < m; ++i) t_fire[i] = t_start_s + rb[i].t_offset_s;
      Eigen::Vector3d lo, hi;
      origin_box(origin_w.data(), m, lo, hi);
      moving_cast = {moving.get(), t_fire.data(), static_cast<float>(moving->nearest_m(lo, hi) * (1.0 - 1e-5))};
    }
    cast_rays_packets(scene_, origin_w.data(), dir_w.data(), m, stride, tfar, options_.num_threads, t_hit.data(),
                      cos_inc.data(), moving ? &moving_cast : nullptr);
    // 3) measurement model, sequential in ray order (two draws per ray, hit or not)
    for (std::size_t i = 0; i < m; ++i) {
      const double u_drop = noise_rng.uniform();
      if (!std::isfinite(t_hit[i])) {  // a miss still consumes its range-noise draw
        noise_rng.skip_normal();
        continue;
      }
      const double noise = noise_rng.normal();
      const double r_true = t_hit[i];
      if (r_true < min_range) continue;
      if (grazing_cutoff_on && cos_inc[i] < cos_cutoff) continue;
      if (u_drop < dropout) continue;
      const double r = r_true + sigma * noise;
      if (r <= 0.0) continue;
      out.points.push_back(make_point(rb[i], r, cos_inc[i]));
    }
  }
  return out;
}

}  // namespace winta::sim

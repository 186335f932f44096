#include "synthetic_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/random.h"
#include "core/rotation.h"

namespace winta::test {

double BoxWorld::raycast(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Box& b : boxes) {
    double tn = -std::numeric_limits<double>::infinity(), tf = std::numeric_limits<double>::infinity();
    bool miss = false;
    for (int a = 0; a < 3; ++a) {
      if (std::abs(d(a)) < 1e-12) {
        if (o(a) < b.lo(a) || o(a) > b.hi(a)) miss = true;
        continue;
      }
      double t1 = (b.lo(a) - o(a)) / d(a), t2 = (b.hi(a) - o(a)) / d(a);
      if (t1 > t2) std::swap(t1, t2);
      tn = std::max(tn, t1);
      tf = std::min(tf, t2);
    }
    if (miss || tn > tf) continue;
    const double t = b.inside ? tf : tn;
    if (t > 1e-6 && t < best) best = t;
  }
  return std::isfinite(best) ? best : -1.0;
}

BoxWorld structured_room() {
  BoxWorld w;
  w.boxes.push_back({{-30, -30, -9}, {50, 30, 1.2}, true});
  // Pillars and blocks of varied sizes break the symmetry along every axis.
  const double xs[] = {-20, -8, 5, 17, 30, 42};
  const double ys[] = {-22, 22};
  for (double x : xs)
    for (double y : ys) w.boxes.push_back({{x, y, -6}, {x + 1.5, y + 2.0, 1.2}, false});
  w.boxes.push_back({{8, -12, -2.5}, {14, -9, 1.2}, false});
  w.boxes.push_back({{-15, 6, -4}, {-11, 12, 1.2}, false});
  w.boxes.push_back({{25, 8, -3}, {28, 15, 1.2}, false});
  w.boxes.push_back({{36, -14, -5}, {40, -10, 1.2}, false});
  return w;
}

BoxWorld open_field() {
  BoxWorld w;
  w.boxes.push_back({{-1e4, -1e4, -1e4}, {1e4, 1e4, 1.2}, true});
  return w;
}

namespace {
double smoothstep(double u) { return u <= 0 ? 0 : (u >= 1 ? 1 : u * u * (3 - 2 * u)); }
}  // namespace

double PlanarMotion::speed(double t) const {
  if (start_accel_mps2 > 0) return std::clamp(start_accel_mps2 * t, 0.0, v_max_mps);
  return v_max_mps * smoothstep((t - t_move_s) / t_ramp_s);
}
double PlanarMotion::accel(double t) const {
  if (start_accel_mps2 > 0) return (t > 0 && start_accel_mps2 * t < v_max_mps) ? start_accel_mps2 : 0.0;
  const double u = (t - t_move_s) / t_ramp_s;
  return (u <= 0 || u >= 1) ? 0.0 : v_max_mps * 6.0 * u * (1 - u) / t_ramp_s;
}
double PlanarMotion::distance(double t) const {
  if (start_accel_mps2 > 0) {
    const double t_full = v_max_mps / start_accel_mps2;
    if (t <= 0) return 0.0;
    return t < t_full ? 0.5 * start_accel_mps2 * t * t : 0.5 * v_max_mps * t_full + v_max_mps * (t - t_full);
  }
  const double u = (t - t_move_s) / t_ramp_s;
  if (u <= 0) return 0.0;
  if (u < 1) return v_max_mps * t_ramp_s * (u * u * u - 0.5 * u * u * u * u);
  return v_max_mps * t_ramp_s * 0.5 + v_max_mps * (t - t_move_s - t_ramp_s);
}
Eigen::Matrix3d PlanarMotion::R_l_b(double t) const {
  return Eigen::AngleAxisd(yaw(t), Eigen::Vector3d::UnitZ()).toRotationMatrix();
}
Eigen::Vector3d PlanarMotion::v_l_mps(double t) const {
  const double y = yaw(t);
  return speed(t) * Eigen::Vector3d(std::cos(y), std::sin(y), 0.0);
}

void PlanarMotion::build_table() {
  const double h = 1e-3;
  const int n = static_cast<int>(t_table_end_s / h) + 2;
  table_t_.resize(n);
  table_p_.resize(n);
  table_p_[0].setZero();
  for (int k = 0; k < n; ++k) table_t_[k] = k * h;
  for (int k = 1; k < n; ++k) {
    const double a = table_t_[k - 1], b = table_t_[k];
    table_p_[k] = table_p_[k - 1] + h / 6.0 * (v_l_mps(a) + 4.0 * v_l_mps(0.5 * (a + b)) + v_l_mps(b));
  }
}

Eigen::Vector3d PlanarMotion::p_l_m(double t) const {
  const double h = 1e-3;
  t = std::clamp(t, 0.0, table_t_.back());
  const int k = std::min(static_cast<int>(t / h), static_cast<int>(table_t_.size()) - 2);
  const double t0 = table_t_[k], s = (t - t0) / h;
  // Cubic Hermite with the exact velocities.
  const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
  const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
  return h00 * table_p_[k] + h10 * h * v_l_mps(t0) + h01 * table_p_[k + 1] + h11 * h * v_l_mps(t0 + h);
}

winta::ImuSample imu_increment(const PlanarMotion& m, double t0, double t1, double g) {
  winta::ImuSample s;
  s.t_s = t1;
  s.dt_s = t1 - t0;
  s.dtheta_b_rad = Eigen::Vector3d(0, 0, m.curvature_1pm * (m.distance(t1) - m.distance(t0)));
  // Body specific force (FRD, level): (dv/dt, curvature v^2, -g).
  const int n = 16;
  const double h = (t1 - t0) / n;
  double int_v2 = 0;
  for (int i = 0; i <= n; ++i) {
    const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    const double v = m.speed(t0 + i * h);
    int_v2 += w * v * v;
  }
  int_v2 *= h / 3.0;
  s.dvel_b_mps = Eigen::Vector3d(m.speed(t1) - m.speed(t0), m.curvature_1pm * int_v2, -g * s.dt_s);
  return s;
}

std::vector<winta::ImuSample> imu_stream(const PlanarMotion& m, double t_end_s, double rate_hz) {
  std::vector<winta::ImuSample> out;
  const int n = static_cast<int>(std::floor(t_end_s * rate_hz + 1e-9));
  for (int k = 1; k <= n; ++k) out.push_back(imu_increment(m, (k - 1) / rate_hz, k / rate_hz));
  return out;
}

namespace {
template <typename F>
void for_each_ray(const SpinningLidar& L, double t_start, F&& f) {
  for (int c = 0; c < L.columns; ++c) {
    const double az = 2.0 * kPi * c / L.columns;
    const double t_off = L.period_s * c / L.columns;
    for (int b = 0; b < L.beams; ++b) {
      const double el = (L.elev_lo_deg + (L.elev_hi_deg - L.elev_lo_deg) * b / std::max(1, L.beams - 1)) * kDegToRad;
      const Eigen::Vector3d d_L(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      f(t_start + t_off, t_off, b, d_L);
    }
  }
}
}  // namespace

winta::LidarScan synth_scan(const BoxWorld& world, const SpinningLidar& L, const winta::Mounting& mt,
                            const PlanarMotion& m, double t_start_s, unsigned seed) {
  winta::LidarScan scan;
  scan.t_start_s = t_start_s;
  scan.t_end_s = t_start_s + L.period_s;
  winta::Rng rng(seed);
  const Eigen::Matrix3d R_b_L = mt.q_b_lidar.toRotationMatrix();
  for_each_ray(L, t_start_s, [&](double t, double t_off, int beam, const Eigen::Vector3d& d_L) {
    const Eigen::Matrix3d R = m.R_l_b(t) * R_b_L;
    const Eigen::Vector3d o = m.p_l_m(t) + m.R_l_b(t) * mt.p_b_lidar_m;
    const double r = world.raycast(o, R * d_L);
    if (r <= 0 || r > L.max_range_m) return;
    const double rn = r + (L.range_sigma_m > 0 ? rng.normal(0.0, L.range_sigma_m) : 0.0);
    winta::LidarPoint p;
    p.x_m = static_cast<float>(rn * d_L.x());
    p.y_m = static_cast<float>(rn * d_L.y());
    p.z_m = static_cast<float>(rn * d_L.z());
    p.t_offset_s = static_cast<float>(t_off);
    p.range_m = static_cast<float>(rn);
    p.ring = static_cast<std::uint16_t>(beam);
    scan.points.push_back(p);
  });
  return scan;
}

std::vector<Eigen::Vector3d> synth_scan_hits_l(const BoxWorld& world, const SpinningLidar& L, const winta::Mounting& mt,
                                               const PlanarMotion& m, double t_start_s) {
  std::vector<Eigen::Vector3d> hits;
  const Eigen::Matrix3d R_b_L = mt.q_b_lidar.toRotationMatrix();
  for_each_ray(L, t_start_s, [&](double t, double, int, const Eigen::Vector3d& d_L) {
    const Eigen::Matrix3d R = m.R_l_b(t) * R_b_L;
    const Eigen::Vector3d o = m.p_l_m(t) + m.R_l_b(t) * mt.p_b_lidar_m;
    const double r = world.raycast(o, R * d_L);
    if (r <= 0 || r > L.max_range_m) return;
    hits.push_back(o + r * (R * d_L));
  });
  return hits;
}

winta::Mounting test_mounting() {
  winta::Mounting mt;
  mt.p_b_lidar_m = Eigen::Vector3d(0.3, 0.0, -0.5);
  // LiDAR FLU -> body FRD: 180 deg about x.
  mt.q_b_lidar = Eigen::Quaterniond(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()));
  return mt;
}

}  // namespace winta::test

#include "sim/lidar/scan_pattern.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "core/rotation.h"

namespace winta::sim {
namespace {

constexpr double kSpinColumnRateHz = 18000.0;  // Velodyne firing-cycle rate (0.2 deg at 10 Hz)
constexpr int kMid360Heads = 4;
constexpr double kMid360RotorHz = 10.0;
constexpr double kMid360ZigZagsPerRev = 40.618034;
constexpr double kGoldenFraction = 0.618034;

// Fractional part of f * t computed so that large absolute times keep their precision.
double phase(double f_hz, double t_s) {
  const double x = f_hz * t_s;
  return x - std::floor(x);
}

// Triangle wave of period 1: -1 at x = 0, +1 at x = 0.5.
double triangle(double x) {
  const double f = x - std::floor(x);
  return f < 0.5 ? -1.0 + 4.0 * f : 3.0 - 4.0 * f;
}

std::vector<double> spinning_elevations_deg(const LidarOptions& o) {
  std::vector<double> el;
  switch (o.model) {
    case LidarModel::Vlp16:
      for (int i = 0; i < 16; ++i) el.push_back(-15.0 + 2.0 * i);
      break;
    case LidarModel::Hdl32:
      for (int i = 0; i < 32; ++i) el.push_back(-30.67 + 1.3333 * i);
      break;
    case LidarModel::Os1_64:
      for (int i = 0; i < 64; ++i) el.push_back(-22.5 + 45.0 * i / 63.0);
      break;
    case LidarModel::Custom: el = o.custom_elevations_deg; break;
    default: break;
  }
  return el;
}

// cos/sin of an angle advancing by a fixed step per pulse, by complex multiplication: exact
// start values per sweep, so the drift stays ~1e-12 over a sweep and never accumulates.
struct Rotor {
  double c, s, dc, ds;
  Rotor(double angle0_rad, double step_rad)
      : c(std::cos(angle0_rad)), s(std::sin(angle0_rad)), dc(std::cos(step_rad)), ds(std::sin(step_rad)) {}
  void advance() {
    const double c1 = c * dc - s * ds;
    s = s * dc + c * ds;
    c = c1;
  }
};

// (cos, sin) of the rotor angle plus head * 90 deg (mid360 heads sit 90 deg apart): exact sign
// swaps, no table built per pulse.
struct HeadAzimuth {
  double c, s;
};
HeadAzimuth head_azimuth(const Rotor& rotor, int head) {
  switch (head) {
    case 0: return {rotor.c, rotor.s};
    case 1: return {-rotor.s, rotor.c};
    case 2: return {-rotor.c, -rotor.s};
    default: return {rotor.s, -rotor.c};
  }
}

// First index i with i / rate >= t (the first Livox point of a sweep starting at t).
std::int64_t first_point_index(double t_s, double rate_hz) {
  return static_cast<std::int64_t>(std::ceil(t_s * rate_hz - 1e-9));
}

}  // namespace

ScanPattern::ScanPattern(const LidarOptions& options) : options_(options) {
  if (const auto bad = options.validate(); !bad.empty()) {
    throw std::invalid_argument("LidarOptions: " + bad.front());
  }
  spinning_ = options.model != LidarModel::Mid70 && options.model != LidarModel::Mid360;
  if (!spinning_) {
    num_rings_ = options.model == LidarModel::Mid360 ? kMid360Heads : 1;
    return;
  }
  const std::vector<double> el_deg = spinning_elevations_deg(options);
  std::vector<std::size_t> order(el_deg.size());
  std::iota(order.begin(), order.end(), 0);
  // custom tables keep their given ring numbers; built-in tables are already ascending
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return el_deg[a] < el_deg[b]; });
  for (std::size_t k : order) {
    elevations_rad_.push_back(el_deg[k] * kDegToRad);
    beam_rings_.push_back(static_cast<std::uint16_t>(k));
  }
  num_rings_ = static_cast<int>(elevations_rad_.size());
  switch (options.model) {
    case LidarModel::Os1_64: columns_ = options.os1_columns; break;
    case LidarModel::Custom: columns_ = static_cast<int>(std::lround(360.0 / options.custom_azimuth_step_deg)); break;
    default: columns_ = static_cast<int>(std::lround(kSpinColumnRateHz / options.scan_rate_hz)); break;
  }
  columns_ = std::max(columns_, 1);
  for (double e : elevations_rad_) {
    cos_el_.push_back(std::cos(e));
    sin_el_.push_back(std::sin(e));
  }
  for (int c = 0; c < columns_; ++c) {
    const double az = kPi - 2.0 * kPi * c / columns_;
    cos_az_.push_back(std::cos(az));
    sin_az_.push_back(std::sin(az));
  }
}

std::size_t ScanPattern::nominal_rays_per_scan() const {
  if (spinning_) return static_cast<std::size_t>(columns_) * num_rings_;
  return static_cast<std::size_t>(std::lround(options_.effective_point_rate_hz() * period_s()));
}

double ScanPattern::mid70_half_fov_rad() const {
  return (options_.risley_deflection1_deg + options_.risley_deflection2_deg) * kDegToRad;
}

void ScanPattern::generate(double t_start_s, std::vector<ScanRay>& rays) const {
  rays.clear();
  if (spinning_) {
    generate_spinning(rays);
  } else if (options_.model == LidarModel::Mid70) {
    generate_mid70(t_start_s, rays);
  } else {
    generate_mid360(t_start_s, rays);
  }
}

void ScanPattern::generate_spinning(std::vector<ScanRay>& rays) const {
  // reserve + emplace_back rather than resize: resize would first construct every ray (an
  // extra pass over ~1 MB per sweep) only to overwrite it. The fields are written in place: a
  // whole ScanRay built on the stack and copied stalled on store-to-load forwarding.
  rays.reserve(static_cast<std::size_t>(columns_) * num_rings_);
  const double dt_col = period_s() / columns_;
  for (int c = 0; c < columns_; ++c) {
    const double t = c * dt_col;
    for (int b = 0; b < num_rings_; ++b) {
      ScanRay& r = rays.emplace_back();
      r.t_offset_s = t;
      r.dir_s = {cos_el_[b] * cos_az_[c], cos_el_[b] * sin_az_[c], sin_el_[b]};
      r.ring = beam_rings_[b];
    }
  }
}

void ScanPattern::generate_mid70(double t_start_s, std::vector<ScanRay>& rays) const {
  const double rate = options_.effective_point_rate_hz();
  const std::int64_t i0 = first_point_index(t_start_s, rate);
  const std::int64_t i1 = first_point_index(t_start_s + period_s(), rate);
  const double d1 = options_.risley_deflection1_deg * kDegToRad;
  const double d2 = options_.risley_deflection2_deg * kDegToRad;
  const double t0 = static_cast<double>(i0) / rate;
  // rotor angles theta_k = 2 pi f_k t, advanced pulse by pulse
  Rotor rot1(2.0 * kPi * phase(options_.risley_rate1_hz, t0), 2.0 * kPi * options_.risley_rate1_hz / rate);
  Rotor rot2(2.0 * kPi * phase(options_.risley_rate2_hz, t0), 2.0 * kPi * options_.risley_rate2_hz / rate);
  const std::size_t n = static_cast<std::size_t>(std::max<std::int64_t>(0, i1 - i0));
  rays.reserve(n);
  for (std::size_t k = 0; k < n; ++k, rot1.advance(), rot2.advance()) {
    const double t = static_cast<double>(i0 + static_cast<std::int64_t>(k)) / rate;
    // Risley first-order model: the deflection vectors of the two prisms add
    const double Dy = d1 * rot1.c + d2 * rot2.c;
    const double Dz = d1 * rot1.s + d2 * rot2.s;
    const double alpha = std::sqrt(Dy * Dy + Dz * Dz);
    const double s = alpha > 1e-12 ? std::sin(alpha) / alpha : 1.0;
    ScanRay& r = rays.emplace_back();
    r.t_offset_s = std::max(0.0, t - t_start_s);
    r.dir_s = {std::cos(alpha), s * Dy, s * Dz};
    r.ring = 0;
  }
}

void ScanPattern::generate_mid360(double t_start_s, std::vector<ScanRay>& rays) const {
  const double rate = options_.effective_point_rate_hz();
  const std::int64_t i0 = first_point_index(t_start_s, rate);
  const std::int64_t i1 = first_point_index(t_start_s + period_s(), rate);
  const double z_lo = std::sin(kMid360MinElevationDeg * kDegToRad);
  const double z_hi = std::sin(kMid360MaxElevationDeg * kDegToRad);
  const double z_mid = 0.5 * (z_hi + z_lo), z_half = 0.5 * (z_hi - z_lo);
  const double f_zig = kMid360RotorHz * kMid360ZigZagsPerRev;
  const double t0 = static_cast<double>(i0) / rate;
  Rotor rotor(2.0 * kPi * phase(kMid360RotorHz, t0), 2.0 * kPi * kMid360RotorHz / rate);
  const double zig0 = phase(f_zig, t0), zig_step = f_zig / rate;
  const std::size_t n = static_cast<std::size_t>(std::max<std::int64_t>(0, i1 - i0));
  rays.reserve(n);
  // the head fires in turn: a counter instead of a 64-bit modulo per pulse
  int head = static_cast<int>(i0 % kMid360Heads);
  for (std::size_t k = 0; k < n; ++k, rotor.advance(), head = (head + 1) % kMid360Heads) {
    const double t = static_cast<double>(i0 + static_cast<std::int64_t>(k)) / rate;
    const double z = z_mid + z_half * triangle(zig0 + static_cast<double>(k) * zig_step + head * kGoldenFraction);
    const double c = std::sqrt(std::max(0.0, 1.0 - z * z));
    const HeadAzimuth az = head_azimuth(rotor, head);
    ScanRay& r = rays.emplace_back();
    r.t_offset_s = std::max(0.0, t - t_start_s);
    r.dir_s = {c * az.c, c * az.s, z};
    r.ring = static_cast<std::uint16_t>(head);
  }
}

}  // namespace winta::sim

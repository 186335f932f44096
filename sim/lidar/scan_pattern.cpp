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

using Rotor = ScanPattern::Sweep::Rotor;

Rotor make_rotor(double angle0_rad, double step_rad) {
  Rotor r;
  r.c = std::cos(angle0_rad);
  r.s = std::sin(angle0_rad);
  r.dc = std::cos(step_rad);
  r.ds = std::sin(step_rad);
  return r;
}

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
  Sweep s = sweep(t_start_s);
  s.next(s.size(), rays);
}

ScanPattern::Sweep ScanPattern::sweep(double t_start_s) const {
  Sweep s;
  s.pattern_ = this;
  s.t_start_ = t_start_s;
  if (spinning_) {
    s.n_ = static_cast<std::size_t>(columns_) * num_rings_;
    return s;
  }
  const double rate = options_.effective_point_rate_hz();
  s.i0_ = first_point_index(t_start_s, rate);
  const std::int64_t i1 = first_point_index(t_start_s + period_s(), rate);
  s.n_ = static_cast<std::size_t>(std::max<std::int64_t>(0, i1 - s.i0_));
  const double t0 = static_cast<double>(s.i0_) / rate;
  if (options_.model == LidarModel::Mid70) {
    // rotor angles theta_k = 2 pi f_k t, advanced pulse by pulse
    s.rot1_ = make_rotor(2.0 * kPi * phase(options_.risley_rate1_hz, t0), 2.0 * kPi * options_.risley_rate1_hz / rate);
    s.rot2_ = make_rotor(2.0 * kPi * phase(options_.risley_rate2_hz, t0), 2.0 * kPi * options_.risley_rate2_hz / rate);
  } else {
    const double f_zig = kMid360RotorHz * kMid360ZigZagsPerRev;
    s.rot1_ = make_rotor(2.0 * kPi * phase(kMid360RotorHz, t0), 2.0 * kPi * kMid360RotorHz / rate);
    s.zig0_ = phase(f_zig, t0);
    s.zig_step_ = f_zig / rate;
    s.head_ = static_cast<int>(s.i0_ % kMid360Heads);
  }
  return s;
}

void ScanPattern::Sweep::next(std::size_t max_rays, std::vector<ScanRay>& rays) {
  // reserve + emplace_back rather than resize: resize would first construct every ray only to
  // overwrite it. The fields are written in place: a whole ScanRay built on the stack and
  // copied stalled on store-to-load forwarding.
  rays.clear();
  const std::size_t m = std::min(max_rays, remaining());
  rays.reserve(m);
  if (pattern_->spinning_) {
    next_spinning(m, rays);
  } else if (pattern_->options_.model == LidarModel::Mid70) {
    next_mid70(m, rays);
  } else {
    next_mid360(m, rays);
  }
  k_ += m;
}

void ScanPattern::Sweep::next_spinning(std::size_t m, std::vector<ScanRay>& rays) {
  const ScanPattern& p = *pattern_;
  const double dt_col = p.period_s() / p.columns_;
  int column = column_, beam = beam_;
  for (std::size_t j = 0; j < m; ++j) {
    ScanRay& r = rays.emplace_back();
    r.t_offset_s = column * dt_col;
    r.dir_s = {p.cos_el_[beam] * p.cos_az_[column], p.cos_el_[beam] * p.sin_az_[column], p.sin_el_[beam]};
    r.ring = p.beam_rings_[beam];
    if (++beam == p.num_rings_) {
      beam = 0;
      ++column;
    }
  }
  column_ = column;
  beam_ = beam;
}

void ScanPattern::Sweep::next_mid70(std::size_t m, std::vector<ScanRay>& rays) {
  const LidarOptions& o = pattern_->options_;
  const double rate = o.effective_point_rate_hz();
  const double d1 = o.risley_deflection1_deg * kDegToRad;
  const double d2 = o.risley_deflection2_deg * kDegToRad;
  Rotor rot1 = rot1_, rot2 = rot2_;  // locals: kept in registers across emplace_back
  for (std::size_t k = k_; k < k_ + m; ++k, rot1.advance(), rot2.advance()) {
    const double t = static_cast<double>(i0_ + static_cast<std::int64_t>(k)) / rate;
    // Risley first-order model: the deflection vectors of the two prisms add
    const double Dy = d1 * rot1.c + d2 * rot2.c;
    const double Dz = d1 * rot1.s + d2 * rot2.s;
    const double alpha = std::sqrt(Dy * Dy + Dz * Dz);
    const double s = alpha > 1e-12 ? std::sin(alpha) / alpha : 1.0;
    ScanRay& r = rays.emplace_back();
    r.t_offset_s = std::max(0.0, t - t_start_);
    r.dir_s = {std::cos(alpha), s * Dy, s * Dz};
    r.ring = 0;
  }
  rot1_ = rot1;
  rot2_ = rot2;
}

void ScanPattern::Sweep::next_mid360(std::size_t m, std::vector<ScanRay>& rays) {
  const double rate = pattern_->options_.effective_point_rate_hz();
  const double z_lo = std::sin(kMid360MinElevationDeg * kDegToRad);
  const double z_hi = std::sin(kMid360MaxElevationDeg * kDegToRad);
  const double z_mid = 0.5 * (z_hi + z_lo), z_half = 0.5 * (z_hi - z_lo);
  // the heads fire in turn: a counter instead of a 64-bit modulo per pulse. Rotor and head
  // are locals so that they stay in registers across emplace_back.
  Rotor rotor = rot1_;
  int head = head_;
  for (std::size_t k = k_; k < k_ + m; ++k, rotor.advance(), head = (head + 1) % kMid360Heads) {
    const double t = static_cast<double>(i0_ + static_cast<std::int64_t>(k)) / rate;
    const double z = z_mid + z_half * triangle(zig0_ + static_cast<double>(k) * zig_step_ + head * kGoldenFraction);
    const double c = std::sqrt(std::max(0.0, 1.0 - z * z));
    const HeadAzimuth az = head_azimuth(rotor, head);
    ScanRay& r = rays.emplace_back();
    r.t_offset_s = std::max(0.0, t - t_start_);
    r.dir_s = {c * az.c, c * az.s, z};
    r.ring = static_cast<std::uint16_t>(head);
  }
  rot1_ = rotor;
  head_ = head;
}

}  // namespace winta::sim

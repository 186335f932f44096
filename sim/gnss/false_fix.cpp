#include "sim/gnss/false_fix.h"

#include <cmath>

#include "core/rotation.h"

namespace winta::sim {

namespace {
constexpr double kMaxElevationRad = 30.0 * kDegToRad;
}  // namespace

Eigen::Vector3d false_fix_error_ned(double magnitude_m, double u_az, double u_el) {
  const double az = 2.0 * kPi * u_az;
  const double el = (2.0 * u_el - 1.0) * kMaxElevationRad;
  return magnitude_m * Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), -std::sin(el));
}

FalseFixProcess::FalseFixProcess(const GnssOptions& o, std::uint64_t run_seed)
    : rate_per_s_(o.false_fix_rate_per_hour / 3600.0),
      magnitude_m_(o.false_fix_error_m),
      duration_s_(o.false_fix_duration_s),
      rng_(run_seed, RandomStream::GnssFalseFix) {}

FalseFixEpoch FalseFixProcess::step(double t_s, double dt_s, bool fix_held) {
  FalseFixEpoch out;
  if (!(rate_per_s_ > 0.0)) return out;
  // the end is exclusive and a small tolerance keeps duration * rate epochs exactly
  if (active_ && (!fix_held || t_s >= end_s_ - 1e-9)) active_ = false;
  const double u_onset = rng_.uniform();  // drawn every epoch: the stream stays aligned with time
  if (!active_ && fix_held) {
    correct_fix_s_ += dt_s;
    if (u_onset < -std::expm1(-rate_per_s_ * dt_s)) {
      const double u_az = rng_.uniform(), u_el = rng_.uniform();
      error_ = false_fix_error_ned(magnitude_m_, u_az, u_el);
      active_ = true;
      end_s_ = t_s + duration_s_;
      ++onsets_;
      out.onset = true;
    }
  }
  out.active = active_;
  if (active_) out.error_ned_m = error_;
  return out;
}

}  // namespace winta::sim

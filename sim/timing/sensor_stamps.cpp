#include "sim/timing/sensor_stamps.h"

#include <algorithm>

#include "core/random.h"

namespace winta::sim {

namespace {
constexpr double kMaxJitterPeriods = 0.45;  // truncation of one stamp's jitter, in sample periods
}  // namespace

std::vector<ImuSample> jitter_imu_stamps(std::vector<ImuSample> imu, double jitter_s, std::uint64_t run_seed) {
  if (!(jitter_s > 0.0) || imu.empty()) return imu;
  Rng rng(run_seed, RandomStream::ImuClock);
  const auto draw = [&](double period_s) {
    const double bound = kMaxJitterPeriods * period_s;
    return std::clamp(jitter_s * rng.normal(), -bound, bound);
  };
  double prev_stamp = imu.front().t_s - imu.front().dt_s + draw(imu.front().dt_s);
  for (ImuSample& s : imu) {
    // with equal periods the truncation alone keeps the stamps 0.1 period apart; the max guards
    // a generator whose periods differ
    const double stamp = std::max(s.t_s + draw(s.dt_s), prev_stamp + (1.0 - 2.0 * kMaxJitterPeriods) * s.dt_s);
    s.dt_s = stamp - prev_stamp;
    s.t_s = stamp;
    prev_stamp = stamp;
  }
  return imu;
}

LidarScan offset_scan_stamps(LidarScan scan, double offset_s) {
  if (offset_s == 0.0) return scan;
  scan.t_start_s += offset_s;
  scan.t_end_s += offset_s;
  return scan;
}

std::vector<GnssSample> stamp_gnss(std::vector<GnssSample> gnss, double latency_s, GnssStampTime stamp,
                                   double log_end_s) {
  if (latency_s == 0.0) return gnss;
  std::vector<GnssSample> out;
  out.reserve(gnss.size());
  for (GnssSample& g : gnss) {
    if (g.t_s + latency_s > log_end_s + 1e-9) continue;  // arrives after the log ends
    if (stamp == GnssStampTime::Arrival) g.t_s += latency_s;
    out.push_back(g);
  }
  return out;
}

}  // namespace winta::sim

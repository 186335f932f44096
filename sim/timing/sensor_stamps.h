#pragma once
// Applies the sensor clocks of timing_options.h to the simulated streams: the data stay those
// taken at the true times, only the stamps the estimator sees change. Each function returns
// its input unchanged (bit for bit) when its option is 0.
#include <cstdint>
#include <vector>

#include "core/gnss_sample.h"
#include "core/imu_sample.h"
#include "core/lidar_scan.h"
#include "sim/timing/timing_options.h"

namespace winta::sim {

// IMU stamp jitter: stamp_k = t_k + j_k, j_k ~ N(0, jitter_s) truncated at +-0.45 of the sample
// period (so stamps strictly increase), and dt_s = stamp_k - stamp_{k-1} (the first sample's
// predecessor stamp is jittered too). Randomness: Rng(run_seed, RandomStream::ImuClock).
std::vector<ImuSample> jitter_imu_stamps(std::vector<ImuSample> imu, double jitter_s, std::uint64_t run_seed);

// The LiDAR clock: the sweep's start and end stamps move by offset_s; the points' offsets within
// the sweep do not.
LidarScan offset_scan_stamps(LidarScan scan, double offset_s);

// GNSS latency: epochs measured at t arrive at t + latency_s; those arriving after `log_end_s`
// are not in the log. With GnssStampTime::Arrival the stamp becomes t + latency_s.
std::vector<GnssSample> stamp_gnss(std::vector<GnssSample> gnss, double latency_s, GnssStampTime stamp,
                                   double log_end_s);

}  // namespace winta::sim

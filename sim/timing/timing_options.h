#pragma once
// Sensor clocks: how the stamps the estimator sees differ from the times the data were taken.
// The simulator measures on one true clock (the IMU's, t); these options only move stamps
// (sensor_stamps.h), never the data.
//
// Conventions:
//   lidar_offset_s: the LiDAR clock runs ahead of the IMU clock by this much: a sweep taken at
//                   IMU time t is stamped t + lidar_offset_s (every point keeps its offset
//                   within the sweep).
//   gnss_latency_s: a solution for the epoch at t reaches the estimator at t + gnss_latency_s.
//   gnss_stamp:     Measurement: stamped t (right); the estimators replay a log in stamp order,
//                   i.e. they fuse a late epoch at its own stamp, as a filter that keeps a state
//                   history and re-processes the IMU after a late measurement would, so the
//                   latency costs only the epochs that would arrive after the log ends.
//                   Arrival: stamped t + latency (wrong by the latency), what a driver that
//                   stamps on reception gives; numerically also what a filter without a state
//                   history does when it fuses a late epoch on arrival.
//   imu_jitter_s:   1-sigma of white stamp noise on every IMU sample; the increments still
//                   cover the true intervals, the interval length dt_s is the stamp difference
//                   (what a driver derives from the stamps).
#include <string>
#include <vector>

namespace winta::sim {

enum class GnssStampTime { Measurement, Arrival };

struct TimingOptions {
  double lidar_offset_s = 0.0;  // LiDAR stamp minus IMU-clock time of the same sweep [s]
  double gnss_latency_s = 0.0;  // solution latency [s]
  GnssStampTime gnss_stamp = GnssStampTime::Measurement;  // what the GNSS stamp means
  double imu_jitter_s = 0.0;    // IMU stamp jitter 1-sigma [s]

  // Names every invalid field; empty when valid. `imu_rate_hz` bounds the jitter (at most
  // kMaxImuJitterPeriods of a sample period, so truncating it to keep stamps increasing does
  // not change its std).
  std::vector<std::string> validate(double imu_rate_hz) const;
};

inline constexpr double kMaxImuJitterPeriods = 0.1;  // max imu_jitter_s * imu rate [-]

}  // namespace winta::sim

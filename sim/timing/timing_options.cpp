#include "sim/timing/timing_options.h"

#include <cmath>
#include <sstream>

namespace winta::sim {

std::vector<std::string> TimingOptions::validate(double imu_rate_hz) const {
  std::vector<std::string> e;
  if (!(std::fabs(lidar_offset_s) <= 1.0)) e.push_back("lidar_offset_s must be in [-1, 1]");
  if (!(gnss_latency_s >= 0.0 && gnss_latency_s <= 5.0)) e.push_back("gnss_latency_s must be in [0, 5]");
  if (!(imu_jitter_s >= 0.0)) e.push_back("imu_jitter_s must be >= 0");
  else if (!(imu_rate_hz > 0.0) || !(imu_jitter_s * imu_rate_hz <= kMaxImuJitterPeriods)) {
    std::ostringstream msg;
    msg << "imu_jitter_s must be at most " << kMaxImuJitterPeriods << " of an IMU sample period, i.e. <= "
        << kMaxImuJitterPeriods / imu_rate_hz << " s at imu.rate_hz = " << imu_rate_hz;
    e.push_back(msg.str());
  }
  return e;
}

}  // namespace winta::sim

// Sensor clocks (sim/timing): a LiDAR offset moves the sweep stamps by exactly the offset, GNSS
// stamped at arrival are late by exactly the latency, IMU stamp jitter has the stated std and
// keeps the stamps increasing, and every option at 0 returns its input bit for bit.
#include "sim/timing/sensor_stamps.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace winta::sim {
namespace {

LidarScan make_scan() {
  LidarScan s;
  s.t_start_s = 12.3;
  s.t_end_s = 12.4;
  for (int i = 0; i < 50; ++i) {
    LidarPoint p;
    p.x_m = 1.0f + i;
    p.t_offset_s = 0.002f * i;
    s.points.push_back(p);
  }
  return s;
}

bool same_points(const LidarScan& a, const LidarScan& b) {
  return a.points.size() == b.points.size() &&
         std::memcmp(a.points.data(), b.points.data(), a.points.size() * sizeof(LidarPoint)) == 0;
}

TEST(LidarClock, OffsetShiftsTheSweepStampsByExactlyTheOffset) {
  const LidarScan raw = make_scan();
  for (double offset : {0.01, -0.025}) {
    const LidarScan s = offset_scan_stamps(raw, offset);
    EXPECT_EQ(s.t_start_s, raw.t_start_s + offset);
    EXPECT_EQ(s.t_end_s, raw.t_end_s + offset);
    EXPECT_TRUE(same_points(s, raw)) << "the points keep their time within the sweep";
  }
  const LidarScan zero = offset_scan_stamps(raw, 0.0);
  EXPECT_EQ(zero.t_start_s, raw.t_start_s);
  EXPECT_EQ(zero.t_end_s, raw.t_end_s);
}

std::vector<GnssSample> gnss_epochs(double rate_hz, double t_end) {
  std::vector<GnssSample> g;
  for (int k = 0; k / rate_hz <= t_end + 1e-9; ++k) {
    GnssSample s;
    s.t_s = k / rate_hz;
    s.p_n_m = Eigen::Vector3d(k, 2.0 * k, -1.0);
    s.status = GnssStatus::Fix;
    g.push_back(s);
  }
  return g;
}

TEST(GnssClock, ArrivalStampsAreLateByExactlyTheLatency) {
  const auto raw = gnss_epochs(5.0, 10.0);  // 0 ... 10 s
  const double latency = 0.1;
  const auto g = stamp_gnss(raw, latency, GnssStampTime::Arrival, 10.0);
  ASSERT_EQ(g.size(), raw.size() - 1) << "the epoch of t = 10 s arrives after the log ends";
  for (std::size_t i = 0; i < g.size(); ++i) {
    EXPECT_EQ(g[i].t_s, raw[i].t_s + latency);
    EXPECT_EQ(g[i].p_n_m, raw[i].p_n_m) << "position of the measurement time";
  }
}

TEST(GnssClock, MeasurementStampsStayRightAndLateEpochsAreLost) {
  const auto raw = gnss_epochs(1.0, 60.0);
  const auto g = stamp_gnss(raw, 2.5, GnssStampTime::Measurement, 60.0);
  ASSERT_EQ(g.size(), raw.size() - 3) << "epochs of 58, 59, 60 s arrive after 60 s";
  for (std::size_t i = 0; i < g.size(); ++i) EXPECT_EQ(g[i].t_s, raw[i].t_s);
}

TEST(GnssClock, ZeroLatencyIsTheInput) {
  const auto raw = gnss_epochs(10.0, 5.0);
  for (auto mode : {GnssStampTime::Measurement, GnssStampTime::Arrival}) {
    const auto g = stamp_gnss(raw, 0.0, mode, 5.0);
    ASSERT_EQ(g.size(), raw.size());
    for (std::size_t i = 0; i < g.size(); ++i) EXPECT_EQ(std::memcmp(&g[i], &raw[i], sizeof(GnssSample)), 0);
  }
}

std::vector<ImuSample> imu_grid(double rate_hz, int n) {
  std::vector<ImuSample> imu(n);
  for (int k = 0; k < n; ++k) {
    imu[k].t_s = (k + 1) / rate_hz;
    imu[k].dt_s = 1.0 / rate_hz;
    imu[k].dtheta_b_rad = Eigen::Vector3d(1e-4 * k, 0.0, -1e-5);
    imu[k].dvel_b_mps = Eigen::Vector3d(0.01, 0.0, -0.049);
  }
  return imu;
}

TEST(ImuClock, JitterHasTheStatedStdAndKeepsStampsIncreasing) {
  const double rate = 200.0, sigma = 2e-4;  // 0.04 of a period
  const int n = 200000;
  const auto raw = imu_grid(rate, n);
  const auto imu = jitter_imu_stamps(raw, sigma, 42);
  ASSERT_EQ(imu.size(), raw.size());
  double sum = 0, sum2 = 0;
  for (int k = 0; k < n; ++k) {
    const double j = imu[k].t_s - raw[k].t_s;
    sum += j;
    sum2 += j * j;
    EXPECT_EQ(imu[k].dtheta_b_rad, raw[k].dtheta_b_rad) << "data taken at the true times";
    EXPECT_EQ(imu[k].dvel_b_mps, raw[k].dvel_b_mps);
    ASSERT_GT(imu[k].dt_s, 0.0) << "stamps strictly increase at " << k;
    if (k > 0) {
      EXPECT_EQ(imu[k].dt_s, imu[k].t_s - imu[k - 1].t_s) << "interval = stamp difference";
    }
  }
  const double mean = sum / n, std = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4.0 * sigma / std::sqrt(n));
  EXPECT_NEAR(std / sigma, 1.0, 0.01);  // the std of a sample std is 1 / sqrt(2 n) = 0.16 %
  // white: neighbouring jitters are uncorrelated, so the stamp differences have std sqrt(2) sigma
  double d2 = 0;
  for (int k = 1; k < n; ++k) d2 += std::pow(imu[k].dt_s - 1.0 / rate, 2);
  EXPECT_NEAR(std::sqrt(d2 / (n - 1)) / (std::sqrt(2.0) * sigma), 1.0, 0.01);
}

TEST(ImuClock, ReproducibleFromTheSeedAndOffIsTheInput) {
  const auto raw = imu_grid(100.0, 1000);
  const auto a = jitter_imu_stamps(raw, 1e-4, 5), b = jitter_imu_stamps(raw, 1e-4, 5), c = jitter_imu_stamps(raw, 1e-4, 6);
  int differ = 0;
  for (std::size_t k = 0; k < raw.size(); ++k) {
    EXPECT_EQ(a[k].t_s, b[k].t_s);
    differ += a[k].t_s != c[k].t_s;
  }
  EXPECT_GT(differ, 990);
  const auto off = jitter_imu_stamps(raw, 0.0, 5);
  for (std::size_t k = 0; k < raw.size(); ++k) EXPECT_EQ(std::memcmp(&off[k], &raw[k], sizeof(ImuSample)), 0);
}

TEST(TimingOptions, JitterIsBoundedByTheImuPeriod) {
  TimingOptions o;
  EXPECT_TRUE(o.validate(200.0).empty());
  o.imu_jitter_s = 4e-4;  // 0.08 period at 200 Hz
  EXPECT_TRUE(o.validate(200.0).empty());
  o.imu_jitter_s = 6e-4;
  ASSERT_EQ(o.validate(200.0).size(), 1u);
  EXPECT_EQ(o.validate(200.0).front().rfind("imu_jitter_s", 0), 0u) << "the message names the key first";
  o.imu_jitter_s = 0.0;
  o.gnss_latency_s = -0.1;
  EXPECT_EQ(o.validate(200.0).size(), 1u);
}

}  // namespace
}  // namespace winta::sim

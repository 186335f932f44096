// Static start only from evidence (static_detector.h): a start in motion is never taken for a
// standstill, and a true standstill ends at the sample where the motion begins.
#include "estimator/ins/static_detector.h"

#include <gtest/gtest.h>

#include "core/random.h"
#include "estimator/ins/ekf_options.h"
#include "estimator/ins/initialization.h"
#include "estimator/ins/test_drive.h"

namespace winta::est {
namespace {

// White IMU noise at the filter's own densities (the detector compares against these).
ImuWhiteNoise filter_noise() {
  const EkfOptions e;
  return {e.gyro_arw_deg_sqrt_h * kDegToRad / 60.0, e.accel_vrw_mps_sqrt_h / 60.0};
}

void add_white_noise(std::vector<ImuSample>& imu, const ImuWhiteNoise& n, std::uint64_t seed) {
  Rng rng(seed, RandomStream::Imu);
  for (auto& s : imu) {
    for (int i = 0; i < 3; ++i) {
      s.dtheta_b_rad[i] += n.gyro_arw_rad_sqrt_s * std::sqrt(s.dt_s) * rng.normal();
      s.dvel_b_mps[i] += n.accel_vrw_mps_sqrt_s * std::sqrt(s.dt_s) * rng.normal();
    }
  }
}

struct Case {
  test::SyntheticDrive drive;
  std::vector<GnssSample> gnss;
};

Case make_case(double static_s, double accel_mps2, std::uint64_t seed) {
  test::DriveProfile p;
  p.static_s = static_s;
  p.accel_mps2 = accel_mps2;
  p.accel_s = 5.0;
  p.total_s = static_s + 12.0;
  p.rate_hz = 200.0;
  p.pitch0_rad = 0.01;
  Case c{test::make_drive(p), {}};
  add_white_noise(c.drive.imu, filter_noise(), seed);
  Rng rng(seed, RandomStream::Gnss);
  c.gnss = test::make_gnss<Rng>(c.drive, Eigen::Vector3d(0.3, 0.0, -1.0), 1.0, Eigen::Vector3d(0.01, 0.01, 0.02), &rng);
  return c;
}

TEST(StaticDetector, AStartInMotionIsNeverAStandstill) {
  // a constant forward acceleration from the first sample looks like a tilt to the IMU alone
  // (f = const): only the antenna's displacement can tell, and it must
  for (double a : {0.2, 0.5, 1.0, 2.0}) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const Case c = make_case(0.0, a, seed);
      const StaticStart st = detect_static_start(c.drive.imu, c.gnss, InitOptions{}, filter_noise());
      EXPECT_FALSE(st.found) << "a = " << a << " seed " << seed << ": " << st.t_end_s << " s, " << st.end_reason;
      EXPECT_TRUE(st.gnss_checked);
      // and so no method levels over it or applies a ZUPT: the fused runner schedules ZUPTs only
      // inside a found static start, and the initialization aligns in motion
      const Initialization init = initialize_navigation(LocalNedFrame(c.drive.origin), c.drive.imu, c.gnss,
                                                        Mounting{Eigen::Vector3d(0.3, 0.0, -1.0), {}, {}},
                                                        InitialHeading{0.3, 0.05, std::nullopt}, InitOptions{}, EkfOptions{});
      ASSERT_TRUE(init.ok) << init.reason;
      EXPECT_TRUE(init.in_motion);
      EXPECT_FALSE(init.static_start.found);
    }
  }
}

TEST(StaticDetector, ATrueStandstillEndsWithinOneSampleOfTheOnset) {
  for (double a : {0.2, 1.0}) {
    for (std::uint64_t seed : {4u, 5u}) {
      const Case c = make_case(10.0, a, seed);
      const StaticStart st = detect_static_start(c.drive.imu, c.gnss, InitOptions{}, filter_noise());
      ASSERT_TRUE(st.found) << st.end_reason;
      EXPECT_EQ(st.end_reason, "imu");
      const double dt = c.drive.imu.front().dt_s;
      // the last static sample ends at 10 s: the interval (10, 10 + dt] is the first to move
      EXPECT_NEAR(st.t_end_s, 10.0, dt + 1e-9) << "a = " << a << " seed " << seed;
    }
  }
}

TEST(StaticDetector, GnssEndsAStandstillTheImuCannotSee) {
  // IMU increments of a standstill, antenna moving from 5 s on: the IMU says static, GNSS does not
  Case c = make_case(30.0, 1.0, 7);
  c.drive.imu.resize(static_cast<std::size_t>(20.0 * 200));
  for (auto& g : c.gnss)
    if (g.t_s > 5.5) g.p_n_m.x() += 0.5 * (g.t_s - 5.5) * (g.t_s - 5.5);
  const StaticStart st = detect_static_start(c.drive.imu, c.gnss, InitOptions{}, filter_noise());
  EXPECT_EQ(st.end_reason, "gnss");
  EXPECT_NEAR(st.t_end_s, 5.0, 1e-9);  // the last epoch that agreed with the first
}

}  // namespace
}  // namespace winta::est

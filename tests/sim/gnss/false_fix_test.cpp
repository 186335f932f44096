// RTK false fixes (sim/gnss/false_fix.h): a forced false fix is flagged FIX with the FIX sigma
// and carries exactly the planted error for exactly its duration; the other GNSS errors are the
// same numbers with false fixes on or off; onsets over a long run are Poisson with the stated
// rate per hour of correct FIX.
#include "sim/gnss/false_fix.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/rotation.h"
#include "sim/gnss/gnss_generator.h"
#include "sim/gnss/gnss_test_util.h"

namespace winta::sim {
namespace {

const LocalNedFrame kFrame(Geodetic{30.5 * kDegToRad, 114.3 * kDegToRad, 20.0});

TEST(FalseFixError, MagnitudeAndDirectionFollowTheUniforms) {
  const Eigen::Vector3d east = false_fix_error_ned(0.7, 0.25, 0.5);  // azimuth 90 deg, elevation 0
  EXPECT_NEAR(east.x(), 0.0, 1e-15);
  EXPECT_NEAR(east.y(), 0.7, 1e-15);
  EXPECT_NEAR(east.z(), 0.0, 1e-15);
  const Eigen::Vector3d up = false_fix_error_ned(2.0, 0.0, 1.0);  // north, 30 deg up (-D)
  EXPECT_NEAR(up.x(), 2.0 * std::cos(30 * kDegToRad), 1e-12);
  EXPECT_NEAR(up.z(), -1.0, 1e-12);
  for (double u : {0.0, 0.13, 0.5, 0.77, 0.999}) {
    const Eigen::Vector3d e = false_fix_error_ned(0.5, u, u);
    EXPECT_NEAR(e.norm(), 0.5, 1e-12);
    EXPECT_GE(e.head<2>().norm(), 0.5 * std::cos(30 * kDegToRad) - 1e-12) << "horizontal-dominant";
  }
}

GnssOptions open_sky_options(double rate_per_hour) {
  GnssOptions o;
  o.false_fix_rate_per_hour = rate_per_hour;
  o.false_fix_error_m = 0.8;
  o.false_fix_duration_s = 20.0;
  return o;
}

TEST(FalseFix, ForcedFalseFixIsFlaggedFixWithThePlantedError) {
  const auto truth = test::static_pose(0.0, 200.0, Eigen::Vector3d(5, 5, -1));
  const GnssResult off = generate_gnss(truth, Mounting{}, kFrame, open_sky_options(0.0), {}, 7);
  // 1e6 per hour: at 1 Hz an onset is certain (p = 1 - exp(-278)) at the first epoch of correct FIX
  const GnssResult on = generate_gnss(truth, Mounting{}, kFrame, open_sky_options(1e6), {}, 7);
  ASSERT_EQ(on.samples.size(), off.samples.size());
  ASSERT_EQ(on.samples.size(), 201u);
  Eigen::Vector3d block_error = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < on.samples.size(); ++i) {
    const GnssSample& g = on.samples[i];
    ASSERT_TRUE(on.trace[i].false_fix) << "epoch " << i;
    EXPECT_EQ(g.status, GnssStatus::Fix);
    EXPECT_EQ(g.sigma_ned_m, off.samples[i].sigma_ned_m) << "reports the FIX sigma";
    EXPECT_LT(g.sigma_ned_m.maxCoeff(), 0.03);
    const Eigen::Vector3d planted = g.p_n_m - off.samples[i].p_n_m;  // same FIX noise, same stream
    EXPECT_NEAR(planted.norm(), 0.8, 1e-9);
    // constant for exactly duration * rate = 20 epochs, then a new ambiguity set
    if (i % 20 == 0) {
      EXPECT_GT((planted - block_error).norm(), 1e-3) << "a new false fix starts at epoch " << i;
      block_error = planted;
    } else {
      EXPECT_LT((planted - block_error).norm(), 1e-9) << "epoch " << i;
    }
  }
}

TEST(FalseFix, OtherErrorsAreUnchangedBitForBit) {
  const auto truth = test::static_pose(0.0, 7200.0, Eigen::Vector3d::Zero());
  const GnssResult off = generate_gnss(truth, Mounting{}, kFrame, open_sky_options(0.0), {}, 11);
  const GnssResult on = generate_gnss(truth, Mounting{}, kFrame, open_sky_options(30.0), {}, 11);
  ASSERT_EQ(on.samples.size(), off.samples.size());
  int biased = 0;
  for (std::size_t i = 0; i < on.samples.size(); ++i) {
    if (on.trace[i].false_fix) {
      ++biased;
      EXPECT_NEAR((on.samples[i].p_n_m - off.samples[i].p_n_m).norm(), 0.8, 1e-9);
    } else {
      EXPECT_EQ(on.samples[i].p_n_m, off.samples[i].p_n_m) << "epoch " << i;
    }
    EXPECT_EQ(on.samples[i].status, off.samples[i].status);
    EXPECT_EQ(on.samples[i].sigma_ned_m, off.samples[i].sigma_ned_m);
  }
  EXPECT_GT(biased, 0);
}

TEST(FalseFix, OnsetsArePoissonWithTheRatePerHourOfCorrectFix) {
  const double rate_per_hour = 6.0, dt = 1.0;
  GnssOptions o = open_sky_options(rate_per_hour);
  o.false_fix_duration_s = 60.0;
  long long onsets = 0;
  double exposure_s = 0.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    FalseFixProcess p(o, seed);
    for (int k = 0; k < 50 * 3600; ++k) p.step(k * dt, dt, /*fix_held=*/true);  // 50 h per seed
    onsets += p.onsets();
    exposure_s += p.correct_fix_time_s();
  }
  // the onset epoch is itself a trial; the duration - dt after it are not (+- a cut-off last one)
  EXPECT_NEAR(exposure_s, 20 * 50 * 3600.0 - onsets * (60.0 - dt), 20 * 60.0);
  const double mean = rate_per_hour * exposure_s / 3600.0;  // ~5700
  std::printf("false fixes: %lld onsets over %.0f h of correct FIX, Poisson mean %.1f\n", onsets, exposure_s / 3600, mean);
  EXPECT_NEAR(static_cast<double>(onsets), mean, 3.29 * std::sqrt(mean)) << "outside the 99.9 % Poisson interval";
}

TEST(FalseFix, NeedsAndEndsWithFix) {
  GnssOptions o = open_sky_options(1e6);
  FalseFixProcess p(o, 3);
  EXPECT_FALSE(p.step(0.0, 1.0, false).active) << "no false fix without FIX";
  const FalseFixEpoch a = p.step(1.0, 1.0, true);
  EXPECT_TRUE(a.active);
  EXPECT_TRUE(a.onset);
  EXPECT_TRUE(p.step(2.0, 1.0, true).active);
  EXPECT_FALSE(p.step(3.0, 1.0, false).active) << "losing FIX resets the ambiguities";
  const FalseFixEpoch b = p.step(4.0, 1.0, true);
  EXPECT_TRUE(b.onset) << "the next FIX is a new resolution";
  EXPECT_EQ(p.onsets(), 2);
}

TEST(FalseFix, OffDrawsNothing) {
  FalseFixProcess p(open_sky_options(0.0), 3);
  for (int k = 0; k < 1000; ++k) EXPECT_FALSE(p.step(k, 1.0, true).active);
  EXPECT_EQ(p.onsets(), 0);
}

}  // namespace
}  // namespace winta::sim

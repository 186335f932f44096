// The whole WinTA-GIL pipeline on a synthetic drive with a planted l -> n yaw.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "core/random.h"
#include "core/rotation.h"
#include "estimator/winta/winta_gil.h"
#include "support/synthetic_drive.h"

namespace winta::est {
namespace {

constexpr double kPsiLn = 37.0 * kDegToRad;  // planted yaw of l in n (= body yaw at start)

// static 0-5 s, 1 m/s^2 to 5 m/s, straight, then a 50 m radius turn from 20 s on.
test::SyntheticDrive make_drive() {
  auto speed = [](double t) { return t < 5.0 ? 0.0 : std::min(5.0, t - 5.0); };
  auto rate = [](double t) { return t < 20.0 ? 0.0 : 0.1; };
  return test::SyntheticDrive(speed, rate, 70.0, kPsiLn);
}

const test::SyntheticDrive& drive_once() {
  static const test::SyntheticDrive d = make_drive();  // 70 k states; built once per test binary
  return d;
}

struct RunResult {
  std::vector<HeadingObservation> obs;
  EventLog log;
  std::vector<TriggerState> states;  // after each GNSS epoch
};

// GNSS epochs whose time is in [outage_begin, outage_end) are not delivered; those in
// [float_begin, float_end) are FLOAT with a 0.3 m multipath bias.
RunResult run(const WintaOptions& opt, double outage_begin = 1e9, double outage_end = 1e9, double float_begin = 1e9,
              double float_end = 1e9, std::uint64_t seed = 11, double lio_cov_growth = 0.0,
              double lio_cov_offset = 0.0) {
  const test::SyntheticDrive& drive = drive_once();
  Mounting m;
  m.p_b_antenna_m = Eigen::Vector3d(0.5, 0.3, -1.2);
  const Eigen::Vector3d bias(0.0, 0.0, 0.002);
  Rng rng_g(seed, RandomStream::Gnss), rng_l(seed, RandomStream::Lidar);
  const auto imu = drive.imu(100.0, 70.0, bias);
  // 1 mm LIO noise = its reported 1e-6 m^2 (plus the optional absolute offset / growth)
  const auto lio =
      drive.lio(10.0, 0.03, 70.0, kPsiLn, drive.at(0.0).p_n_m, 0.001, &rng_l, lio_cov_growth, lio_cov_offset);
  const auto gnss = drive.gnss(1.0, 1.0, 69.0, m, 0.01, &rng_g);
  WintaGil w(opt, m);
  FilterFeedback fb;
  fb.gyro_bias_b_rad_s = bias;
  RunResult r;
  std::size_t i = 0, j = 0;
  for (GnssSample g : gnss) {
    while (i < imu.size() && imu[i].t_s <= g.t_s + 1e-9) w.add_imu(imu[i++]);
    while (j < lio.size() && lio[j].t_s <= g.t_s + 1e-9) w.add_lio(lio[j++]);
    if (g.t_s >= outage_begin && g.t_s < outage_end) continue;
    if (g.t_s >= float_begin && g.t_s < float_end) {
      g.status = GnssStatus::Float;
      g.p_n_m += Eigen::Vector3d(0.3, -0.3, 0.0);
      g.sigma_ned_m = Eigen::Vector3d::Constant(0.05);
    }
    if (auto o = w.add_gnss(g, fb, &r.log)) r.obs.push_back(*o);
    r.states.push_back(w.state());
  }
  return r;
}

double true_body_yaw(double t) { return drive_once().at(t).yaw_rad; }

double event_value(const EventLog& log, const std::string& kind, double t, const std::string& key) {
  for (const Event& e : log)
    if (e.kind == kind && std::abs(e.t_s - t) < 1e-9 && e.values.count(key)) return e.values.at(key);
  return std::nan("");
}

TEST(WintaGil, StartupObservationWithinPredictedSigma) {
  WintaOptions opt;
  const RunResult r = run(opt);
  ASSERT_FALSE(r.obs.empty());
  const HeadingObservation& o = r.obs.front();
  // not while static (motion starts at 5 s; 3 m of travel after ~7.5 s), then right away
  EXPECT_GT(o.t_s, 7.0);
  EXPECT_LT(o.t_s, 10.5);
  const double err = wrap_pi(o.yaw_rad - true_body_yaw(o.t_s));
  const double sigma_geom = event_value(r.log, "heading_obs", o.t_s, "sigma_geom_deg") * kDegToRad;
  ASSERT_TRUE(std::isfinite(sigma_geom));
  EXPECT_GT(sigma_geom, 0.0);
  EXPECT_LT(std::abs(err), 4.0 * sigma_geom) << "err " << err * kRadToDeg << " deg";
  EXPECT_LE(std::abs(err), o.sigma_rad);  // the injected sigma is not optimistic
  EXPECT_LT(o.sigma_rad, 1.0 * kDegToRad);
  // steady afterwards: no periodic re-trigger by default, so exactly one observation
  EXPECT_EQ(r.obs.size(), 1u);
  EXPECT_EQ(r.states.back(), TriggerState::Steady);
  // every stage logged with the method name
  bool kinds[3] = {false, false, false};
  for (const Event& e : r.log) {
    EXPECT_EQ(e.method, "winta_gil");
    kinds[0] |= e.kind == "trigger";
    kinds[1] |= e.kind == "align";
    kinds[2] |= e.kind == "heading_obs";
  }
  EXPECT_TRUE(kinds[0] && kinds[1] && kinds[2]);
  EXPECT_NEAR(event_value(r.log, "align", o.t_s, "pairs"), opt.window_size, 0.0);
}

TEST(WintaGil, RetriggersAfterOutageOnATurnAndImuCompensationMatters) {
  WintaOptions opt;
  const RunResult r = run(opt, 30.0, 40.0);
  ASSERT_EQ(r.obs.size(), 2u);
  const HeadingObservation& o = r.obs[1];
  EXPECT_NEAR(o.t_s, 49.0, 1e-9);  // first full window after the recovery at 40 s
  const double err = wrap_pi(o.yaw_rad - true_body_yaw(o.t_s));
  EXPECT_LT(std::abs(err), 0.05 * kDegToRad) << err * kRadToDeg;
  EXPECT_LE(std::abs(err), o.sigma_rad);
  // the state changes only when GNSS arrives: at 40 s steady -> outage -> recovery, at 49 s steady
  std::vector<std::string> changes;
  for (const Event& e : r.log)
    if (e.kind == "trigger" && e.note.rfind("state ", 0) == 0) changes.push_back(std::to_string(int(e.t_s)) + " " + e.note);
  const std::vector<std::string> expected = {"10 state startup -> steady", "40 state steady -> outage",
                                             "40 state outage -> recovery", "49 state recovery -> steady"};
  EXPECT_EQ(changes, expected);

  // no_imu_comp: on the 0.1 rad/s turn a LIO sample up to 70 ms off rotates the solution by
  // roughly omega * dt (~0.2-0.4 deg) and the observation's attitude by as much again.
  WintaOptions nc = opt;
  nc.imu_compensation = false;
  nc.method = "no_imu_comp";
  const RunResult rn = run(nc, 30.0, 40.0);
  ASSERT_GE(rn.obs.size(), 2u);
  const double err_nc = wrap_pi(rn.obs.back().yaw_rad - true_body_yaw(rn.obs.back().t_s));
  EXPECT_GT(std::abs(err_nc), 0.1 * kDegToRad);
  EXPECT_GT(std::abs(err_nc), 5.0 * std::abs(err));
}

TEST(WintaGil, HalfWeightScalesSigmaBySqrt2) {
  WintaOptions full, half;
  half.injection_weight = 0.5;
  const RunResult a = run(full), b = run(half);
  ASSERT_EQ(a.obs.size(), b.obs.size());
  ASSERT_FALSE(a.obs.empty());
  EXPECT_DOUBLE_EQ(a.obs[0].yaw_rad, b.obs[0].yaw_rad);
  EXPECT_NEAR(b.obs[0].sigma_rad / a.obs[0].sigma_rad, std::sqrt(2.0), 1e-12);
}

TEST(WintaGil, FloatEpochsAreFilteredAndCauseARecoveryWindow) {
  WintaOptions opt;
  const RunResult r = run(opt, 1e9, 1e9, 44.0, 47.0);
  ASSERT_EQ(r.obs.size(), 2u);
  // the recovery window holds only the FIX epochs 47..56
  EXPECT_NEAR(r.obs[1].t_s, 56.0, 1e-9);
  EXPECT_LT(std::abs(wrap_pi(r.obs[1].yaw_rad - true_body_yaw(56.0))), 0.05 * kDegToRad);
  // without the filter the FLOAT epochs are ordinary epochs: no outage, no re-trigger
  WintaOptions nf = opt;
  nf.quality_filter = false;
  EXPECT_EQ(run(nf, 1e9, 1e9, 44.0, 47.0).obs.size(), 1u);
}

TEST(WintaGil, PeriodicRetriggerWhenEnabled) {
  WintaOptions opt;
  opt.periodic_retrigger_s = 10.0;
  const RunResult r = run(opt);
  ASSERT_GE(r.obs.size(), 4u);
  for (std::size_t k = 1; k < r.obs.size(); ++k) EXPECT_GE(r.obs[k].t_s - r.obs[k - 1].t_s, 10.0 - 1e-9);
  for (const HeadingObservation& o : r.obs)
    EXPECT_LT(std::abs(wrap_pi(o.yaw_rad - true_body_yaw(o.t_s))), 0.1 * kDegToRad) << o.t_s;
}

// Over seeds, the observation errors normalised by the predicted geometric sigma have unit RMS
// (the LS prediction is right), and the injected sigma is never smaller than the error spread.
TEST(WintaGil, ObservationErrorsMatchPredictedSigmaOverSeeds) {
  WintaOptions opt;
  const int runs = 60;
  double z2 = 0.0, e2 = 0.0, s_inj = 0.0;
  int count = 0;
  for (int seed = 0; seed < runs; ++seed) {
    const RunResult r = run(opt, 30.0, 40.0, 1e9, 1e9, 1000 + seed);
    for (const HeadingObservation& o : r.obs) {
      const double err = wrap_pi(o.yaw_rad - true_body_yaw(o.t_s));
      const double sg = event_value(r.log, "heading_obs", o.t_s, "sigma_geom_deg") * kDegToRad;
      z2 += err * err / (sg * sg);
      e2 += err * err;
      s_inj += o.sigma_rad;
      ++count;
    }
  }
  ASSERT_GE(count, runs);  // startup and recovery observations
  const double z_rms = std::sqrt(z2 / count);
  std::printf("%d observations: RMS(err / sigma_geom) = %.3f, RMS err = %.4f deg, mean injected sigma = %.4f deg\n",
              count, z_rms, std::sqrt(e2 / count) * kRadToDeg, s_inj / count * kRadToDeg);
  EXPECT_GT(z_rms, 0.7);
  EXPECT_LT(z_rms, 1.35);
  EXPECT_LT(std::sqrt(e2 / count), s_inj / count);
}

// A LIO whose absolute position covariance is large ((0.5 m)^2 per axis from its start, e.g. an
// uncertain origin, plus a slow 1e-5 m^2/s growth) still gives a sharp heading: only the growth
// across the window (< (1 cm)^2) enters the predicted yaw sigma; the absolute 0.5 m would
// inflate it 30-50x.
TEST(WintaGil, LargeAbsoluteLioCovarianceDoesNotInflateSigma) {
  WintaOptions opt;
  const RunResult r = run(opt, 30.0, 40.0, 1e9, 1e9, 11, 1e-5, 0.25);
  ASSERT_EQ(r.obs.size(), 2u);
  for (const HeadingObservation& o : r.obs) {
    EXPECT_LT(o.sigma_rad, 0.3 * kDegToRad) << o.t_s;
    EXPECT_LT(event_value(r.log, "heading_obs", o.t_s, "sigma_geom_deg"), 0.15) << o.t_s;
    EXPECT_LT(std::abs(wrap_pi(o.yaw_rad - true_body_yaw(o.t_s))), 0.1 * kDegToRad) << o.t_s;
  }
}

TEST(WintaGil, RejectsInvalidOptions) {
  WintaOptions bad;
  bad.window_size = 2;
  EXPECT_THROW(WintaGil(bad, Mounting()), std::runtime_error);
}

}  // namespace
}  // namespace winta::est

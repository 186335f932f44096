// IMU vibration: a known engine harmonic lands at its aliased frequency with its RMS; the road
// resonances' RMS follows the speed law and their sampled PSD the aliased closed form; zero
// amplitude is the vibration-free stream bit for bit; the vibration has its own random stream.
#include "sim/imu/vibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstring>

#include "core/rotation.h"
#include "sim/imu/imu_generator.h"
#include "sim/imu/imu_kinematics.h"
#include "sim/imu/imu_options.h"
#include "sim/imu/analytic_truth.h"

namespace winta::sim {
namespace {

const LocalNedFrame kFrame(Geodetic{30.5 * kDegToRad, 114.3 * kDegToRad, 20.0});
constexpr TruthRateConvention kConv = TruthRateConvention::Instantaneous;  // the analytic truths

// One DFT bin of x as a one-sided RMS: a tone of RMS A exactly on bin k gives A.
double bin_rms(const std::vector<double>& x, int k) {
  std::complex<double> s = 0.0;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) s += x[i] * std::polar(1.0, -2.0 * kPi * k * static_cast<double>(i) / n);
  return std::sqrt(2.0) * std::abs(s) / n;
}

double rms(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v * v;
  return std::sqrt(s / static_cast<double>(x.size()));
}

VibrationOptions engine_only(double tone_hz, double gyro_y_rms_deg_s) {
  VibrationOptions o;
  o.engine_order = 2.0;
  o.engine_idle_rpm = 60.0 * tone_hz / o.engine_order;
  o.engine_rpm_per_mps = 0.0;
  o.engine_max_rpm = 30000.0;
  o.engine_gyro_rms_deg_s = Eigen::Vector3d(0.0, gyro_y_rms_deg_s, 0.0);
  return o;
}

VibrationOptions one_road_mode(double hz, double damping, double gyro_x_rms_deg_s) {
  VibrationOptions o;
  o.road[0].hz = hz;
  o.road[0].damping = damping;
  o.road[0].gyro_rms_deg_s = Eigen::Vector3d(gyro_x_rms_deg_s, 0.0, 0.0);
  return o;
}

TEST(Vibration, AliasFrequencyFoldsIntoNyquistBand) {
  EXPECT_DOUBLE_EQ(alias_frequency(31.0, 100.0), 31.0);
  EXPECT_NEAR(alias_frequency(70.0, 100.0), 30.0, 1e-12);
  EXPECT_NEAR(alias_frequency(130.0, 100.0), 30.0, 1e-12);
  EXPECT_NEAR(alias_frequency(237.5, 100.0), 37.5, 1e-12);
  EXPECT_NEAR(alias_frequency(250.0, 100.0), 50.0, 1e-12);
  EXPECT_NEAR(alias_frequency(300.0, 100.0), 0.0, 1e-12);
}

TEST(Vibration, ResonancePsdHasUnitVarianceAndItsAliasedSumTheSame) {
  // continuous: integral over all f of the two-sided PSD = 1 (trapezoid on a fine grid to 20 kHz)
  double s = 0.0;
  const double df = 0.005;
  for (double f = df; f < 20000.0; f += df) s += 2.0 * road_mode_psd(40.0, 0.2, f) * df;
  EXPECT_NEAR(s, 1.0, 2e-3);  // the tail beyond 20 kHz holds ~ 4 zeta w / (2 pi)^2 / 20e3 ~ 1e-3
  // sampled: the aliased one-sided PSD integrates to 1 on [0, fs/2], even for a mode above Nyquist
  for (double hz : {20.0, 130.0}) {
    double a = 0.0;
    const double fs = 100.0, d = 0.01;
    for (double f = 0.5 * d; f < 0.5 * fs; f += d) a += aliased_psd_one_sided(hz, 0.1, fs, f) * d;
    EXPECT_NEAR(a, 1.0, 2e-3) << hz;
  }
}

// The known answer: a harmonic at f0 with RMS A sampled at fs is one spectral line at
// |f0 - k fs| (folded) with RMS A, nothing elsewhere, whatever side of Nyquist f0 is on.
TEST(Vibration, EngineHarmonicIsALineAtTheAliasedFrequencyWithItsRms) {
  const double fs = 100.0, A = 2.5;
  const int n = 1000;  // 10 s: 0.1 Hz bins, 37.3 Hz on bin 373
  for (double f0 : {37.3, 62.7, 137.3, 162.7, 237.3}) {
    SCOPED_TRACE(f0);
    ImuVibration vib(engine_only(f0, A), fs, 7);
    std::vector<double> gy(n), gx(n);
    for (int i = 0; i < n; ++i) {
      const VibrationRates r = vib.next(5.0);
      gy[static_cast<std::size_t>(i)] = r.omega_b_rad_s.y() / kDegToRad;
      gx[static_cast<std::size_t>(i)] = r.omega_b_rad_s.x() / kDegToRad;
    }
    const int line = static_cast<int>(std::lround(alias_frequency(f0, fs) / 0.1));
    ASSERT_EQ(line, 373);
    EXPECT_NEAR(bin_rms(gy, line), A, 1e-6);
    EXPECT_NEAR(rms(gy), A, 1e-6);  // so no power off the line
    for (int k : {0, 100, 372, 374, 400, 499}) EXPECT_LT(bin_rms(gy, k), 1e-6) << k;
    EXPECT_EQ(rms(gx), 0.0);  // zero amplitude on x
  }
}

// The harmonic through the whole generator: ideal IMU at rest, output minus the vibration-free
// output is the tone, line at the alias, RMS A (the rate is the increment / dt).
TEST(Vibration, GeneratorAddsTheSampledHarmonicToTheIncrements) {
  const auto truth = static_truth(0.0, 10.0, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
  ImuOptions off = imu_preset("ideal");
  ImuOptions on = off;
  on.vibration = engine_only(137.3, 1.5);
  const auto a = generate_imu(truth, kFrame, off, 3, TruthRateConvention::Instantaneous);
  const auto b = generate_imu(truth, kFrame, on, 3, TruthRateConvention::Instantaneous);
  ASSERT_EQ(a.size(), 1000u);
  ASSERT_EQ(b.size(), a.size());
  std::vector<double> gy(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    gy[i] = (b[i].dtheta_b_rad.y() - a[i].dtheta_b_rad.y()) / a[i].dt_s / kDegToRad;
    EXPECT_EQ(b[i].dvel_b_mps, a[i].dvel_b_mps);  // no accel amplitude: accel untouched
  }
  EXPECT_NEAR(bin_rms(gy, 373), 1.5, 1e-6);
  EXPECT_NEAR(rms(gy), 1.5, 1e-6);
}

// Road RMS = r (v / v_ref)^p, exactly 0 at standstill. 100 000 samples of a mode correlated over
// ~2 samples: the relative standard error of the RMS is ~0.3 %, the bound 1.5 %.
TEST(Vibration, RoadRmsScalesWithSpeedAsSpecified) {
  const double r = 3.0;
  for (double p : {0.5, 1.0}) {
    VibrationOptions o = one_road_mode(30.0, 0.3, r);
    o.road_ref_speed_mps = 10.0;
    o.road_speed_exponent = p;
    for (double v : {0.0, 0.04, 2.5, 10.0, 22.5}) {
      SCOPED_TRACE(testing::Message() << "p " << p << " v " << v);
      ImuVibration vib(o, 100.0, 11);
      std::vector<double> g(100000);
      for (double& x : g) x = vib.next(v).omega_b_rad_s.x() / kDegToRad;
      const double expected = v < kStandstillSpeedMps ? 0.0 : r * std::pow(v / 10.0, p);
      if (expected == 0.0)
        EXPECT_EQ(rms(g), 0.0);
      else
        EXPECT_NEAR(rms(g) / expected, 1.0, 0.015);
    }
  }
}

// The point-sampled resonance has the aliased PSD: a mode at 130 Hz, sampled at 100 Hz, puts
// its power around 30 Hz. Band powers of averaged periodograms (400 x 256 samples) against the
// closed form, within 5 % (standard error ~ 1/sqrt(400 x bins) < 2 %).
TEST(Vibration, SampledResonanceHasTheAliasedPsd) {
  const double fs = 100.0;
  ImuVibration vib(one_road_mode(130.0, 0.1, 1.0), fs, 5);
  const int seg = 256, nseg = 400;
  std::vector<double> psd(seg / 2 + 1, 0.0);
  for (int s = 0; s < nseg; ++s) {
    std::vector<double> x(seg);
    for (double& v : x) v = vib.next(10.0).omega_b_rad_s.x() / kDegToRad;
    for (int k = 1; k < seg / 2; ++k) {
      const double b = bin_rms(x, k);  // one-sided RMS in the bin
      psd[static_cast<std::size_t>(k)] += b * b / (fs / seg) / nseg;
    }
  }
  for (auto [lo, hi] : {std::pair{1.0, 20.0}, {20.0, 28.0}, {28.0, 32.0}, {32.0, 40.0}, {40.0, 49.0}}) {
    double sim = 0.0, closed = 0.0;
    for (int k = 1; k < seg / 2; ++k) {
      const double f = k * fs / seg;
      if (f < lo || f >= hi) continue;
      sim += psd[static_cast<std::size_t>(k)];
      closed += aliased_psd_one_sided(130.0, 0.1, fs, f);
    }
    EXPECT_NEAR(sim / closed, 1.0, 0.05) << lo << "-" << hi << " Hz";
  }
}

bool same_bits(const std::vector<ImuSample>& a, const std::vector<ImuSample>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::memcmp(a[i].dtheta_b_rad.data(), b[i].dtheta_b_rad.data(), 3 * sizeof(double)) != 0 ||
        std::memcmp(a[i].dvel_b_mps.data(), b[i].dvel_b_mps.data(), 3 * sizeof(double)) != 0 ||
        a[i].t_s != b[i].t_s || a[i].dt_s != b[i].dt_s)
      return false;
  return true;
}

TEST(Vibration, ZeroAmplitudeIsBitIdenticalToNoVibration) {
  const auto truth = test::circle_truth(20.0, 0.002, 25.0, 10.0);
  const ImuOptions off = imu_preset("adis16465");
  const auto ref = generate_imu(truth, kFrame, off, 21, kConv);
  ImuOptions zero_scale = off;
  zero_scale.vibration = vibration_preset("car");
  zero_scale.vibration.scale = 0.0;
  ImuOptions zero_amplitudes = off;
  zero_amplitudes.vibration.engine_idle_rpm = 1234.0;  // shapes changed, every amplitude 0
  zero_amplitudes.vibration.road[1].hz = 17.0;
  EXPECT_FALSE(zero_scale.vibration.enabled());
  EXPECT_FALSE(zero_amplitudes.vibration.enabled());
  EXPECT_TRUE(same_bits(generate_imu(truth, kFrame, zero_scale, 21, kConv), ref));
  EXPECT_TRUE(same_bits(generate_imu(truth, kFrame, zero_amplitudes, 21, kConv), ref));
  ImuOptions car = off;
  car.vibration = vibration_preset("car");
  EXPECT_TRUE(car.vibration.enabled());
  EXPECT_FALSE(same_bits(generate_imu(truth, kFrame, car, 21, kConv), ref));
}

// The sensor noise draws do not move when the vibration is switched on: with a purely additive
// error model (white noise only), on - off is exactly the vibration alone, sample by sample.
TEST(Vibration, HasItsOwnRandomStreamAndIsDeterministicBySeed) {
  const auto truth = test::circle_truth(20.0, 0.002, 25.0, 10.0);
  ImuOptions noisy = imu_preset("ideal");
  noisy.gyro_arw_deg_sqrt_h = 0.3;
  noisy.accel_vrw_mps_sqrt_h = 0.05;
  ImuOptions ideal = imu_preset("ideal");
  for (ImuOptions* o : {&noisy, &ideal}) o->vibration = vibration_preset("car");
  const auto noisy_on = generate_imu(truth, kFrame, noisy, 8, kConv);
  const auto ideal_on = generate_imu(truth, kFrame, ideal, 8, kConv);
  noisy.vibration = ideal.vibration = VibrationOptions{};
  const auto noisy_off = generate_imu(truth, kFrame, noisy, 8, kConv);
  const auto ideal_off = generate_imu(truth, kFrame, ideal, 8, kConv);
  ASSERT_EQ(noisy_on.size(), ideal_on.size());
  double max_diff = 0.0, max_vib = 0.0;
  for (std::size_t i = 0; i < noisy_on.size(); ++i) {
    const Eigen::Vector3d vib = ideal_on[i].dtheta_b_rad - ideal_off[i].dtheta_b_rad;
    max_vib = std::max(max_vib, vib.norm());
    max_diff = std::max(max_diff, ((noisy_on[i].dtheta_b_rad - noisy_off[i].dtheta_b_rad) - vib).norm());
  }
  EXPECT_GT(max_vib, 1e-4);     // the car's vibration is there (> 0.6 deg/s in one sample)
  EXPECT_LT(max_diff, 1e-15);   // and the noise under it is the same draws
  noisy.vibration = vibration_preset("car");
  EXPECT_TRUE(same_bits(generate_imu(truth, kFrame, noisy, 8, kConv), noisy_on));   // same seed, same stream
  EXPECT_FALSE(same_bits(generate_imu(truth, kFrame, noisy, 9, kConv), noisy_on));  // another seed, another
}

TEST(Vibration, PresetsAndBadOptions) {
  const VibrationOptions car = vibration_preset("car"), robot = vibration_preset("robot");
  EXPECT_FALSE(vibration_preset("off").enabled());
  EXPECT_TRUE(car.validate().empty());
  EXPECT_TRUE(robot.validate().empty());
  EXPECT_TRUE(robot.enabled());
  EXPECT_EQ(robot.engine_gyro_rms_deg_s, Eigen::Vector3d::Zero());  // an electric robot has no engine
  for (int m = 0; m < kRoadModes; ++m) {
    EXPECT_LT(robot.road[m].gyro_rms_deg_s.maxCoeff(), car.road[m].gyro_rms_deg_s.maxCoeff() + 1e-12);
    EXPECT_LE((robot.road[m].accel_rms_mps2 - 0.25 * car.road[m].accel_rms_mps2).norm(), 1e-12);
  }
  EXPECT_THROW(vibration_preset("truck"), std::runtime_error);
  VibrationOptions bad;
  bad.road[1].damping = 1.5;
  bad.engine_gyro_rms_deg_s.x() = -1.0;
  const auto e = bad.validate();
  ASSERT_EQ(e.size(), 2u);
  EXPECT_NE(e[0].find("engine_gyro_rms_deg_s"), std::string::npos) << e[0];
  EXPECT_NE(e[1].find("road2_damping"), std::string::npos) << e[1];
  EXPECT_THROW(ImuVibration(bad, 100.0, 1), std::runtime_error);
  EXPECT_THROW(ImuVibration(VibrationOptions{}, 0.0, 1), std::runtime_error);
}

}  // namespace
}  // namespace winta::sim

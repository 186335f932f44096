// Time correlation of the simulated GNSS error. Per axis the FIX error normalised by its sigma is
//   x_t = sqrt(f) z_t + sqrt(1 - f) w_t,   f = gm^2 / (gm^2 + white^2),
// z a unit first-order Gauss-Markov process (z_{t+dt} = phi z_t + sqrt(1 - phi^2) n, phi = e^{-dt/tau})
// and w white, so its autocorrelation is rho(0) = 1 and rho(lag) = f exp(-lag / tau) for lag > 0.
// The tolerance is derived, not typed: the sample autocorrelation r_k of S independent series of
// N epochs has, to first order (Bartlett's formula, Box & Jenkins eq. 2.1.13),
//   Var(r_k) = 1/(S N) sum_m [rho_m^2 + rho_{m+k} rho_{m-k} - 4 rho_k rho_m rho_{m-k} + 2 rho_k^2 rho_m^2],
// and each lag must lie within 4 standard deviations (a correct simulator fails one lag with
// probability ~6e-5; the seeds are fixed, so the test is deterministic).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/gnss/gnss_generator.h"
#include "sim/gnss/gnss_test_util.h"

namespace winta::sim {
namespace {

const LocalNedFrame kFrame(Geodetic{30.5 * kDegToRad, 114.3 * kDegToRad, 20.0});

double bartlett_variance(const std::vector<double>& rho, int k, double samples) {
  const auto r = [&](int m) { return static_cast<std::size_t>(std::abs(m)) < rho.size() ? rho[std::abs(m)] : 0.0; };
  const int M = static_cast<int>(rho.size()) - 1;
  double s = 0.0;
  for (int m = -M; m <= M; ++m)
    s += r(m) * r(m) + r(m + k) * r(m - k) - 4.0 * r(k) * r(m) * r(m - k) + 2.0 * r(k) * r(k) * r(m) * r(m);
  return s / samples;
}

TEST(GnssErrorCorrelation, FixErrorAutocorrelationIsGaussMarkov) {
  GnssOptions o;
  o.rate_hz = 2.0;       // dt = 0.5 s: the decay per epoch must use the epoch spacing
  o.fix.gm_tau_s = 20.0;  // short enough for many correlation times per run
  o.fix.ppm = 0.0;
  const double dt = 1.0 / o.rate_hz, tau = o.fix.gm_tau_s;
  const int kRuns = 10, kEpochs = 8000;
  const std::vector<int> lags = {1, 10, 20, 40, 80};  // epochs: 0.5 s, tau/4, tau/2, tau, 2 tau

  // per axis: sums of x_t x_{t+k} and their counts, pooled over runs
  std::vector<Eigen::Vector3d> sum(lags.size() + 1, Eigen::Vector3d::Zero());
  std::vector<double> pairs(lags.size() + 1, 0.0);
  for (int run = 0; run < kRuns; ++run) {
    const auto truth = test::static_pose(0.0, (kEpochs - 1) * dt, Eigen::Vector3d::Zero());
    const GnssResult r = generate_gnss(truth, Mounting{}, kFrame, o, {}, 500 + run);
    ASSERT_EQ(r.trace.size(), static_cast<std::size_t>(kEpochs));
    std::vector<Eigen::Vector3d> x;
    for (const auto& tr : r.trace) {
      ASSERT_TRUE(tr.has_sample && tr.status == GnssStatus::Fix && !tr.multipath) << "t=" << tr.t_s;
      x.push_back(tr.error_ned_m.cwiseQuotient(tr.true_sigma_ned_m));
    }
    for (std::size_t j = 0; j <= lags.size(); ++j) {
      const int k = j == 0 ? 0 : lags[j - 1];
      for (int t = 0; t + k < kEpochs; ++t) sum[j] += x[t].cwiseProduct(x[t + k]);
      pairs[j] += kEpochs - k;
    }
  }

  const double f_h = std::pow(o.fix.gm_h_m / o.fix.total_h_m(), 2), f_v = std::pow(o.fix.gm_v_m / o.fix.total_v_m(), 2);
  ASSERT_NEAR(f_h, f_v, 1e-12);  // one model for all three axes (true for the defaults)
  const double phi = std::exp(-dt / tau);
  std::vector<double> rho(static_cast<std::size_t>(lags.back() + 40 * tau / dt), 0.0);
  rho[0] = 1.0;
  for (std::size_t m = 1; m < rho.size(); ++m) rho[m] = f_h * std::pow(phi, static_cast<double>(m));

  const Eigen::Vector3d c0 = sum[0] / pairs[0];
  EXPECT_NEAR(c0.mean(), 1.0, 0.05);  // normalised by the honest sigma
  for (std::size_t j = 1; j <= lags.size(); ++j) {
    const int k = lags[j - 1];
    const Eigen::Vector3d rk = (sum[j] / pairs[j]).cwiseQuotient(c0);
    const double r_mean = rk.mean();  // three independent axes
    const double sd = std::sqrt(bartlett_variance(rho, k, 3.0 * kRuns * kEpochs));
    const double expected = f_h * std::exp(-k * dt / tau);
    std::printf("[ measured ] lag %5.1f s: r = %.4f (N %.4f E %.4f D %.4f), f exp(-lag/tau) = %.4f, sd %.4f\n",
                k * dt, r_mean, rk.x(), rk.y(), rk.z(), expected, sd);
    EXPECT_NEAR(r_mean, expected, 4.0 * sd) << "lag " << k * dt << " s";
  }
}

}  // namespace
}  // namespace winta::sim

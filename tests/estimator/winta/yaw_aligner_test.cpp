// Windowed yaw alignment (Eq. 8-11): exact recovery, Monte-Carlo spread vs the LS prediction,
// Ceres vs closed form, far starts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/random.h"
#include "core/rotation.h"
#include "estimator/winta/yaw_aligner.h"

namespace winta::est {
namespace {

Eigen::Matrix3d Rz(double y) { return Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

// l-frame antenna points on a gentle curve, mapped to n by (yaw, t), optional GNSS noise.
std::vector<AlignPoint> make_points(int n, double yaw, const Eigen::Vector3d& t, double speed, double curvature,
                                    double sigma, Rng* rng, const std::vector<double>& weights = {}) {
  std::vector<AlignPoint> pts;
  for (int k = 0; k < n; ++k) {
    const double s = speed * k;  // 1 Hz
    AlignPoint p;
    p.p_l_m = Eigen::Vector3d(s, 0.5 * curvature * s * s, 0.1 * k);
    p.p_n_m = t + Rz(yaw) * p.p_l_m;
    if (rng) p.p_n_m += sigma * Eigen::Vector3d(rng->normal(), rng->normal(), rng->normal());
    p.weight = weights.empty() ? 1.0 : weights[k];
    p.sigma_m = sigma;
    pts.push_back(p);
  }
  return pts;
}

TEST(YawAligner, ClosedFormRecoversPlantedYawAndTranslationExactly) {
  for (double yaw_deg : {-179.0, -90.0, 0.0, 37.0, 170.0}) {
    const double yaw = yaw_deg * kDegToRad;
    const Eigen::Vector3d t(12.5, -7.25, 3.0);
    const auto pts = make_points(6, yaw, t, 2.0, 0.05, 0.0, nullptr, {1, 0.5, 0.2, 1, 0.7, 0.3});
    const AlignmentResult r = align_closed_form(pts);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_NEAR(wrap_pi(r.yaw_rad - yaw), 0.0, 1e-12);
    EXPECT_NEAR((r.t_n_m - t).norm(), 0.0, 1e-10);
    EXPECT_NEAR(r.residual_rms_m, 0.0, 1e-10);
    EXPECT_EQ(r.pairs, 6);
  }
}

TEST(YawAligner, CeresRecoversPlantedYawExactlyFromNearbyStart) {
  const double yaw = 37.0 * kDegToRad;
  const Eigen::Vector3d t(1, 2, 3);
  const auto pts = make_points(8, yaw, t, 1.5, 0.0, 0.0, nullptr);
  const AlignmentResult r = align_ceres(pts, yaw + 0.2, Eigen::Vector3d::Zero(), 50);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NEAR(wrap_pi(r.yaw_rad - yaw), 0.0, 1e-9);
  EXPECT_NEAR((r.t_n_m - t).norm(), 0.0, 1e-7);
  EXPECT_GT(r.iterations, 0);
}

TEST(YawAligner, CeresAgreesWithClosedFormOnNoisyWindows) {
  Rng rng(42, RandomStream::MonteCarlo);
  for (int trial = 0; trial < 20; ++trial) {
    const auto pts = make_points(10, 1.0, Eigen::Vector3d(3, 4, 5), 2.0, 0.02, 0.05, &rng,
                                 {1, .9, .8, .7, .6, .5, .4, .3, .2, .1});
    const AlignmentResult cf = align_closed_form(pts);
    // Ceres from a perturbed start must land on the closed-form minimiser
    const AlignmentResult ce = align_ceres(pts, cf.yaw_rad + 0.3, cf.t_n_m + Eigen::Vector3d(1, -1, 0.5), 50);
    ASSERT_TRUE(cf.ok && ce.ok);
    EXPECT_NEAR(wrap_pi(ce.yaw_rad - cf.yaw_rad), 0.0, 1e-8);
    EXPECT_NEAR((ce.t_n_m - cf.t_n_m).norm(), 0.0, 1e-6);
    EXPECT_NEAR(ce.cost, cf.cost, 1e-10 + 1e-8 * cf.cost);
    EXPECT_LE(cf.cost, ce.cost + 1e-12);  // the closed form is the exact minimiser
  }
}

TEST(YawAligner, ConvergesFrom170DegreeInitialErrorViaClosedForm) {
  const double yaw = 170.0 * kDegToRad;
  Rng rng(7, RandomStream::MonteCarlo);
  const auto pts = make_points(10, yaw, Eigen::Vector3d(-30, 40, 1), 1.0, 0.0, 0.01, &rng);
  // the pipeline's path: closed form, then Ceres from it
  const AlignmentResult w = align_window(pts, 20);
  ASSERT_TRUE(w.ok);
  EXPECT_LT(std::abs(wrap_pi(w.yaw_rad - yaw)), 0.5 * kDegToRad);
  // Plain Ceres from yaw 0 and t 0, a 170 deg error: it only lands if the iterations suffice
  // to climb around the periodic cost; started near the cost maximum (yaw + 180 deg with the
  // matching t) the gradient in yaw vanishes and it stays on the wrong stationary point.
  const AlignmentResult from_zero = align_ceres(pts, 0.0, Eigen::Vector3d::Zero(), 3);
  EXPECT_GT(std::abs(wrap_pi(from_zero.yaw_rad - yaw)), 5.0 * kDegToRad)
      << "3 iterations from a 170 deg error unexpectedly converged";
  const AlignmentResult from_zero_50 = align_ceres(pts, 0.0, Eigen::Vector3d::Zero(), 50);
  std::printf("plain Ceres from yaw 0 (170 deg error): 3 it -> %.3f deg, 50 it (%d used) -> %.3f deg\n",
              from_zero.yaw_rad * kRadToDeg, from_zero_50.iterations, from_zero_50.yaw_rad * kRadToDeg);
  const double bad = wrap_pi(w.yaw_rad + kPi);
  AlignmentResult probe;
  probe.yaw_rad = bad;
  // translation that makes the centroids coincide for the flipped yaw
  Eigen::Vector3d g_bar = Eigen::Vector3d::Zero(), a_bar = Eigen::Vector3d::Zero();
  for (const auto& p : pts) {
    g_bar += p.p_n_m / pts.size();
    a_bar += p.p_l_m / pts.size();
  }
  const AlignmentResult at_max = align_ceres(pts, bad, g_bar - Rz(bad) * a_bar, 50);
  EXPECT_GT(std::abs(wrap_pi(at_max.yaw_rad - yaw)), 170.0 * kDegToRad) << "Ceres escaped the stationary point";
  EXPECT_GT(at_max.cost, 100.0 * w.cost);
}

// Yaw spread over seeds vs sigma / (v sqrt(N(N^2-1)/12)) on a straight line (REFERENCE.md).
TEST(YawAligner, MonteCarloSpreadMatchesStraightLineLimit) {
  const int N = 10, runs = 2000;
  const double v = 1.0, sigma = 0.01, yaw = 0.3;
  const double predicted = sigma / (v * std::sqrt(N * (N * N - 1) / 12.0));
  Rng rng(2024, RandomStream::MonteCarlo);
  double s2 = 0.0, mean = 0.0;
  double pred_sandwich = 0.0;
  for (int r = 0; r < runs; ++r) {
    const auto pts = make_points(N, yaw, Eigen::Vector3d(5, 5, 0), v, 0.0, sigma, &rng);
    const AlignmentResult a = align_window(pts, 10);
    const double e = wrap_pi(a.yaw_rad - yaw);
    mean += e / runs;
    s2 += e * e / runs;
    pred_sandwich = a.yaw_sigma_pred_rad;
  }
  const double sd = std::sqrt(s2 - mean * mean);
  EXPECT_NEAR(predicted, 0.063 * kDegToRad, 0.001 * kDegToRad);  // REFERENCE: 0.063 deg
  EXPECT_NEAR(pred_sandwich / predicted, 1.0, 1e-9);
  EXPECT_NEAR(sd / predicted, 1.0, 0.08) << "sd " << sd << " predicted " << predicted;  // 2000 runs: ~1.6 % std
  EXPECT_LT(std::abs(mean), 4.0 * predicted / std::sqrt(runs));
}

// With unequal weights and unequal noise the spread must match the sandwich covariance.
TEST(YawAligner, MonteCarloSpreadMatchesWeightedLsCovariance) {
  const int N = 8, runs = 2000;
  const std::vector<double> sig = {0.01, 0.03, 0.01, 0.05, 0.02, 0.01, 0.04, 0.01};
  const std::vector<double> w = {1.0, 0.2, 0.9, 0.1, 0.5, 1.0, 0.3, 0.8};  // deliberately not 1/sigma^2
  Rng rng(99, RandomStream::MonteCarlo);
  double s2 = 0.0, pred = 0.0;
  for (int r = 0; r < runs; ++r) {
    auto pts = make_points(N, -2.0, Eigen::Vector3d::Zero(), 2.0, 0.03, 0.0, nullptr, w);
    for (int k = 0; k < N; ++k) {
      pts[k].sigma_m = sig[k];
      pts[k].p_n_m += sig[k] * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
    }
    const AlignmentResult a = align_closed_form(pts);
    s2 += std::pow(wrap_pi(a.yaw_rad + 2.0), 2) / runs;
    pred = a.yaw_sigma_pred_rad;
  }
  EXPECT_NEAR(std::sqrt(s2) / pred, 1.0, 0.08);
}

TEST(YawAligner, UnobservableWithoutHorizontalSpread) {
  std::vector<AlignPoint> pts(5);
  for (int k = 0; k < 5; ++k) pts[k].p_n_m = Eigen::Vector3d(1, 2, k);
  EXPECT_FALSE(align_closed_form(pts).ok);
  EXPECT_FALSE(align_window(std::vector<AlignPoint>(1), 5).ok);
}

}  // namespace
}  // namespace winta::est

namespace winta::est {
namespace {

TEST(YawCrb, StraightLineClosedForm) {
  // N equally spaced points (spacing d) on a line with isotropic sigma: I = sum (x_k - x_bar)^2 /
  // sigma^2 = d^2 N (N^2 - 1) / 12 / sigma^2 (REFERENCE: sigma / (v sqrt(N(N^2-1)/12)) at 1 Hz)
  for (int n : {3, 10, 20}) {
    std::vector<AlignPoint> pts = make_points(n, 0.3, Eigen::Vector3d(1, 2, 3), 1.5, 0.0, 0.02, nullptr);
    const double expected = 0.02 / (1.5 * std::sqrt(n * (n * n - 1.0) / 12.0));
    EXPECT_NEAR(yaw_crb_sigma_rad(pts), expected, 1e-12 * expected) << n;
  }
  // no spread: unobservable
  std::vector<AlignPoint> still = make_points(5, 0.3, Eigen::Vector3d::Zero(), 0.0, 0.0, 0.02, nullptr);
  EXPECT_TRUE(std::isinf(yaw_crb_sigma_rad(still)));
}

TEST(YawCrb, MatchesTheMonteCarloSpreadOfTheOptimallyWeightedSolution) {
  // with weights 1/sigma^2 the closed form is the ML estimator: its spread reaches the bound
  Rng rng(5, RandomStream::Estimator);
  const double sigma = 0.02;
  double sum2 = 0.0;
  const int runs = 2000;
  double crb = 0.0;
  for (int r = 0; r < runs; ++r) {
    const auto pts = make_points(10, 0.7, Eigen::Vector3d(3, -1, 0), 1.0, 0.02, sigma, &rng);
    crb = yaw_crb_sigma_rad(pts);
    const AlignmentResult a = align_closed_form(pts);
    sum2 += std::pow(wrap_pi(a.yaw_rad - 0.7), 2);
  }
  // sample std of 2000 draws: relative standard error ~ 1/sqrt(2*2000) = 1.6 %; 5 % is > 3 sigma
  EXPECT_NEAR(std::sqrt(sum2 / runs) / crb, 1.0, 0.05);
}

}  // namespace
}  // namespace winta::est

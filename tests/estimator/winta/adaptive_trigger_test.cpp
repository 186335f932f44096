// Adaptive trigger (Eq. 1-5), GNSS quality filter (Eq. 1, 10) and options validation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "estimator/winta/adaptive_trigger.h"
#include "estimator/winta/gnss_quality.h"
#include "estimator/winta/winta_options.h"

namespace winta::est {
namespace {

// Positions along north whose consecutive displacements are `d` (N = d.size() + 1 epochs).
std::vector<Eigen::Vector3d> path(const std::vector<double>& d, double scale = 1.0) {
  std::vector<Eigen::Vector3d> p{Eigen::Vector3d::Zero()};
  for (double x : d) p.push_back(p.back() + Eigen::Vector3d(scale * x, 0, 0));
  return p;
}

TEST(Pearson, EqualsHandComputation) {
  // mu_a = 2.5, mu_b = 5; sum dev products = 11, sum sq = 5 and 26 -> 11 / sqrt(130)
  EXPECT_NEAR(pearson_correlation({1, 2, 3, 4}, {2, 4, 5, 9}), 11.0 / std::sqrt(130.0), 1e-15);
  EXPECT_NEAR(pearson_correlation({1, 2, 3}, {3, 2, 1}), -1.0, 1e-15);
  EXPECT_NEAR(pearson_correlation({1, 2, 3}, {10, 20, 30}), 1.0, 1e-15);
  EXPECT_TRUE(std::isnan(pearson_correlation({1, 1, 1}, {1, 2, 3})));  // zero variance
  EXPECT_TRUE(std::isnan(pearson_correlation({1}, {1})));
  EXPECT_TRUE(std::isnan(pearson_correlation({1, 2}, {1, 2, 3})));
}

TEST(Trigger, DisplacementMagnitudesAreEq3) {
  const auto v = displacement_magnitudes({{0, 0, 0}, {3, 4, 0}, {3, 4, 2}});
  ASSERT_EQ(v.size(), 2u);
  EXPECT_DOUBLE_EQ(v[0], 5.0);
  EXPECT_DOUBLE_EQ(v[1], 2.0);
}

TEST(Trigger, AcceptsConsistentAcceleratingWindow) {
  WintaOptions o;
  const std::vector<double> d = {1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0};
  const std::vector<double> dl = {1.02, 1.49, 2.01, 2.52, 2.98, 3.5, 4.01, 4.49, 5.02};
  const TriggerDecision t = evaluate_trigger(std::vector<double>(10, 0.02), path(d), path(dl), o);
  EXPECT_TRUE(t.accept) << t.reason;
  EXPECT_EQ(t.reason, "accept");
  EXPECT_NEAR(t.sigma_bar_m, 0.02, 1e-15);
  EXPECT_NEAR(t.eta, pearson_correlation(dl, d), 1e-15);
  EXPECT_FALSE(t.eta_degenerate);
  EXPECT_NEAR(t.distance_m, 27.0, 1e-12);
}

TEST(Trigger, RejectsEachFailedCondition) {
  WintaOptions o;
  const std::vector<double> d = {1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0};
  const std::vector<double> good(10, 0.02);
  // Eq. (2): mean composite sigma at/above tau_sigma
  std::vector<double> noisy(10, 0.02);
  noisy[3] = 0.02 + 10 * o.tau_sigma_m;
  EXPECT_EQ(evaluate_trigger(noisy, path(d), path(d), o).reason, "sigma_bar_above_tau");
  // Eq. (4): same magnitudes, shuffled order -> same mean, low correlation
  std::vector<double> shuffled = {3.0, 5.0, 1.0, 4.5, 2.0, 1.5, 4.0, 2.5, 3.5};
  const TriggerDecision s = evaluate_trigger(good, path(d), path(shuffled), o);
  EXPECT_EQ(s.reason, "eta_below_tau");
  EXPECT_NEAR(s.eta, pearson_correlation(shuffled, d), 1e-15);
  EXPECT_LT(s.eta, o.tau_eta);
  // static vehicle: yaw unobservable
  const std::vector<double> still(9, 0.001);
  EXPECT_EQ(evaluate_trigger(good, path(still), path(still), o).reason, "not_moving");
  // LIO at half the scale: perfectly correlated but inconsistent
  const TriggerDecision h = evaluate_trigger(good, path(d), path(d, 0.5), o);
  EXPECT_EQ(h.reason, "speed_mismatch");
  EXPECT_GT(h.eta, 0.999);
  // too short
  EXPECT_EQ(evaluate_trigger({0.01, 0.01}, path({1}), path({1}), o).reason, "too_few_epochs");
}

TEST(Trigger, ConstantSpeedUsesTheDegenerateGuard) {
  WintaOptions o;
  // constant 5 m/s with 1 cm GNSS jitter: PCC would correlate noise only
  const std::vector<double> dg = {5.01, 4.99, 5.0, 5.02, 4.98, 5.0, 5.01, 4.99, 5.0};
  const std::vector<double> dl(9, 5.0);
  const TriggerDecision t = evaluate_trigger(std::vector<double>(10, 0.015), path(dg), path(dl), o);
  EXPECT_TRUE(t.accept) << t.reason;
  EXPECT_TRUE(t.eta_degenerate);
  EXPECT_DOUBLE_EQ(t.eta, 1.0);
  EXPECT_NEAR(t.std_floor_m, std::max(o.pcc_min_std_m, o.pcc_noise_factor * std::sqrt(2.0) * 0.015), 1e-15);
  // constant speed, but LIO 30 % short: the guard rejects
  const TriggerDecision m = evaluate_trigger(std::vector<double>(10, 0.015), path(dg), path(dl, 0.7), o);
  EXPECT_FALSE(m.accept);
  EXPECT_EQ(m.reason, "speed_mismatch");
}

TEST(GnssQuality, CompositeSigmaAndQualityFactor) {
  GnssSample g;
  g.sigma_ned_m = {0.02, 0.03, 0.04};
  EXPECT_DOUBLE_EQ(composite_sigma_m(g), 0.03 + 0.02);           // Eq. (1)
  EXPECT_DOUBLE_EQ(gnss_quality_factor(g), 1.0 / (1.0 + 0.05));  // Eq. (10)
}

TEST(GnssQuality, FilterDropsFloatSingleAndLargeSigma) {
  WintaOptions on;
  WintaOptions off;
  off.quality_filter = false;
  auto epoch = [](GnssStatus s, double sigma) {
    GnssSample g;
    g.status = s;
    g.sigma_ned_m = Eigen::Vector3d::Constant(sigma);
    return g;
  };
  EXPECT_TRUE(gnss_epoch_usable(epoch(GnssStatus::Fix, 0.01), on));
  EXPECT_FALSE(gnss_epoch_usable(epoch(GnssStatus::Float, 0.01), on));
  EXPECT_FALSE(gnss_epoch_usable(epoch(GnssStatus::Single, 0.01), on));
  EXPECT_FALSE(gnss_epoch_usable(epoch(GnssStatus::Dgps, 0.01), on));
  EXPECT_FALSE(gnss_epoch_usable(epoch(GnssStatus::Fix, 0.5), on));  // sigma_k = 0.75 > 0.10
  EXPECT_FALSE(gnss_epoch_usable(epoch(GnssStatus::None, 0.01), on));
  // no_quality_filter ablation: everything with a position is used
  EXPECT_TRUE(gnss_epoch_usable(epoch(GnssStatus::Float, 0.3), off));
  EXPECT_TRUE(gnss_epoch_usable(epoch(GnssStatus::Single, 2.0), off));
  EXPECT_TRUE(gnss_epoch_usable(epoch(GnssStatus::Fix, 0.5), off));
  EXPECT_FALSE(gnss_epoch_usable(epoch(GnssStatus::None, 0.01), off));
  // threshold is inclusive of min_status: accepting FLOAT too
  on.min_status = GnssStatus::Float;
  EXPECT_TRUE(gnss_epoch_usable(epoch(GnssStatus::Float, 0.01), on));
}

TEST(WintaOptionsValidate, NamesEachBadField) {
  EXPECT_TRUE(WintaOptions{}.validate().empty());
  WintaOptions o;
  o.window_size = 2;
  o.injection_weight = 0.0;
  o.w_min = -1.0;
  const auto bad = o.validate();
  ASSERT_EQ(bad.size(), 3u);
  auto has = [&bad](const std::string& f) {
    return std::any_of(bad.begin(), bad.end(), [&f](const std::string& b) { return b.rfind(f, 0) == 0; });
  };
  EXPECT_TRUE(has("window_size"));
  EXPECT_TRUE(has("injection_weight"));
  EXPECT_TRUE(has("w_min"));
}

}  // namespace
}  // namespace winta::est

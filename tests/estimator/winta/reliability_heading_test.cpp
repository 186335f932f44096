// Reliability check (heading variation within the window) and the Eq. (12) heading update.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/random.h"
#include "core/rotation.h"
#include "estimator/winta/heading_update.h"
#include "estimator/winta/reliability_check.h"

namespace winta::est {
namespace {

Eigen::Matrix3d Rz(double y) { return Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

// Straight line at 2 m/s, 10 epochs; the second half (k >= 5) optionally rotated by `kink` about
// the pair k = 4 in n (an inconsistent GNSS segment, e.g. multipath drift).
std::vector<AlignPoint> window(double yaw, double kink, double sigma, Rng* rng) {
  std::vector<AlignPoint> pts;
  for (int k = 0; k < 10; ++k) {
    AlignPoint p;
    p.p_l_m = Eigen::Vector3d(2.0 * k, 0.0, 0.0);
    p.p_n_m = Rz(yaw) * p.p_l_m;
    pts.push_back(p);
  }
  const Eigen::Vector3d pivot = pts[4].p_n_m;
  for (int k = 5; k < 10; ++k) pts[k].p_n_m = pivot + Rz(kink) * (pts[k].p_n_m - pivot);
  for (auto& p : pts) {
    p.sigma_m = sigma;
    if (rng) p.p_n_m += sigma * Eigen::Vector3d(rng->normal(), rng->normal(), rng->normal());
  }
  return pts;
}

TEST(Reliability, AcceptsConsistentWindow) {
  WintaOptions o;
  Rng rng(5, RandomStream::MonteCarlo);
  const auto pts = window(0.8, 0.0, 0.01, &rng);
  const AlignmentResult a = align_closed_form(pts);
  const ReliabilityResult r = check_reliability(pts, a, o);
  EXPECT_TRUE(r.ok) << r.reason;
  EXPECT_LT(r.yaw_diff_rad, r.threshold_rad);
  EXPECT_GE(r.threshold_rad, o.reliability_max_yaw_diff_rad);
}

TEST(Reliability, RejectsAKinkedWindowWithTheKnownHalfYaws) {
  WintaOptions o;
  const double kink = 2.0 * kDegToRad;
  const auto pts = window(0.8, kink, 0.01, nullptr);
  const AlignmentResult a = align_closed_form(pts);
  const ReliabilityResult r = check_reliability(pts, a, o);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.reason, "yaw_variation");
  // noise-free: the halves (split at equal distance: pairs 0..5 and 5..9) see 0.8 and 0.8 + kink
  // except that pair 5 belongs to both; the second half is exactly rotated by kink
  EXPECT_NEAR(wrap_pi(r.yaw_second_rad - 0.8), kink, 1e-12);
  EXPECT_GT(r.yaw_diff_rad, 0.5 * kink);
}

TEST(Reliability, RejectsLargeResidual) {
  WintaOptions o;
  Rng rng(6, RandomStream::MonteCarlo);
  const auto pts = window(0.1, 0.0, 0.5, &rng);  // 0.5 m noise: Delta P ~ 0.6 m > 0.2 m
  const AlignmentResult a = align_closed_form(pts);
  ASSERT_GT(a.residual_rms_m, o.reliability_max_residual_m);
  EXPECT_EQ(check_reliability(pts, a, o).reason, "residual_too_large");
}

TEST(HeadingUpdate, Eq12WithFloorsAndInjectionWeight) {
  WintaOptions o;
  o.sigma0_rad_per_m = 0.2;
  o.sigma_psi_min_rad = 0.001;
  HeadingSigma h = heading_sigma(0.05, 0.0, o);  // 0.2 * 0.05 = 0.01 rad
  EXPECT_DOUBLE_EQ(h.eq12_rad, 0.01);
  EXPECT_DOUBLE_EQ(h.sigma_psi_rad, 0.01);
  EXPECT_DOUBLE_EQ(h.injected_rad, 0.01);
  h = heading_sigma(0.0, 0.0, o);  // Delta P = 0 (noise-free) never gives a zero sigma
  EXPECT_DOUBLE_EQ(h.sigma_psi_rad, 0.001);
  // the paper's Eq. 12 alone (the default): no geometric floor
  EXPECT_DOUBLE_EQ(heading_sigma(0.001, 0.004, o).sigma_psi_rad, 0.001);
  o.geometric_sigma_floor = true;  // winta_gil_consistent: the geometric floor wins
  EXPECT_DOUBLE_EQ(heading_sigma(0.001, 0.004, o).sigma_psi_rad, 0.004);
  o.geometric_sigma_floor = false;
  o.injection_weight = 0.5;  // half_weight: information halved -> variance doubled
  EXPECT_NEAR(heading_sigma(0.05, 0.0, o).injected_rad, 0.01 * std::sqrt(2.0), 1e-15);
}

TEST(HeadingUpdate, BodyYawComposesLioAttitudeWithPsi) {
  const Eigen::Quaterniond q_l_b = quat_from_euler(0.02, -0.03, 1.0);
  EXPECT_NEAR(wrap_pi(body_yaw_rad(0.5, q_l_b) - 1.5), 0.0, 1e-12);
  EXPECT_NEAR(wrap_pi(body_yaw_rad(3.0, q_l_b) - wrap_pi(4.0)), 0.0, 1e-12);
}

}  // namespace
}  // namespace winta::est

namespace winta::est {

// Re-used GNSS information (math.md): the surplus-information rule and the informativeness gate.
TEST(HeadingUpdate, InjectsOnlyTheInformationTheFilterLacks) {
  WintaOptions o;  // winta_gil_consistent's additions (WintaConsistency defaults): discount on, gate 0.8
  o.discount_reused_gnss = true;
  o.informative_sigma_ratio = 0.8;
  const double s = 0.001, P_sigma = 0.002;
  InjectionDecision d = decide_injection(s, P_sigma, o);
  ASSERT_TRUE(d.inject);
  EXPECT_DOUBLE_EQ(d.sigma_ratio, 0.5);
  EXPECT_NEAR(d.sigma_rad, s / std::sqrt(0.75), 1e-15);
  // the posterior yaw variance of the scalar update is exactly the window's own variance
  const double post = 1.0 / (1.0 / (P_sigma * P_sigma) + 1.0 / (d.sigma_rad * d.sigma_rad));
  EXPECT_NEAR(post, s * s, 1e-18);
  EXPECT_FALSE(decide_injection(0.9 * P_sigma, P_sigma, o).inject);  // above the 0.8 gate
  o.informative_sigma_ratio = 0.0;
  EXPECT_TRUE(decide_injection(0.9 * P_sigma, P_sigma, o).inject);
  EXPECT_FALSE(decide_injection(1.1 * P_sigma, P_sigma, o).inject);  // no surplus at all
  // paper behaviour: independent observation, always injected unchanged
  o.discount_reused_gnss = false;
  d = decide_injection(1.1 * P_sigma, P_sigma, o);
  EXPECT_TRUE(d.inject);
  EXPECT_DOUBLE_EQ(d.sigma_rad, 1.1 * P_sigma);
  // the paper's method (the WintaOptions defaults): always injected unchanged
  EXPECT_DOUBLE_EQ(decide_injection(5.0 * P_sigma, P_sigma, WintaOptions{}).sigma_rad, 5.0 * P_sigma);
  // unknown filter sigma: as is
  o.discount_reused_gnss = true;
  d = decide_injection(s, 0.0, o);
  EXPECT_TRUE(d.inject);
  EXPECT_DOUBLE_EQ(d.sigma_rad, s);
}

}  // namespace winta::est

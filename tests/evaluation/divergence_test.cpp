// Divergence (divergence.h): lost track beyond the bound and beyond the method's own sigma for
// the stated time, after it first came within the bound; never for an honest or a never-converged method.
#include "evaluation/divergence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/rotation.h"
#include "evaluation/heading_observations.h"

namespace winta::eval {
namespace {

// 1 Hz heading errors [deg] with a constant sigma [deg] (NaN sigma = no covariance).
std::vector<ErrorSample> series(const std::vector<double>& err_deg, double sigma_deg) {
  std::vector<ErrorSample> out;
  for (std::size_t k = 0; k < err_deg.size(); ++k) {
    ErrorSample e;
    e.t_s = static_cast<double>(k);
    e.has_attitude = true;
    e.heading_err_rad = err_deg[k] * kDegToRad;
    e.nees_heading = std::isfinite(sigma_deg) ? std::pow(err_deg[k] / sigma_deg, 2) : std::numeric_limits<double>::quiet_NaN();
    e.nees_position = std::numeric_limits<double>::quiet_NaN();
    out.push_back(e);
  }
  return out;
}

TEST(Divergence, AConfidentFilterThatLosesItsHeadingDiverges) {
  // 5 deg at the start (converged), then 120 deg for 30 s with a 1 deg sigma
  std::vector<double> e(5, 5.0);
  for (int k = 0; k < 30; ++k) e.push_back(120.0);
  const Divergence d = heading_divergence(series(e, 1.0), 0.0, DivergenceOptions{});
  ASSERT_TRUE(d.diverged);
  EXPECT_DOUBLE_EQ(d.t_begin_s, 5.0);
  EXPECT_DOUBLE_EQ(d.max_error, 120.0);
}

TEST(Divergence, ShortExcursionsHonestSigmasAndNeverConvergedAreNot) {
  std::vector<double> e(5, 2.0);
  for (int k = 0; k < 9; ++k) e.push_back(40.0);  // 9 s < 10 s
  for (int k = 0; k < 5; ++k) e.push_back(2.0);
  EXPECT_FALSE(heading_divergence(series(e, 1.0), 0.0, DivergenceOptions{}).diverged);
  // the same 120 deg loss with a 30 deg sigma: the filter knows (120 < 5 x 30)
  std::vector<double> f(5, 5.0);
  for (int k = 0; k < 30; ++k) f.push_back(120.0);
  EXPECT_FALSE(heading_divergence(series(f, 30.0), 0.0, DivergenceOptions{}).diverged);
  // an uncorrected 60 deg prior never came within the bound: not converged, not diverged
  EXPECT_FALSE(heading_divergence(series(std::vector<double>(60, 60.0), 1.0), 0.0, DivergenceOptions{}).diverged);
  // without a covariance the bound alone decides
  EXPECT_TRUE(heading_divergence(series(f, std::numeric_limits<double>::quiet_NaN()), 0.0, DivergenceOptions{}).diverged);
}

TEST(Divergence, PositionUsesItsThreeDofNees) {
  std::vector<ErrorSample> s;
  for (int k = 0; k < 40; ++k) {
    ErrorSample e;
    e.t_s = k;
    e.e_p_n_m = Eigen::Vector3d(k < 5 ? 0.1 : 50.0, 0.0, 0.0);
    e.nees_position = std::pow(e.e_p_n_m.x() / 2.0, 2);  // sigma 2 m along x
    s.push_back(e);
  }
  EXPECT_TRUE(position_divergence(s, 0.0, DivergenceOptions{}).diverged);
  for (auto& e : s) e.nees_position = std::pow(e.e_p_n_m.x() / 20.0, 2);  // 50 m < 5 x 20 m
  EXPECT_FALSE(position_divergence(s, 0.0, DivergenceOptions{}).diverged);
}

TEST(HeadingObservations, ErrorsCalibrationAndEfficiencyAgainstTruth) {
  TruthTrajectory truth;
  for (int k = 0; k <= 100; ++k) {
    TruthSample t;
    t.t_s = k;
    t.q_n_b = quat_from_euler(0, 0, 0.01 * k);
    truth.samples.push_back(t);
  }
  EvaluationContext ctx;
  ctx.motion_onset_s = 3.0;
  ctx.gnss_outages_s = {{40.0, 60.0}};
  // two observations 0.2 deg and -0.2 deg off, injected with 0.1 deg sigma, CRB 0.05 deg
  const double s = 0.1 * kDegToRad;
  std::vector<HeadingObservationRecord> obs = {{13.0, 0.13 + 0.2 * kDegToRad, s, 0.5 * s},
                                               {70.0, 0.70 - 0.2 * kDegToRad, s, 0.5 * s}};
  std::map<std::string, double> v;
  add_heading_observation_metrics(obs, truth, ctx, v);
  EXPECT_NEAR(v.at("winta_first_injection_after_onset_s"), 10.0, 1e-12);
  EXPECT_NEAR(v.at("winta_first_injection_after_recovery_s"), 10.0, 1e-12);
  EXPECT_NEAR(v.at("winta_window_yaw_error_rms_deg"), 0.2, 1e-9);
  EXPECT_NEAR(v.at("winta_sigma_calibration"), 2.0, 1e-9);   // errors are twice the sigma
  EXPECT_NEAR(v.at("winta_crb_efficiency"), 0.25, 1e-9);     // 0.05 / 0.2
}

}  // namespace
}  // namespace winta::eval

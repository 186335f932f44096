// GNSS position-error states of the EKF (EkfOptions::estimate_gnss_error): the closed-form
// Gauss-Markov propagation, the estimate of a planted constant GNSS offset, the position NEES of a
// static filter over a Monte-Carlo of seeds (against the same data through the white-noise model),
// and the reset on a status change.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <cmath>
#include <cstdio>

#include "core/random.h"
#include "core/rotation.h"
#include "estimator/ins/error_state_ekf.h"
#include "estimator/ins/test_drive.h"

namespace winta::est {
namespace {

// Wilson-Hilferty chi-square quantile for k dof at the standard-normal quantile z.
double chi2_quantile(double k, double z) {
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + z * std::sqrt(a), 3);
}

EkfOptions gm_options() {
  EkfOptions o;
  o.estimate_gnss_error = true;
  o.gnss_error_tau_s = 60.0;
  o.gnss_error_fraction = 0.5;
  // a navigation-grade-ish IMU so that the GNSS model, not the INS, dominates the position
  o.gyro_arw_deg_sqrt_h = 0.15;
  o.accel_vrw_mps_sqrt_h = 0.05;
  o.gyro_bias_sigma_deg_h = 5.0;
  o.accel_bias_sigma_mg = 0.2;
  o.gyro_bias_tau_s = o.accel_bias_tau_s = 1800.0;
  o.init_roll_pitch_sigma_deg = 0.2;
  o.init_gyro_bias_sigma_deg_h = 20.0;
  o.init_accel_bias_sigma_mg = 1.0;
  return o;
}

GnssSample fix_at(double t_s, const Eigen::Vector3d& p_n_m, const Eigen::Vector3d& sigma, GnssStatus st) {
  GnssSample g;
  g.t_s = t_s;
  g.p_n_m = p_n_m;
  g.sigma_ned_m = sigma;
  g.status = st;
  return g;
}

TEST(GnssErrorState, LayoutAndValidation) {
  EkfOptions o;
  EXPECT_TRUE(o.estimate_gnss_error);  // the default
  EXPECT_EQ(o.gnss_error_index(), 15);
  EXPECT_EQ(o.state_dim(), 18);
  o.estimate_gnss_error = false;
  EXPECT_EQ(o.state_dim(), 15);  // the paper's filter
  o.estimate_gnss_error = true;
  EXPECT_EQ(o.state_dim(), 18);
  o.estimate_scale_factors = true;
  EXPECT_EQ(o.gnss_error_index(), 21);
  EXPECT_EQ(o.state_dim(), 24);
  o.estimate_accel_misalignment = true;  // the six misalignment states come before e_G
  EXPECT_EQ(o.gnss_error_index(), 27);
  EXPECT_EQ(o.state_dim(), kStateDimMax);
  o.estimate_accel_misalignment = false;
  o.gnss_error_fraction = 1.0;  // no white part left: R = 0
  EXPECT_FALSE(o.validate().empty());
  o.gnss_error_fraction = 0.5;
  o.gnss_error_tau_s = 0.0;
  EXPECT_FALSE(o.validate().empty());
  o.gnss_error_tau_s = 60.0;
  EXPECT_TRUE(o.validate().empty());
  // the first fix's error is in both the position and the GNSS-error state: P(dp, e) = -f sigma^2
  const EkfMatrix P = initial_covariance(o, Eigen::Vector3d(0.01, 0.02, 0.03), 0.1);
  for (int i = 0; i < 3; ++i) {
    const double s2 = std::pow(0.01 * (i + 1), 2);
    EXPECT_DOUBLE_EQ(P(21 + i, 21 + i), 0.5 * s2);
    EXPECT_DOUBLE_EQ(P(P_ID + i, 21 + i), -0.5 * s2);
  }
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(Eigen::MatrixXd(P)).info(), Eigen::Success);
}

// Variance from 0: sigma^2 (1 - e^{-2t/tau}); mean: e^{-t/tau} (discretisation is the closed form).
TEST(GnssErrorState, PropagationMatchesClosedForm) {
  test::DriveProfile prof;
  prof.static_s = prof.total_s = 120.0;
  const test::SyntheticDrive d = test::make_drive(prof);
  const LocalNedFrame frame(d.origin);
  const EkfOptions o = gm_options();
  const Eigen::Vector3d sigma_g(0.01, 0.01, 0.02);
  EkfMatrix P0 = initial_covariance(o, sigma_g, 0.01);
  const int ge = o.gnss_error_index();
  P0.middleRows<3>(ge).setZero();
  P0.middleCols<3>(ge).setZero();
  ErrorStateEkf ekf(frame, o, d.truth.front(), ImuErrors{}, P0, GnssStatus::Fix);
  const double var_ss = o.gnss_error_fraction * sigma_g.z() * sigma_g.z();  // D axis
  for (std::size_t k = 0; k < 6000; ++k) {
    ekf.propagate(d.imu[k]);
    if ((k + 1) % 1000 == 0) {
      const double t = static_cast<double>(k + 1) * 0.01;
      const double expect = var_ss * (1.0 - std::exp(-2.0 * t / o.gnss_error_tau_s));
      EXPECT_NEAR(ekf.covariance()(ge + 2, ge + 2), expect, 1e-9 * var_ss) << "t = " << t;
      EXPECT_NEAR(ekf.covariance()(ge, ge), expect / 4.0, 1e-9 * var_ss) << "t = " << t;  // N: (1 cm / 2 cm)^2
      EXPECT_EQ(ekf.covariance()(ge, P_ID), 0.0);  // decoupled from the INS error propagation
    }
  }
}

TEST(GnssErrorState, EstimateDecaysWithTau) {
  test::DriveProfile prof;
  prof.static_s = prof.total_s = 40.0;
  const test::SyntheticDrive d = test::make_drive(prof);
  const LocalNedFrame frame(d.origin);
  const EkfOptions o = gm_options();
  const Eigen::Vector3d sigma_g(0.01, 0.01, 0.02);
  // surveyed start (position known to 1 mm, not from GNSS): a GNSS epoch 5 cm off in N is mostly
  // GNSS error; without further epochs the estimate then decays as e^{-t/tau}
  EkfMatrix P0 = initial_covariance(o, sigma_g, 0.01);
  const int ge = o.gnss_error_index();
  P0.block<3, 3>(P_ID, P_ID) = Eigen::Matrix3d::Identity() * 1e-6;
  P0.block<3, 3>(P_ID, ge).setZero();
  P0.block<3, 3>(ge, P_ID).setZero();
  ErrorStateEkf ekf(frame, o, d.truth.front(), ImuErrors{}, P0, GnssStatus::Fix);
  const NavState& x = d.truth.front();
  ekf.update_gnss_position(fix_at(x.t_s, x.p_n_m + Eigen::Vector3d(0.05, 0, 0), sigma_g, GnssStatus::Fix),
                           Eigen::Vector3d::Zero());
  const Eigen::Vector3d e0 = ekf.gnss_error_n_m();
  ASSERT_GT(e0.x(), 0.02);
  for (std::size_t k = 0; k < 3000; ++k) ekf.propagate(d.imu[k]);
  EXPECT_NEAR(ekf.gnss_error_n_m().x(), e0.x() * std::exp(-30.0 / o.gnss_error_tau_s), 1e-12);
}

struct StaticRun {
  double nees_position = 0.0;
  Eigen::Vector3d offset_m = Eigen::Vector3d::Zero();         // planted offset c
  Eigen::Vector3d offset_error_m = Eigen::Vector3d::Zero();   // e_G estimate - planted offset
  Eigen::Vector3d offset_sigma_m = Eigen::Vector3d::Zero();   // filter sigma of e_G
};

// Static vehicle, 40 s, 1 Hz GNSS = truth + c + w: c constant, drawn once per seed from
// N(0, f sigma^2), w white N(0, (1 - f) sigma^2). surveyed = the filter starts at the true position
// (sigma 2 mm) and gets a velocity measurement (10 Hz, sigma 2 mm/s, noise drawn from that sigma, so
// the data stay the filter's model), so the offset is observable; otherwise it starts from the first
// epoch, as in the methods, with GNSS only.
StaticRun run_static(const test::SyntheticDrive& d, const EkfOptions& o, bool surveyed, std::uint64_t seed) {
  const LocalNedFrame frame(d.origin);
  Rng rng(seed, RandomStream::MonteCarlo);
  const Eigen::Vector3d sigma_g(0.01, 0.01, 0.02);
  const double f = 0.5;
  auto nvec = [&](const Eigen::Vector3d& s) { return Eigen::Vector3d(s.x() * rng.normal(), s.y() * rng.normal(), s.z() * rng.normal()); };
  const Eigen::Vector3d c = nvec(std::sqrt(f) * sigma_g);
  auto measure = [&](const NavState& xt) {
    return fix_at(xt.t_s, xt.p_n_m + c + nvec(std::sqrt(1.0 - f) * sigma_g), sigma_g, GnssStatus::Fix);
  };
  const NavState& xt0 = d.truth.front();
  const GnssSample g0 = measure(xt0);
  EkfMatrix P0 = initial_covariance(o, sigma_g, 1.0 * kDegToRad);
  NavState x0 = xt0;
  if (surveyed) {
    P0.block<3, 3>(P_ID, P_ID) = Eigen::Matrix3d::Identity() * 4e-6;
    if (o.estimate_gnss_error) {
      P0.block<3, 3>(P_ID, o.gnss_error_index()).setZero();
      P0.block<3, 3>(o.gnss_error_index(), P_ID).setZero();
    }
    x0.p_n_m += nvec(Eigen::Vector3d::Constant(2e-3));
  } else {
    x0.p_n_m = g0.p_n_m;  // no lever arm
  }
  // the other initial errors from P0, IMU noise and biases from the filter's own model
  const Eigen::Vector3d dv0 = nvec(P0.diagonal().segment<3>(V_ID).cwiseSqrt());
  const Eigen::Vector3d phi0 = nvec(P0.diagonal().segment<3>(PHI_ID).cwiseSqrt());
  Eigen::Vector3d bg = nvec(P0.diagonal().segment<3>(BG_ID).cwiseSqrt());
  Eigen::Vector3d ba = nvec(P0.diagonal().segment<3>(BA_ID).cwiseSqrt());
  x0.v_n_mps -= dv0;
  x0.q_n_b = so3_exp(-phi0) * xt0.q_n_b;
  ErrorStateEkf ekf(frame, o, x0, ImuErrors{}, P0, GnssStatus::Fix);
  if (surveyed) ekf.update_gnss_position(g0, Eigen::Vector3d::Zero());
  const double dt = d.imu.front().dt_s;
  const double arw = o.gyro_arw_deg_sqrt_h * kDegToRad / 60.0, vrw = o.accel_vrw_mps_sqrt_h / 60.0;
  const double sbg = o.gyro_bias_sigma_deg_h * kDegToRad / 3600.0, sba = o.accel_bias_sigma_mg * 9.80665e-3;
  const double fg = std::exp(-dt / o.gyro_bias_tau_s), fa = std::exp(-dt / o.accel_bias_tau_s);
  for (std::size_t k = 0; k < d.imu.size(); ++k) {
    ImuSample s = d.imu[k];
    s.dtheta_b_rad += bg * dt + nvec(Eigen::Vector3d::Constant(arw * std::sqrt(dt)));
    s.dvel_b_mps += ba * dt + nvec(Eigen::Vector3d::Constant(vrw * std::sqrt(dt)));
    bg = fg * bg + nvec(Eigen::Vector3d::Constant(sbg * std::sqrt(1.0 - fg * fg)));
    ba = fa * ba + nvec(Eigen::Vector3d::Constant(sba * std::sqrt(1.0 - fa * fa)));
    ekf.propagate(s);
    if (surveyed && (k + 1) % 10 == 0) {
      constexpr double kVelSigma = 0.002;  // [m/s]
      Eigen::MatrixXd H = Eigen::MatrixXd::Zero(3, ekf.dim());
      H.block<3, 3>(0, V_ID) = Eigen::Matrix3d::Identity();
      const Eigen::Vector3d z = d.truth[k + 1].v_n_mps + nvec(Eigen::Vector3d::Constant(kVelSigma));
      ekf.update(z - ekf.nav().v_n_mps, H, Eigen::MatrixXd::Identity(3, 3) * kVelSigma * kVelSigma);
    }
    if ((k + 1) % 100 == 0) ekf.update_gnss_position(measure(d.truth[k + 1]), Eigen::Vector3d::Zero());
  }
  StaticRun r;
  const Eigen::Vector3d ep = d.truth.back().p_n_m - ekf.nav().p_n_m;
  r.nees_position = ep.dot(ekf.covariance().block<3, 3>(P_ID, P_ID).ldlt().solve(ep));
  if (o.estimate_gnss_error) {
    const int ge = o.gnss_error_index();
    r.offset_m = c;
    r.offset_error_m = ekf.gnss_error_n_m() - c;
    r.offset_sigma_m = ekf.covariance().diagonal().segment<3>(ge).cwiseSqrt();
  }
  return r;
}

class StaticMonteCarlo : public ::testing::Test {
 protected:
  static constexpr int kRuns = 100;
  static test::SyntheticDrive drive() {
    test::DriveProfile prof;
    prof.static_s = prof.total_s = 40.0;
    return test::make_drive(prof);
  }
  // two-sided 99 % bounds of the mean of kRuns chi-square(dof) draws
  static std::pair<double, double> bounds(int dof) {
    const double k = static_cast<double>(dof * kRuns);
    return {chi2_quantile(k, -2.5758) / kRuns, chi2_quantile(k, 2.5758) / kRuns};
  }
};

// A constant offset is a Gauss-Markov error with tau >> the run: with tau = 1 h the data are the
// filter's model, so both the position and the offset NEES must be inside the bounds. With the
// default tau (60 s) the filter expects the offset to wander and weights recent epochs more: its
// sigmas are wider than the errors, never narrower (NEES below the upper bound).
TEST_F(StaticMonteCarlo, SurveyedStartEstimatesThePlantedOffset) {
  const test::SyntheticDrive d = drive();
  for (const double tau : {3600.0, 60.0}) {
    EkfOptions o = gm_options();
    o.gnss_error_tau_s = tau;
    double sum_p = 0.0, sum_e = 0.0, sq_err = 0.0, sq_off = 0.0;
    for (int r = 0; r < kRuns; ++r) {
      const StaticRun s = run_static(d, o, true, derive_run_seed(71, r));
      sum_p += s.nees_position;
      sum_e += s.offset_error_m.cwiseQuotient(s.offset_sigma_m).squaredNorm();
      sq_err += s.offset_error_m.squaredNorm();
      sq_off += s.offset_m.squaredNorm();
    }
    const auto [lo, hi] = bounds(3);
    const double rms_err_mm = 1e3 * std::sqrt(sq_err / kRuns), rms_off_mm = 1e3 * std::sqrt(sq_off / kRuns);
    std::printf("surveyed, tau %.0f s: mean NEES position %.3f, offset %.3f in [%.3f, %.3f]; RMS offset %.1f mm, "
                "RMS error of its estimate %.1f mm\n", tau, sum_p / kRuns, sum_e / kRuns, lo, hi, rms_off_mm, rms_err_mm);
    if (tau > 1000.0) {
      EXPECT_GT(sum_p / kRuns, lo);
      EXPECT_GT(sum_e / kRuns, lo);
    }
    EXPECT_LT(sum_p / kRuns, hi);
    EXPECT_LT(sum_e / kRuns, hi);
    // the offset went into the GNSS-error state: > 3/4 of its variance explained (measured: 5.5 mm
    // of 18.3 mm with tau = 1 h, 7.8 mm with 60 s; the 2 mm start and 40 epochs limit it)
    EXPECT_LT(rms_err_mm, rms_off_mm / 2.0);
  }
}

TEST_F(StaticMonteCarlo, PositionNeesConsistentWhereTheWhiteModelIsNot) {
  const test::SyntheticDrive d = drive();
  EkfOptions white = gm_options();
  white.estimate_gnss_error = false;
  double sum_gm = 0.0, sum_white = 0.0;
  for (int r = 0; r < kRuns; ++r) {
    sum_gm += run_static(d, gm_options(), false, derive_run_seed(72, r)).nees_position;
    sum_white += run_static(d, white, false, derive_run_seed(72, r)).nees_position;  // same data
  }
  const auto [lo, hi] = bounds(3);
  std::printf("from the first fix: mean NEES position %.3f (GNSS-error state), %.3f (white model) in [%.3f, %.3f]\n",
              sum_gm / kRuns, sum_white / kRuns, lo, hi);
  EXPECT_GT(sum_gm / kRuns, lo);
  EXPECT_LT(sum_gm / kRuns, hi);
  EXPECT_GT(sum_white / kRuns, hi);  // averaging the constant offset down: optimistic
}

// A status change starts a new error process: estimate zero, stationary variance, uncorrelated.
TEST(GnssErrorState, StatusChangeResetsTheBlock) {
  test::DriveProfile prof;
  prof.static_s = prof.total_s = 10.0;
  const test::SyntheticDrive d = test::make_drive(prof);
  const LocalNedFrame frame(d.origin);
  const EkfOptions o = gm_options();
  const int ge = o.gnss_error_index();
  const Eigen::Vector3d fix_sigma(0.01, 0.01, 0.02), float_sigma(0.2, 0.2, 0.3);
  ErrorStateEkf ekf(frame, o, d.truth.front(), ImuErrors{}, initial_covariance(o, fix_sigma, 0.01), GnssStatus::Fix);
  for (std::size_t k = 0; k < 500; ++k) ekf.propagate(d.imu[k]);
  const NavState& x = d.truth[500];
  ekf.update_gnss_position(fix_at(x.t_s, x.p_n_m + Eigen::Vector3d(0.03, 0, 0), fix_sigma, GnssStatus::Fix),
                           Eigen::Vector3d::Zero());
  ASSERT_NE(ekf.gnss_error_n_m().x(), 0.0);
  ASSERT_NE(ekf.covariance()(P_ID, ge), 0.0);
  // FLOAT epoch exactly at the position (no lever arm): after the reset the innovation is zero
  const Eigen::Vector3d p_pred = ekf.nav().p_n_m;
  const Eigen::Matrix3d P_pp = ekf.covariance().block<3, 3>(P_ID, P_ID);
  ekf.update_gnss_position(fix_at(x.t_s, p_pred, float_sigma, GnssStatus::Float), Eigen::Vector3d::Zero());
  EXPECT_EQ(ekf.gnss_error_n_m(), Eigen::Vector3d::Zero());
  // the update started from e_G ~ N(0, f sigma_float^2), uncorrelated with everything:
  // P_ee+ = P_ee - P_ee S^-1 P_ee, S = P_pp + P_ee + (1 - f) sigma_float^2
  const Eigen::Matrix3d P_ee = (0.5 * float_sigma.cwiseAbs2()).asDiagonal();
  const Eigen::Matrix3d S = P_pp + P_ee + P_ee;
  const Eigen::Matrix3d expect = P_ee - P_ee * S.inverse() * P_ee;
  EXPECT_LT((ekf.covariance().block<3, 3>(ge, ge) - expect).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace winta::est

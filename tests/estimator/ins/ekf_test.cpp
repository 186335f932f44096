// Error-state EKF: Joseph-form updates keep P symmetric PD; heading, GNSS-with-lever-arm and
// body-velocity updates against closed forms / known answers (which also pins every sign).
#include "estimator/ins/error_state_ekf.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>

#include "core/random.h"
#include "core/rotation.h"

namespace winta::est {
namespace {

const Geodetic kOrigin{0.6, 2.0, 50.0};

// The 15-state filter (no GNSS-error states: their tests are gnss_error_state_test.cpp), for the
// closed forms below written for H = [I, 0, -[C l x], 0, 0] and R = sigma^2.
EkfOptions basic() {
  EkfOptions o;
  o.estimate_gnss_error = false;
  return o;
}

EkfMatrix diag_P(double pos, double vel, double att, double bg, double ba) {
  EkfMatrix P = EkfMatrix::Zero(15, 15);
  for (int i = 0; i < 3; ++i) {
    P(P_ID + i, P_ID + i) = pos * pos;
    P(V_ID + i, V_ID + i) = vel * vel;
    P(PHI_ID + i, PHI_ID + i) = att * att;
    P(BG_ID + i, BG_ID + i) = bg * bg;
    P(BA_ID + i, BA_ID + i) = ba * ba;
  }
  return P;
}

TEST(ErrorStateEkf, JosephUpdatesKeepCovarianceSymmetricPositiveDefinite) {
  const LocalNedFrame frame(kOrigin);
  NavState x0;
  x0.q_n_b = quat_from_euler(0.01, 0.02, 0.5);
  ErrorStateEkf ekf(frame, EkfOptions{}, x0, ImuErrors{}, initial_covariance(EkfOptions{}, Eigen::Vector3d::Constant(0.02), 0.1));
  Rng rng(7, RandomStream::Estimator);
  for (int k = 1; k <= 3000; ++k) {
    ImuSample s;
    s.t_s = k * 0.01;
    s.dt_s = 0.01;
    s.dtheta_b_rad = Eigen::Vector3d(0.0, 0.0, 0.002) + 1e-5 * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
    s.dvel_b_mps = Eigen::Vector3d(0.01, 0.0, -0.0981) + 1e-4 * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
    ekf.propagate(s);
    if (k % 10 == 0) {
      // near-singular updates (sub-millimetre / micro-radian sigmas) stress the conditioning
      GnssSample g;
      g.p_n_m = ekf.nav().p_n_m + Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()) * 1e-3;
      g.sigma_ned_m = Eigen::Vector3d::Constant(1e-4);
      EXPECT_TRUE(ekf.update_gnss_position(g, Eigen::Vector3d(0.3, 0.1, -1.0)).applied);
      ekf.update_heading(yaw_from_quat(ekf.nav().q_n_b) + 1e-6 * rng.normal(), 1e-6);
      ekf.update_zero_velocity(1e-5);
    }
    const EkfMatrix& P = ekf.covariance();
    ASSERT_LE((P - P.transpose()).cwiseAbs().maxCoeff(), 1e-12 * P.cwiseAbs().maxCoeff());
  }
  const Eigen::MatrixXd P = ekf.covariance();
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(P).info(), Eigen::Success);
  EXPECT_TRUE(ekf.health().empty()) << ekf.health();
}

TEST(ErrorStateEkf, HeadingUpdateMatchesScalarKalmanGain) {
  const LocalNedFrame frame(kOrigin);
  NavState x0;
  x0.q_n_b = quat_from_euler(0.0, 0.0, 179.0 * kDegToRad);
  const double sp = 2.0 * kDegToRad, sm = 1.0 * kDegToRad;
  ErrorStateEkf ekf(frame, basic(), x0, ImuErrors{}, diag_P(0.1, 0.1, sp, 1e-5, 1e-3));
  // measurement at -179 deg: the wrapped innovation is +2 deg, not -358 deg
  const UpdateResult u = ekf.update_heading(-179.0 * kDegToRad, sm);
  ASSERT_TRUE(u.applied);
  const double K = sp * sp / (sp * sp + sm * sm);
  EXPECT_NEAR(wrap_pi(yaw_from_quat(ekf.nav().q_n_b) - (179.0 + K * 2.0) * kDegToRad), 0.0, 1e-9);
  EXPECT_NEAR(ekf.covariance()(PHI_ID + 2, PHI_ID + 2), sp * sp * sm * sm / (sp * sp + sm * sm), 1e-15);
  EXPECT_NEAR(u.nis, std::pow(2.0 * kDegToRad, 2) / (sp * sp + sm * sm), 1e-12);
  // nothing else moved (diagonal P): position, velocity and roll/pitch untouched
  EXPECT_LT(ekf.nav().p_n_m.norm(), 1e-15);
  const Eigen::Vector3d rpy = euler_from_quat(ekf.nav().q_n_b);
  EXPECT_NEAR(rpy.x(), 0.0, 1e-12);
  EXPECT_NEAR(rpy.y(), 0.0, 1e-12);
}

TEST(ErrorStateEkf, GnssUpdateWithLeverArmKnownAnswer) {
  const LocalNedFrame frame(kOrigin);
  NavState x0;
  x0.p_n_m = Eigen::Vector3d(10, 20, -1);
  x0.q_n_b = quat_from_euler(0.0, 0.0, 0.5);
  const Eigen::Vector3d l(1.0, 0.5, -1.5);
  // (a) attitude known (tiny variance): position moves by K (z - p - C l), K = sp^2 / (sp^2 + sr^2)
  {
    const double sp = 0.3, sr = 0.1;
    ErrorStateEkf ekf(frame, basic(), x0, ImuErrors{}, diag_P(sp, 0.1, 1e-9, 1e-6, 1e-4));
    GnssSample g;
    const Eigen::Vector3d dz(0.2, -0.1, 0.05);
    g.p_n_m = x0.p_n_m + x0.q_n_b * l + dz;
    g.sigma_ned_m = Eigen::Vector3d::Constant(sr);
    ASSERT_TRUE(ekf.update_gnss_position(g, l).applied);
    const double K = sp * sp / (sp * sp + sr * sr);
    EXPECT_LT((ekf.nav().p_n_m - (x0.p_n_m + K * dz)).norm(), 1e-9);
  }
  // (b) position known, yaw uncertain: an antenna displaced by a true yaw error d about the IMU
  // is explained by rotating the attitude (this pins the sign of the lever-arm Jacobian)
  {
    const double d = 0.01;
    EkfMatrix P0 = diag_P(1e-6, 0.1, 0.1, 1e-6, 1e-4);
    P0(PHI_ID, PHI_ID) = P0(PHI_ID + 1, PHI_ID + 1) = 1e-16;  // roll/pitch known
    ErrorStateEkf ekf(frame, basic(), x0, ImuErrors{}, P0);
    GnssSample g;
    g.p_n_m = x0.p_n_m + (so3_exp(Eigen::Vector3d(0, 0, d)) * x0.q_n_b) * l;
    g.sigma_ned_m = Eigen::Vector3d::Constant(1e-5);
    ASSERT_TRUE(ekf.update_gnss_position(g, l).applied);
    EXPECT_NEAR(yaw_from_quat(ekf.nav().q_n_b) - 0.5, d, 2e-4);
    EXPECT_LT((ekf.nav().p_n_m - x0.p_n_m).norm(), 1e-4);
  }
}

TEST(ErrorStateEkf, BodyVelocityUpdateRecoversYawFromTrack) {
  // Moving north-east at 10 m/s, the body reports a sideslip that a true yaw offset d explains.
  const LocalNedFrame frame(kOrigin);
  NavState x0;
  x0.v_n_mps = Eigen::Vector3d(7.0, 7.0, 0.0);
  x0.q_n_b = quat_from_euler(0.0, 0.0, kPi / 4);
  const double d = 0.02;
  ErrorStateEkf ekf(frame, basic(), x0, ImuErrors{}, diag_P(0.1, 1e-6, 0.1, 1e-6, 1e-4));
  const Eigen::Quaterniond q_true = so3_exp(Eigen::Vector3d(0, 0, d)) * x0.q_n_b;
  const Eigen::Vector3d v_b = q_true.conjugate() * x0.v_n_mps;
  ASSERT_TRUE(ekf.update_body_velocity(v_b, Eigen::Matrix3d::Identity() * 1e-10).applied);
  EXPECT_NEAR(yaw_from_quat(ekf.nav().q_n_b) - kPi / 4, d, 1e-3 * 1.0);
  EXPECT_LT((ekf.nav().v_n_mps - x0.v_n_mps).norm(), 1e-4);
}

TEST(ErrorStateEkf, ScaleFactorStatesLearnAPlantedGyroScaleError) {
  // 21 states: a level body turning at 0.5 rad/s for 60 s with a +2000 ppm z-gyro scale error;
  // heading updates make the yaw drift (= s_gz * 0.5 rad/s) observable, so s_gz is estimated.
  const LocalNedFrame frame(kOrigin);
  EkfOptions o = basic();
  o.estimate_scale_factors = true;
  o.gyro_scale_sigma_ppm = 5000.0;
  ASSERT_EQ(o.state_dim(), 21);
  ErrorStateEkf ekf(frame, o, NavState{}, ImuErrors{}, initial_covariance(o, Eigen::Vector3d::Constant(0.01), 1e-3));
  ASSERT_EQ(ekf.dim(), 21);
  const NavFrameRates r = nav_frame_rates(frame, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const double w = 0.5, s_true = 2e-3, dt = 0.01;
  for (int k = 1; k <= 6000; ++k) {
    const double yaw = w * k * dt;
    const Eigen::Matrix3d C_b_n = Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    ImuSample s;
    s.t_s = k * dt;
    s.dt_s = dt;
    s.dtheta_b_rad = (Eigen::Vector3d(0, 0, w * (1.0 + s_true)) + C_b_n * r.omega_ie_n_rad_s) * dt;
    s.dvel_b_mps = -r.g_n_mps2 * dt;
    ekf.propagate(s);
    if (k % 100 == 0) {
      ekf.update_heading(wrap_pi(yaw), 1e-4);
      ekf.update_zero_velocity(0.01);
    }
  }
  EXPECT_TRUE(ekf.health().empty()) << ekf.health();
  EXPECT_NEAR(ekf.imu_errors().gyro_scale.z(), s_true, 2e-4);
  const Eigen::MatrixXd P = ekf.covariance();
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(P).info(), Eigen::Success);
}

// The first position is the antenna fix minus C l_b, so its error carries the attitude error
// through the lever arm. With P0 coupled accordingly, the antenna position has exactly the fix's
// covariance, and a second fix at the same place (a vehicle at rest) cannot tell the filter its
// yaw. Without the coupling the SUV's 0.3 m forward lever arm took a 5 deg yaw prior to 2.3 deg at
// the second static epoch (seq003), while the true yaw error stayed N(0, 5 deg).
TEST(ErrorStateEkf, FixAtTheInitialAntennaPositionCarriesNoYawInformation) {
  const LocalNedFrame frame(kOrigin);
  const EkfOptions o = basic();
  NavState x0;
  x0.q_n_b = quat_from_euler(0.0, 0.0, 0.7);
  const Eigen::Vector3d l_b(0.3, 0.0, -1.25);
  const Eigen::Vector3d l_n = x0.q_n_b * l_b;
  const double sigma = 0.01, yaw_sigma = 5.0 * kDegToRad;
  GnssSample g;
  g.t_s = 0.0;
  g.p_n_m = x0.p_n_m + l_n;
  g.sigma_ned_m = Eigen::Vector3d::Constant(sigma);
  g.status = GnssStatus::Fix;

  EkfMatrix P0 = initial_covariance(o, Eigen::Vector3d::Constant(sigma), yaw_sigma);
  const EkfMatrix P_uncoupled = P0;
  couple_lever_arm_to_position(P0, l_n);
  // the antenna position p + C l has the fix's covariance: H P0 H^T = sigma^2 I
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(3, 15);
  H.block<3, 3>(0, P_ID) = Eigen::Matrix3d::Identity();
  H.block<3, 3>(0, PHI_ID) = -skew(l_n);
  const Eigen::MatrixXd S_ant = H * P0 * H.transpose();
  EXPECT_LT((S_ant - sigma * sigma * Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-15);
  // the IMU position is wider by the lever arm's share of the attitude prior
  const double widened = P0.block<3, 3>(P_ID, P_ID).trace() - P_uncoupled.block<3, 3>(P_ID, P_ID).trace();
  EXPECT_GT(widened, 0.5 * std::pow(0.3 * yaw_sigma, 2));

  ErrorStateEkf coupled(frame, o, x0, ImuErrors{}, P0);
  ErrorStateEkf uncoupled(frame, o, x0, ImuErrors{}, P_uncoupled);
  ASSERT_TRUE(coupled.update_gnss_position(g, l_b).applied);
  ASSERT_TRUE(uncoupled.update_gnss_position(g, l_b).applied);
  // a fix where the filter expects it halves the antenna variance and leaves the yaw alone
  EXPECT_NEAR(std::sqrt(coupled.covariance()(PHI_ID + 2, PHI_ID + 2)), yaw_sigma, 1e-9 * yaw_sigma);
  // the uncoupled P0 reads the same fix as yaw information (what the test guards against)
  EXPECT_LT(std::sqrt(uncoupled.covariance()(PHI_ID + 2, PHI_ID + 2)), 0.6 * yaw_sigma);
}

// The accelerometer misalignment block: the error model's d(dv)/dm (F) must be the derivative of
// the nominal compensation f = (I + diag(s) + M(m))^-1 (f~ - b). One propagation step from a P0
// that holds only m's variance gives P(dv, m) = dt F(V, MA) var(m); a second filter whose estimate
// is m + dm (the "true" sensor) ends the step with v differing by dt F(V, MA) dm.
TEST(ErrorStateEkf, AccelMisalignmentErrorModelIsTheDerivativeOfTheCompensation) {
  const LocalNedFrame frame(kOrigin);
  EkfOptions o = basic();
  o.estimate_scale_factors = true;
  o.estimate_accel_misalignment = true;
  ASSERT_EQ(o.state_dim(), 27);
  NavState x0;
  x0.q_n_b = quat_from_euler(0.05, -0.03, 1.1);
  x0.v_n_mps = Eigen::Vector3d(6.0, -3.0, 0.1);
  const double var_m = 1e-8, dt = 0.01;
  EkfMatrix P0 = EkfMatrix::Zero(27, 27);
  for (int i = 0; i < 6; ++i) P0(MA_ID + i, MA_ID + i) = var_m;
  ImuSample s;
  s.t_s = dt;
  s.dt_s = dt;
  s.dtheta_b_rad = Eigen::Vector3d(0.01, -0.02, 0.3) * dt;
  s.dvel_b_mps = Eigen::Vector3d(1.5, -2.0, -9.7) * dt;
  ErrorStateEkf ekf(frame, o, x0, ImuErrors{}, P0);
  ekf.propagate(s);
  const Eigen::Matrix<double, 3, 6> F_dt = ekf.covariance().block<3, 6>(V_ID, MA_ID) / var_m;
  for (int j = 0; j < 6; ++j) {
    ImuErrors e;
    e.accel_misalignment[j] = 1e-5;  // the true sensor's m; the estimate stays 0
    ErrorStateEkf truth(frame, o, x0, e, P0);
    truth.propagate(s);
    const Eigen::Vector3d dv = truth.nav().v_n_mps - ekf.nav().v_n_mps;
    // the error model neglects the sculling rotation dtheta x d(dv) / 2 of the mechanization
    // (as it does for the bias and scale-factor columns): a relative |dtheta| / 2 = 1.5e-3 here
    const double tol = 0.5 * s.dtheta_b_rad.norm() + 1e-4;
    EXPECT_LT((dv - F_dt.col(j) * 1e-5).norm(), tol * dv.norm()) << "column " << j;
    EXPECT_GT((dv - F_dt.col(j) * 1e-5).norm(), 0.0);  // not the same expression twice
    EXPECT_GT(dv.norm(), 1e-7) << "column " << j;
  }
  // and the misalignment states off leave the 21-state layout
  o.estimate_accel_misalignment = false;
  EXPECT_EQ(o.state_dim(), 21);
  o.estimate_scale_factors = false;
  o.estimate_accel_misalignment = true;
  EXPECT_FALSE(o.validate().empty());
}

TEST(ErrorStateEkf, RejectsBadOptionsAndGatesOutliers) {
  const LocalNedFrame frame(kOrigin);
  EkfOptions bad = basic();
  bad.gyro_arw_deg_sqrt_h = -1.0;
  ASSERT_EQ(bad.validate().size(), 1u);
  EXPECT_NE(bad.validate().front().find("gyro_arw_deg_sqrt_h"), std::string::npos);
  EXPECT_THROW(ErrorStateEkf(frame, bad, NavState{}, ImuErrors{}, diag_P(1, 1, 1, 1, 1)), std::runtime_error);
  ErrorStateEkf ekf(frame, basic(), NavState{}, ImuErrors{}, diag_P(0.01, 0.1, 0.01, 1e-6, 1e-4));
  GnssSample g;
  g.p_n_m = Eigen::Vector3d(5.0, 0, 0);  // 500 sigma away
  g.sigma_ned_m = Eigen::Vector3d::Constant(0.01);
  const UpdateResult u = ekf.update_gnss_position(g, Eigen::Vector3d::Zero(), 1.0, 16.0);
  EXPECT_FALSE(u.applied);
  EXPECT_GT(u.nis, 16.0);
  EXPECT_LT(ekf.nav().p_n_m.norm(), 1e-15);
}

}  // namespace
}  // namespace winta::est

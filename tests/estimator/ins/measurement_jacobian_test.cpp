// Every EKF measurement Jacobian against a numerical one. The measurement functions below are
// written from the error-state definition of error_state_ekf.h (p_true = p + dp, v_true = v + dv,
// C_true = Exp(phi) C, e_G,true = e_G + de_G) and differentiated numerically w.r.t. the error state.
// The EKF does not expose its H, so each check runs the EKF's own update on one copy of a filter
// and the generic update(z - h(x), H_numerical, R) on another: with a full-rank random P and an
// innovation with every component non-zero, equal posteriors (P+ and the fed-back nominal state)
// need equal H (P+ fixes H^T S^-1 H, the correction P H^T S^-1 y fixes the signs of the rows).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <functional>
#include <ostream>
#include <string>

#include "core/random.h"
#include "core/rotation.h"
#include "estimator/ins/error_state_ekf.h"
#include "estimator/ins/nhc_update.h"
#include "support/numerical_jacobian.h"

namespace winta::est {
namespace {

const LocalNedFrame kFrame(Geodetic{0.6, 2.0, 50.0});

// The three state layouts: 15 states, 18 (GNSS-error states, the default), 24 (+ scale factors).
struct Layout {
  std::string name;
  bool gnss_error;
  bool scale;
  bool misalignment = false;
};
void PrintTo(const Layout& l, std::ostream* os) { *os << l.name; }
const Layout kLayouts[] = {{"15 states", false, false}, {"18 states", true, false}, {"24 states", true, true},
                          {"30 states", true, true, true}};

EkfOptions options_for(const Layout& l) {
  EkfOptions o;
  o.estimate_gnss_error = l.gnss_error;
  o.estimate_scale_factors = l.scale;
  o.estimate_accel_misalignment = l.misalignment;
  return o;
}

// P = D Corr D: a random full-rank correlation between every pair of states, block sigmas of
// the size a running filter has.
EkfMatrix random_covariance(const EkfOptions& o, Rng& rng) {
  const int n = o.state_dim();
  Eigen::MatrixXd L(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) L(i, j) = rng.normal() + (i == j ? 2.0 : 0.0);
  for (int i = 0; i < n; ++i) L.row(i).normalize();
  const Eigen::MatrixXd corr = L * L.transpose();
  Eigen::VectorXd d(n);
  for (int i = 0; i < 3; ++i) {
    d[P_ID + i] = 0.5;
    d[V_ID + i] = 0.2;
    d[PHI_ID + i] = 0.05;
    d[BG_ID + i] = 1e-4;
    d[BA_ID + i] = 1e-2;
    if (o.estimate_scale_factors) d[SG_ID + i] = d[SA_ID + i] = 1e-3;
    if (o.estimate_gnss_error) d[o.gnss_error_index() + i] = 0.05;
  }
  if (o.estimate_accel_misalignment)
    for (int i = 0; i < kAccelMisalignmentDim; ++i) d[MA_ID + i] = 1e-3;
  return d.asDiagonal() * corr * d.asDiagonal();
}

// A nominal state away from the singularities: pitch within +-60 deg, speed a few m/s.
NavState random_state(Rng& rng) {
  NavState x;
  x.t_s = 10.0;
  x.p_n_m = Eigen::Vector3d(rng.normal() * 50, rng.normal() * 50, rng.normal() * 5);
  x.v_n_mps = Eigen::Vector3d(rng.normal() * 5, rng.normal() * 5, rng.normal());
  x.q_n_b = quat_from_euler(rng.uniform(-0.8, 0.8), rng.uniform(-1.0, 1.0), rng.uniform(-kPi, kPi));
  return x;
}

// The true state the error state dx describes around the nominal (x, e_G).
struct TrueState {
  NavState x;
  Eigen::Vector3d e_G_n_m;
};
TrueState boxplus(const NavState& x, const Eigen::Vector3d& e_G, const EkfOptions& o, const Eigen::VectorXd& dx) {
  TrueState t{x, e_G};
  t.x.p_n_m += dx.segment<3>(P_ID);
  t.x.v_n_mps += dx.segment<3>(V_ID);
  t.x.q_n_b = so3_exp(dx.segment<3>(PHI_ID)) * x.q_n_b;
  if (o.estimate_gnss_error) t.e_G_n_m += dx.segment<3>(o.gnss_error_index());
  return t;
}

using MeasurementFn = std::function<Eigen::VectorXd(const TrueState&)>;

// Runs `ekf_update` on one copy of `ekf` and update(z - h, H_num, R) on another; expects equal
// posteriors. z = h(nominal) + offset, so the innovation is `offset`.
void expect_same_posterior(const ErrorStateEkf& ekf, const MeasurementFn& h, const Eigen::MatrixXd& R,
                           const std::function<UpdateResult(ErrorStateEkf&)>& ekf_update, const Eigen::VectorXd& offset,
                           const std::string& what) {
  const EkfOptions& o = ekf.options();
  const NavState x0 = ekf.nav();
  const Eigen::Vector3d e0 = ekf.gnss_error_n_m();
  const auto h_of_dx = [&](const Eigen::VectorXd& dx) { return h(boxplus(x0, e0, o, dx)); };
  const Eigen::MatrixXd H_num = test::numerical_jacobian(h_of_dx, Eigen::VectorXd::Zero(ekf.dim()));

  ErrorStateEkf a = ekf, b = ekf;
  const UpdateResult ra = ekf_update(a);
  const UpdateResult rb = b.update(offset, H_num, R);
  ASSERT_TRUE(ra.applied) << what;
  ASSERT_TRUE(rb.applied) << what;
  EXPECT_NEAR(ra.nis, rb.nis, 1e-6 * (1.0 + rb.nis)) << what;
  const double p_scale = ekf.covariance().cwiseAbs().maxCoeff();
  EXPECT_LT((a.covariance() - b.covariance()).cwiseAbs().maxCoeff(), 1e-8 * p_scale)
      << what << ": posterior covariance differs; numerical H =\n" << H_num;
  // the fed-back corrections agree to 1e-6 of their size (the numerical H is good to ~1e-9
  // relative: rounding eps |h| / step); a wrong sign or term in H gives an O(1) difference
  const auto close = [](double diff, double size) { return diff <= 1e-6 * size + 1e-12; };
  const NavState& xa = a.nav();
  const NavState& xb = b.nav();
  EXPECT_TRUE(close((xa.p_n_m - xb.p_n_m).norm(), (xa.p_n_m - x0.p_n_m).norm())) << what;
  EXPECT_TRUE(close((xa.v_n_mps - xb.v_n_mps).norm(), (xa.v_n_mps - x0.v_n_mps).norm())) << what;
  EXPECT_TRUE(close(xa.q_n_b.angularDistance(xb.q_n_b), xa.q_n_b.angularDistance(x0.q_n_b))) << what;
  const Eigen::Vector3d bg_a = a.imu_errors().gyro_bias_b_rad_s, bg_b = b.imu_errors().gyro_bias_b_rad_s;
  EXPECT_TRUE(close((bg_a - bg_b).norm(), bg_a.norm())) << what;
  EXPECT_TRUE(close((a.gnss_error_n_m() - b.gnss_error_n_m()).norm(), (a.gnss_error_n_m() - e0).norm())) << what;
}

class MeasurementJacobian : public ::testing::TestWithParam<Layout> {
 protected:
  // A filter with a random nominal state and P (and, with the GNSS-error states, a non-zero
  // nominal e_G from one preliminary GNSS update).
  ErrorStateEkf make_filter(std::uint64_t seed) {
    Rng rng(seed);
    const EkfOptions o = options_for(GetParam());
    ErrorStateEkf ekf(kFrame, o, random_state(rng), ImuErrors{}, random_covariance(o, rng), GnssStatus::Fix);
    if (o.estimate_gnss_error) {
      GnssSample g = fix_at(ekf.nav().p_n_m + Eigen::Vector3d(0.3, -0.2, 0.1));
      EXPECT_TRUE(ekf.update_gnss_position(g, Eigen::Vector3d::Zero()).applied);
      EXPECT_GT(ekf.gnss_error_n_m().norm(), 1e-4);
    }
    return ekf;
  }
  static GnssSample fix_at(const Eigen::Vector3d& p_n_m) {
    GnssSample g;
    g.t_s = 10.0;
    g.p_n_m = p_n_m;
    g.sigma_ned_m = Eigen::Vector3d(0.02, 0.03, 0.05);
    g.status = GnssStatus::Fix;
    return g;
  }
};

TEST_P(MeasurementJacobian, GnssPositionWithLeverArm) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const ErrorStateEkf ekf = make_filter(seed);
    const EkfOptions& o = ekf.options();
    const Eigen::Vector3d l_b(0.8, -0.4, -1.2);
    const double sigma_scale = 1.5;
    // z = p + C l (+ e_G)
    const MeasurementFn h = [&](const TrueState& t) -> Eigen::VectorXd {
      Eigen::Vector3d z = t.x.p_n_m + t.x.q_n_b * l_b;
      if (o.estimate_gnss_error) z += t.e_G_n_m;
      return z;
    };
    const Eigen::Vector3d offset(0.04, -0.03, 0.06);
    const GnssSample g = fix_at(h(TrueState{ekf.nav(), ekf.gnss_error_n_m()}) + offset);
    // R: the white share of the reported variance (error_state_ekf.h)
    const double white = o.estimate_gnss_error ? 1.0 - o.gnss_error_fraction : 1.0;
    const Eigen::MatrixXd R = (white * (sigma_scale * g.sigma_ned_m).cwiseAbs2()).asDiagonal();
    expect_same_posterior(ekf, h, R, [&](ErrorStateEkf& f) { return f.update_gnss_position(g, l_b, sigma_scale); },
                          offset, GetParam().name + " seed " + std::to_string(seed));
  }
}

TEST_P(MeasurementJacobian, BodyVelocity) {  // the LIO velocity update
  for (std::uint64_t seed = 11; seed <= 15; ++seed) {
    const ErrorStateEkf ekf = make_filter(seed);
    const MeasurementFn h = [](const TrueState& t) -> Eigen::VectorXd {
      return t.x.q_n_b.conjugate() * t.x.v_n_mps;  // v_b = C^T v_n
    };
    const Eigen::Vector3d offset(0.05, -0.02, 0.03);
    const Eigen::Vector3d v_b = h(TrueState{ekf.nav(), ekf.gnss_error_n_m()}) + offset;
    Eigen::Matrix3d cov;
    cov << 4e-4, 1e-4, 0, 1e-4, 9e-4, -2e-4, 0, -2e-4, 1e-3;
    expect_same_posterior(ekf, h, cov, [&](ErrorStateEkf& f) { return f.update_body_velocity(v_b, cov); }, offset,
                          GetParam().name + " seed " + std::to_string(seed));
  }
}

TEST_P(MeasurementJacobian, Heading) {
  for (std::uint64_t seed = 21; seed <= 25; ++seed) {
    const ErrorStateEkf ekf = make_filter(seed);
    // ZYX yaw of C_n_b
    const MeasurementFn h = [](const TrueState& t) -> Eigen::VectorXd {
      const Eigen::Matrix3d C = t.x.q_n_b.toRotationMatrix();
      return Eigen::VectorXd::Constant(1, std::atan2(C(1, 0), C(0, 0)));
    };
    const double offset = 0.02;  // small: no wrap between the nominal and the measured yaw
    const double yaw = h(TrueState{ekf.nav(), ekf.gnss_error_n_m()})[0] + offset;
    const double sigma = 0.01;
    expect_same_posterior(ekf, h, Eigen::MatrixXd::Constant(1, 1, sigma * sigma),
                          [&](ErrorStateEkf& f) { return f.update_heading(yaw, sigma); },
                          Eigen::VectorXd::Constant(1, offset), GetParam().name + " seed " + std::to_string(seed));
  }
}

TEST_P(MeasurementJacobian, ZeroVelocity) {
  for (std::uint64_t seed = 31; seed <= 33; ++seed) {
    const ErrorStateEkf ekf = make_filter(seed);
    const MeasurementFn h = [](const TrueState& t) -> Eigen::VectorXd { return t.x.v_n_mps; };
    const double sigma = 0.02;
    const Eigen::Vector3d offset = -ekf.nav().v_n_mps;  // z = 0
    expect_same_posterior(ekf, h, Eigen::MatrixXd::Identity(3, 3) * sigma * sigma,
                          [&](ErrorStateEkf& f) { return f.update_zero_velocity(sigma); }, offset,
                          GetParam().name + " seed " + std::to_string(seed));
  }
}

TEST_P(MeasurementJacobian, NonHolonomicConstraint) {
  for (std::uint64_t seed = 41; seed <= 45; ++seed) {
    const ErrorStateEkf ekf = make_filter(seed);
    // lateral and vertical body velocity
    const MeasurementFn h = [](const TrueState& t) -> Eigen::VectorXd {
      return (t.x.q_n_b.conjugate() * t.x.v_n_mps).tail<2>();
    };
    const double sigma = 0.1;
    const Eigen::VectorXd offset = -h(TrueState{ekf.nav(), ekf.gnss_error_n_m()});  // z = 0
    expect_same_posterior(ekf, h, Eigen::MatrixXd::Identity(2, 2) * sigma * sigma,
                          [&](ErrorStateEkf& f) { return update_nhc(f, sigma); }, offset,
                          GetParam().name + " seed " + std::to_string(seed));
  }
}

INSTANTIATE_TEST_SUITE_P(AllLayouts, MeasurementJacobian, ::testing::ValuesIn(kLayouts),
                         [](const ::testing::TestParamInfo<Layout>& i) {
                           return std::to_string(options_for(i.param).state_dim()) + "States";
                         });

// The helper itself, on a function with a known Jacobian.
TEST(NumericalJacobian, MatchesAnalyticJacobian) {
  const auto f = [](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    return Eigen::Vector2d(std::sin(x[0]) * x[1], x[0] * x[0] + std::exp(x[1]));
  };
  const Eigen::Vector2d x(0.3, -0.7);
  Eigen::Matrix2d J;
  J << std::cos(x[0]) * x[1], std::sin(x[0]), 2.0 * x[0], std::exp(x[1]);
  EXPECT_LT((test::numerical_jacobian(f, x) - J).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace winta::est

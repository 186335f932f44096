// Filter consistency (statistical): Monte-Carlo of simulated GNSS/INS runs. The truth is the
// strapdown integration of clean increments (test_drive.h); the filter sees them with white
// noise (ARW, VRW) and Gauss-Markov biases drawn from exactly the model it assumes, GNSS with
// white noise of the reported sigma, and an initial error drawn from P0. The mean NEES of the
// position (3 dof) and of the heading (1 dof) over the runs must lie inside the two-sided 95 %
// chi-square bounds.
#include <gtest/gtest.h>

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

struct Nees {
  double position = 0.0, heading = 0.0;
};

Nees run_once(const test::SyntheticDrive& d, const EkfOptions& o, std::uint64_t seed) {
  const LocalNedFrame frame(d.origin);
  Rng rng(seed, RandomStream::MonteCarlo);
  const double dt = d.imu.front().dt_s;
  const double arw = o.gyro_arw_deg_sqrt_h * kDegToRad / 60.0, vrw = o.accel_vrw_mps_sqrt_h / 60.0;
  const double sbg = o.gyro_bias_sigma_deg_h * kDegToRad / 3600.0, sba = o.accel_bias_sigma_mg * 9.80665e-3;
  const double sbg0 = o.init_gyro_bias_sigma_deg_h * kDegToRad / 3600.0, sba0 = o.init_accel_bias_sigma_mg * 9.80665e-3;
  auto nvec = [&](double s) { return Eigen::Vector3d(s * rng.normal(), s * rng.normal(), s * rng.normal()); };
  const Eigen::Vector3d l_b(0.5, 0.2, -1.0);
  const Eigen::Vector3d sigma_g(0.02, 0.02, 0.04);
  const double yaw_sigma = 3.0 * kDegToRad;

  // initial error drawn from P0
  const EkfMatrix P0 = initial_covariance(o, Eigen::Vector3d(0.02, 0.02, 0.04), yaw_sigma);
  EkfVector dx0(15);
  for (int i = 0; i < 15; ++i) dx0[i] = std::sqrt(P0(i, i)) * rng.normal();
  const NavState& xt0 = d.truth.front();
  NavState x0 = xt0;
  x0.p_n_m -= dx0.segment<3>(P_ID);
  x0.v_n_mps -= dx0.segment<3>(V_ID);
  x0.q_n_b = so3_exp(-dx0.segment<3>(PHI_ID)) * xt0.q_n_b;
  Eigen::Vector3d bg = dx0.segment<3>(BG_ID), ba = dx0.segment<3>(BA_ID);  // true biases; estimate starts at 0
  (void)sbg0; (void)sba0;
  ErrorStateEkf ekf(frame, o, x0, ImuErrors{}, P0);

  const double fg = std::exp(-dt / o.gyro_bias_tau_s), fa = std::exp(-dt / o.accel_bias_tau_s);
  for (std::size_t k = 0; k < d.imu.size(); ++k) {
    ImuSample s = d.imu[k];
    s.dtheta_b_rad += bg * dt + nvec(arw * std::sqrt(dt));
    s.dvel_b_mps += ba * dt + nvec(vrw * std::sqrt(dt));
    bg = fg * bg + nvec(sbg * std::sqrt(1.0 - fg * fg));
    ba = fa * ba + nvec(sba * std::sqrt(1.0 - fa * fa));
    ekf.propagate(s);
    const NavState& xt = d.truth[k + 1];
    if ((k + 1) % 100 == 0) {  // 1 Hz GNSS
      GnssSample g;
      g.t_s = xt.t_s;
      g.p_n_m = xt.p_n_m + xt.q_n_b * l_b + sigma_g.cwiseProduct(nvec(1.0));
      g.sigma_ned_m = sigma_g;
      g.status = GnssStatus::Fix;
      ekf.update_gnss_position(g, l_b);
    }
  }
  const NavState& xt = d.truth.back();
  const Eigen::Vector3d ep = xt.p_n_m - ekf.nav().p_n_m;
  const Eigen::Matrix3d Pp = ekf.covariance().block<3, 3>(P_ID, P_ID);
  const double eyaw = wrap_pi(yaw_from_quat(xt.q_n_b) - yaw_from_quat(ekf.nav().q_n_b));
  Nees n;
  n.position = ep.dot(Pp.ldlt().solve(ep));
  n.heading = eyaw * eyaw / ekf.covariance()(PHI_ID + 2, PHI_ID + 2);
  return n;
}

TEST(EkfConsistency, MeanNeesOfPositionAndHeadingInsideChiSquareBounds) {
  test::DriveProfile prof;
  prof.static_s = 2.0;
  prof.total_s = 90.0;
  const test::SyntheticDrive d = test::make_drive(prof);
  EkfOptions o;
  o.estimate_gnss_error = false;  // the GNSS noise drawn here is white (GM errors: gnss_error_state_test)
  o.gyro_arw_deg_sqrt_h = 0.15;
  o.accel_vrw_mps_sqrt_h = 0.05;
  o.gyro_bias_sigma_deg_h = 5.0;
  o.accel_bias_sigma_mg = 0.2;
  o.gyro_bias_tau_s = o.accel_bias_tau_s = 1800.0;
  o.init_velocity_sigma_mps = 0.05;
  o.init_roll_pitch_sigma_deg = 0.2;
  o.init_gyro_bias_sigma_deg_h = 20.0;
  o.init_accel_bias_sigma_mg = 1.0;
  const int runs = 60;
  double sum_p = 0.0, sum_h = 0.0;
  for (int r = 0; r < runs; ++r) {
    const Nees n = run_once(d, o, derive_run_seed(2026, r));
    sum_p += n.position;
    sum_h += n.heading;
  }
  const double mean_p = sum_p / runs, mean_h = sum_h / runs;
  const double lo_p = chi2_quantile(3.0 * runs, -1.959964) / runs, hi_p = chi2_quantile(3.0 * runs, 1.959964) / runs;
  const double lo_h = chi2_quantile(runs, -1.959964) / runs, hi_h = chi2_quantile(runs, 1.959964) / runs;
  std::printf("mean NEES position %.3f in [%.3f, %.3f], heading %.3f in [%.3f, %.3f] (%d runs)\n", mean_p, lo_p,
              hi_p, mean_h, lo_h, hi_h, runs);
  EXPECT_GT(mean_p, lo_p);
  EXPECT_LT(mean_p, hi_p);
  EXPECT_GT(mean_h, lo_h);
  EXPECT_LT(mean_h, hi_h);
}

}  // namespace
}  // namespace winta::est

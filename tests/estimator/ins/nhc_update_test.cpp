// The NHC update against its closed form. Level attitude facing north (C_n_b = I), velocity
// v_n = (v_f, v_lat, 0), P diagonal with sigma_v^2 on dv and sigma_phi^2 on phi. Then
//   lateral row:  dh = dv_E - v_f phi_D,   vertical row: dh = dv_D - v_lat phi_N + v_f phi_E,
// which share no state, so S is diagonal; the innovation is (-v_lat, 0) and only the lateral row
// corrects the state:
//   S_lat   = sigma_v^2 + v_f^2 sigma_phi^2 + sigma_nhc^2
//   v_E+    = v_lat - sigma_v^2 v_lat / S_lat
//   yaw+    = v_f sigma_phi^2 v_lat / S_lat          (phi_D of Exp(phi) C)
//   P+(v_E) = sigma_v^2 - sigma_v^4 / S_lat,  P+(phi_D) = sigma_phi^2 - v_f^2 sigma_phi^4 / S_lat,
//   P+(v_E, phi_D) = v_f sigma_v^2 sigma_phi^2 / S_lat;  the forward velocity is untouched.
#include "estimator/ins/nhc_update.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rotation.h"

namespace winta::est {
namespace {

const LocalNedFrame kFrame(Geodetic{0.6, 2.0, 50.0});

TEST(NhcUpdate, PlantedLateralVelocityGivesTheClosedFormPosterior) {
  const double v_f = 10.0, v_lat = 0.3;            // [m/s]
  const double sigma_v = 0.1, sigma_phi = 0.0175;  // [m/s], [rad] (~1 deg)
  const double sigma_nhc = 0.1;                    // [m/s]
  EkfOptions o;  // 18 states: the GNSS-error block is uncorrelated here and must stay so
  EkfMatrix P = EkfMatrix::Zero(o.state_dim(), o.state_dim());
  P.diagonal().setConstant(1e-4);
  for (int i = 0; i < 3; ++i) {
    P(V_ID + i, V_ID + i) = sigma_v * sigma_v;
    P(PHI_ID + i, PHI_ID + i) = sigma_phi * sigma_phi;
  }
  NavState x;
  x.v_n_mps = Eigen::Vector3d(v_f, v_lat, 0.0);
  ErrorStateEkf ekf(kFrame, o, x, ImuErrors{}, P);

  const UpdateResult r = update_nhc(ekf, sigma_nhc);
  ASSERT_TRUE(r.applied);

  const double sv2 = sigma_v * sigma_v, sp2 = sigma_phi * sigma_phi;
  const double S_lat = sv2 + v_f * v_f * sp2 + sigma_nhc * sigma_nhc;
  EXPECT_NEAR(r.nis, v_lat * v_lat / S_lat, 1e-12);
  EXPECT_NEAR(ekf.nav().v_n_mps.y(), v_lat - sv2 * v_lat / S_lat, 1e-12);
  EXPECT_NEAR(ekf.nav().v_n_mps.x(), v_f, 1e-12);
  EXPECT_NEAR(ekf.nav().v_n_mps.z(), 0.0, 1e-12);
  const Eigen::Vector3d rpy = euler_from_quat(ekf.nav().q_n_b);
  EXPECT_NEAR(rpy.z(), v_f * sp2 * v_lat / S_lat, 1e-12);  // ~1 deg: the NHC observes heading
  EXPECT_NEAR(rpy.x(), 0.0, 1e-12);
  EXPECT_NEAR(rpy.y(), 0.0, 1e-12);

  const EkfMatrix& Pp = ekf.covariance();
  EXPECT_NEAR(Pp(V_ID + 1, V_ID + 1), sv2 - sv2 * sv2 / S_lat, 1e-14);
  EXPECT_NEAR(Pp(PHI_ID + 2, PHI_ID + 2), sp2 - v_f * v_f * sp2 * sp2 / S_lat, 1e-14);
  EXPECT_NEAR(Pp(V_ID + 1, PHI_ID + 2), v_f * sv2 * sp2 / S_lat, 1e-14);
  EXPECT_NEAR(Pp(V_ID, V_ID), sv2, 1e-14);  // forward velocity is not observed
  // vertical row: S_vert = sigma_v^2 + (v_lat^2 + v_f^2) sigma_phi^2 + sigma_nhc^2 on dv_D, phi_N, phi_E
  const double S_vert = sv2 + (v_lat * v_lat + v_f * v_f) * sp2 + sigma_nhc * sigma_nhc;
  EXPECT_NEAR(Pp(V_ID + 2, V_ID + 2), sv2 - sv2 * sv2 / S_vert, 1e-14);
  EXPECT_NEAR(Pp(PHI_ID + 1, PHI_ID + 1), sp2 - v_f * v_f * sp2 * sp2 / S_vert, 1e-14);
  EXPECT_NEAR(Pp(PHI_ID, PHI_ID), sp2 - v_lat * v_lat * sp2 * sp2 / S_vert, 1e-14);
  const int ge = o.gnss_error_index();
  EXPECT_NEAR(Pp(ge, ge), 1e-4, 1e-16);
  EXPECT_NEAR(Pp(ge, V_ID + 1), 0.0, 1e-16);
}

TEST(NhcUpdate, NoLateralVelocityChangesNothingButTheCovariance) {
  EkfOptions o;
  o.estimate_gnss_error = false;
  EkfMatrix P = EkfMatrix::Identity(o.state_dim(), o.state_dim()) * 1e-2;
  NavState x;
  x.v_n_mps = Eigen::Vector3d(0.0, 8.0, 0.0);  // heading east, driving straight
  x.q_n_b = quat_from_euler(0.0, 0.0, kPi / 2);
  ErrorStateEkf ekf(kFrame, o, x, ImuErrors{}, P);
  const UpdateResult r = update_nhc(ekf, 0.1);
  ASSERT_TRUE(r.applied);
  EXPECT_NEAR(r.nis, 0.0, 1e-20);
  EXPECT_LT((ekf.nav().v_n_mps - x.v_n_mps).norm(), 1e-12);
  EXPECT_LT(ekf.nav().q_n_b.angularDistance(x.q_n_b), 1e-12);
  EXPECT_LT(ekf.covariance()(V_ID, V_ID), 1e-2);  // body lateral = -north here: now observed
  EXPECT_NEAR(ekf.covariance()(V_ID + 1, V_ID + 1), 1e-2, 1e-15);  // forward = east: not
}

}  // namespace
}  // namespace winta::est

// The NHC update against its closed form. Level attitude at yaw psi (C = Rz(psi)), body velocity
// v_b = (v_f, v_lat, 0), i.e. v_n = C v_b, P isotropic in the dv block (sigma_v^2) and the phi
// block (sigma_phi^2), uncorrelated. With h = rows 1-2 of C^T v_n and C e_z = e_z:
//   lateral row:  dh = (C e_y) . dv - v_f phi_D,   vertical row: dh = dv_D + (C (-v_lat, v_f, 0)) . phi_h,
// which share no state, so S is diagonal; the innovation is (-v_lat, 0) and only the lateral row
// corrects the state:
//   S_lat   = sigma_v^2 + v_f^2 sigma_phi^2 + sigma_nhc^2
//   v_n+    = v_n - sigma_v^2 v_lat / S_lat C e_y      (body lateral shrinks, forward untouched)
//   yaw+    = psi + v_f sigma_phi^2 v_lat / S_lat       (phi_D of Exp(phi) C)
//   P+(phi_D) = sigma_phi^2 - v_f^2 sigma_phi^4 / S_lat,  P+(dv, phi_D) = v_f sigma_v^2 sigma_phi^2 / S_lat C e_y,
//   C^T P+(dv) C = sigma_v^2 I - sigma_v^4 (e_y e_y^T / S_lat + e_z e_z^T / S_vert),
//   S_vert  = sigma_v^2 + (v_lat^2 + v_f^2) sigma_phi^2 + sigma_nhc^2.
#include "estimator/ins/nhc_update.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/rotation.h"

namespace winta::est {
namespace {

const LocalNedFrame kFrame(Geodetic{0.6, 2.0, 50.0});

TEST(NhcUpdate, PlantedLateralVelocityGivesTheClosedFormPosterior) {
  const double v_f = 10.0, v_lat = 0.3;            // [m/s]
  const double sigma_v = 0.1, sigma_phi = 0.0175;  // [m/s], [rad] (~1 deg)
  const double sigma_nhc = 0.1;                    // [m/s]
  const double sv2 = sigma_v * sigma_v, sp2 = sigma_phi * sigma_phi;
  const double S_lat = sv2 + v_f * v_f * sp2 + sigma_nhc * sigma_nhc;
  const double S_vert = sv2 + (v_lat * v_lat + v_f * v_f) * sp2 + sigma_nhc * sigma_nhc;
  for (const double psi : {0.0, kPi / 2, 2.0, -2.8}) {
    SCOPED_TRACE("yaw " + std::to_string(psi));
    EkfOptions o;  // 18 states: the GNSS-error block is uncorrelated here and must stay so
    EkfMatrix P = EkfMatrix::Zero(o.state_dim(), o.state_dim());
    P.diagonal().setConstant(1e-4);
    for (int i = 0; i < 3; ++i) {
      P(V_ID + i, V_ID + i) = sv2;
      P(PHI_ID + i, PHI_ID + i) = sp2;
    }
    NavState x;
    x.q_n_b = quat_from_euler(0.0, 0.0, psi);
    const Eigen::Matrix3d C = x.q_n_b.toRotationMatrix();
    x.v_n_mps = C * Eigen::Vector3d(v_f, v_lat, 0.0);
    ErrorStateEkf ekf(kFrame, o, x, ImuErrors{}, P);

    const UpdateResult r = update_nhc(ekf, sigma_nhc);
    ASSERT_TRUE(r.applied);

    const Eigen::Vector3d Cey = C.col(1);
    EXPECT_NEAR(r.nis, v_lat * v_lat / S_lat, 1e-12);
    EXPECT_LT((ekf.nav().v_n_mps - (x.v_n_mps - sv2 * v_lat / S_lat * Cey)).norm(), 1e-12);
    const Eigen::Vector3d rpy = euler_from_quat(ekf.nav().q_n_b);
    EXPECT_NEAR(wrap_pi(rpy.z() - psi), v_f * sp2 * v_lat / S_lat, 1e-12);  // ~1 deg: the NHC observes heading
    EXPECT_NEAR(rpy.x(), 0.0, 1e-12);
    EXPECT_NEAR(rpy.y(), 0.0, 1e-12);

    const EkfMatrix& Pp = ekf.covariance();
    EXPECT_NEAR(Pp(PHI_ID + 2, PHI_ID + 2), sp2 - v_f * v_f * sp2 * sp2 / S_lat, 1e-14);
    EXPECT_LT((Pp.col(PHI_ID + 2).segment<3>(V_ID) - v_f * sv2 * sp2 / S_lat * Cey).norm(), 1e-14);
    const Eigen::Matrix3d Pv_b = C.transpose() * Pp.block<3, 3>(V_ID, V_ID) * C;
    const Eigen::Matrix3d Pv_b_expected =
        Eigen::Vector3d(sv2, sv2 - sv2 * sv2 / S_lat, sv2 - sv2 * sv2 / S_vert).asDiagonal();
    EXPECT_LT((Pv_b - Pv_b_expected).cwiseAbs().maxCoeff(), 1e-14);  // forward velocity is not observed
    const int ge = o.gnss_error_index();
    EXPECT_NEAR(Pp(ge, ge), 1e-4, 1e-16);
    EXPECT_LT(Pp.middleRows(ge, 3).middleCols(V_ID, 3).cwiseAbs().maxCoeff(), 1e-16);
  }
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

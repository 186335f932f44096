// gyro_yaw_change against closed forms: a constant yaw rate about a tilted body, forwards and
// backwards, a partial first and last sample, and the vertical Earth rate removed.
#include "estimator/ins/gyro_yaw_change.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/geodesy.h"
#include "core/rotation.h"

namespace winta::est {
namespace {

// A vehicle turning about the local vertical at rate r with roll and pitch held: body increments
// R_b_n (r + w_ie_vertical) dt, sampled at 100 Hz from t = 0.
std::vector<ImuSample> level_turn(double r, double roll, double pitch, double lat, double t_end, Eigen::Quaterniond& q0) {
  q0 = quat_from_euler(roll, pitch, 0.4);
  const Eigen::Vector3d w_n(0.0, 0.0, r + earth_rate_n_rad_s(lat).z());
  std::vector<ImuSample> imu;
  const double dt = 0.01;
  for (int k = 1; k * dt <= t_end + 1e-9; ++k) {
    const double yaw_mid = 0.4 + r * (k - 0.5) * dt;
    const Eigen::Quaterniond q = quat_from_euler(roll, pitch, yaw_mid);
    ImuSample s;
    s.t_s = k * dt;
    s.dt_s = dt;
    s.dtheta_b_rad = q.conjugate() * w_n * dt;
    imu.push_back(s);
  }
  return imu;
}

TEST(GyroYawChange, ConstantTurnForwardsAndBackwards) {
  const double r = 0.3, lat = 0.6;
  Eigen::Quaterniond q0;
  const auto imu = level_turn(r, 0.2, -0.3, lat, 10.0, q0);
  const double t_a = 1.234, t_b = 7.891;  // partial samples at both ends
  EXPECT_NEAR(gyro_yaw_change(imu, q0, t_a, t_b, lat, YawAnchor::AtStart),
              wrap_pi(r * (t_b - t_a)), 2e-5);
  const Eigen::Quaterniond q_b = quat_from_euler(0.2, -0.3, 0.4 + r * t_b);
  EXPECT_NEAR(gyro_yaw_change(imu, q_b, t_a, t_b, lat, YawAnchor::AtEnd), wrap_pi(r * (t_b - t_a)), 2e-5);
}

TEST(GyroYawChange, TheWrongTiltAtTheAnchorGivesTheWrongYaw) {
  // the reason the anchor must be the well-known end: integrated from a level attitude while the
  // body is rolled 0.2 and pitched -0.3 rad, the body rates are not a pure yaw rate
  const double r = 0.3, lat = 0.6;
  Eigen::Quaterniond q0;
  const auto imu = level_turn(r, 0.2, -0.3, lat, 10.0, q0);
  const double wrong = gyro_yaw_change(imu, quat_from_euler(0, 0, 0.4), 0.0, 5.0, lat, YawAnchor::AtStart);
  EXPECT_GT(std::abs(wrong - r * 5.0), 0.01);
}

TEST(GyroYawChange, EarthRateAloneIsNoTurn) {
  const double lat = 0.9;
  Eigen::Quaterniond q0;
  const auto imu = level_turn(0.0, 0.0, 0.0, lat, 100.0, q0);  // standing: the gyro sees only w_ie
  EXPECT_NEAR(gyro_yaw_change(imu, q0, 0.0, 100.0, lat, YawAnchor::AtStart), 0.0, 1e-9);
}

}  // namespace
}  // namespace winta::est

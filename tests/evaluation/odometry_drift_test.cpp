// Odometry drift figures against planted errors: a 1 % scale error on a straight line, a yaw
// that drifts at a known rate, a frame offset that must not count as drift.
#include "evaluation/odometry_drift.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rotation.h"

namespace winta::eval {
namespace {

// Truth: 200 s at 1 m/s towards north-east (yaw 45 deg), 100 Hz.
TruthTrajectory straight_truth() {
  TruthTrajectory t;
  const double yaw = 45.0 * kDegToRad;
  for (int i = 0; i <= 20000; ++i) {
    TruthSample s;
    s.t_s = 0.01 * i;
    s.p_n_m = Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0) * s.t_s + Eigen::Vector3d(5, -3, 0);
    s.q_n_b = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    t.samples.push_back(s);
  }
  return t;
}

OdometrySample odo(double t, const Eigen::Vector3d& p_l, double yaw_l) {
  OdometrySample o;
  o.t_s = t;
  o.p_l_m = p_l;
  o.q_l_b = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_l, Eigen::Vector3d::UnitZ()));
  return o;
}

TEST(OdometryDrift, ScaleErrorGivesItsPercentage) {
  const TruthTrajectory truth = straight_truth();
  std::vector<OdometrySample> o;
  // l: yaw 0 along the motion, origin at the start; 1 % too long.
  for (int k = 0; k <= 1990; ++k) o.push_back(odo(1.0 + 0.1 * k, Eigen::Vector3d(1.01 * 0.1 * k, 0, 0), 0.0));
  const OdometryDrift d = odometry_drift(truth, o);
  EXPECT_EQ(d.samples, 1991);
  EXPECT_NEAR(d.distance_m, 199.0, 1e-6);
  EXPECT_NEAR(d.final_position_error_m, 1.99, 1e-6);
  EXPECT_NEAR(d.final_position_error_pct, 1.0, 1e-6);
  EXPECT_NEAR(d.max_position_error_m, 1.99, 1e-6);
  EXPECT_NEAR(d.segment_translation_drift_pct, 1.0, 1e-3);
  EXPECT_GT(d.segments, 5);
  EXPECT_NEAR(d.final_yaw_error_deg, 0.0, 1e-9);
  EXPECT_NEAR(d.segment_yaw_drift_deg_per_100m, 0.0, 1e-9);
}

TEST(OdometryDrift, ExactOdometryInAnyFrameHasNoDrift) {
  const TruthTrajectory truth = straight_truth();
  std::vector<OdometrySample> o;
  // Odometry frame rotated by 30 deg and shifted: the first-output alignment removes it.
  const double yaw_l = -30.0 * kDegToRad;
  for (int k = 0; k <= 1000; ++k) {
    const double s = 0.1 * k;
    o.push_back(odo(1.0 + s, Eigen::Vector3d(10 + s * std::cos(yaw_l), 2 + s * std::sin(yaw_l), 0.5), yaw_l));
  }
  const OdometryDrift d = odometry_drift(truth, o);
  EXPECT_LT(d.max_position_error_m, 1e-9);
  EXPECT_LT(d.max_abs_yaw_error_deg, 1e-9);
  EXPECT_LT(d.segment_translation_drift_pct, 1e-9);
}

TEST(OdometryDrift, YawDriftRateIsRecovered) {
  const TruthTrajectory truth = straight_truth();
  std::vector<OdometrySample> o;
  // Heading drifts 0.5 deg per 100 m; the position is integrated with the drifted heading.
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int k = 0; k <= 1990; ++k) {
    const double s = 0.1 * k;
    const double yaw = 0.005 * s * kDegToRad;
    if (k > 0) p += 0.1 * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0);
    o.push_back(odo(1.0 + s, p, yaw));
  }
  const OdometryDrift d = odometry_drift(truth, o);
  EXPECT_NEAR(d.final_yaw_error_deg, 0.005 * 199.0, 1e-9);
  EXPECT_NEAR(d.segment_yaw_drift_deg_per_100m, 0.5, 1e-3);
  // Lateral error of a linearly growing heading error: s^2 * k / 2 with k in rad/m.
  EXPECT_NEAR(d.final_position_error_m, 0.5 * 199.0 * 199.0 * 0.005 * kDegToRad, 0.01);
}

TEST(OdometryDrift, NonFiniteOutputsAreFlaggedAndSkipped) {
  const TruthTrajectory truth = straight_truth();
  std::vector<OdometrySample> o = {odo(1.0, Eigen::Vector3d::Zero(), 0), odo(2.0, Eigen::Vector3d(NAN, 0, 0), 0),
                                   odo(3.0, Eigen::Vector3d(2, 0, 0), 0)};
  o[2].degenerate = true;
  const OdometryDrift d = odometry_drift(truth, o);
  EXPECT_FALSE(d.finite);
  EXPECT_EQ(d.samples, 2);
  EXPECT_EQ(d.degenerate_samples, 1);
  EXPECT_NEAR(d.final_position_error_m, 0.0, 1e-9);
}

}  // namespace
}  // namespace winta::eval

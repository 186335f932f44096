// Calibration errors (sim/world/calibration_error.h): the nominal mounting against its closed
// forms (nominal = true composed with the error, on the right; lever-arm errors added in v), and
// a lever-arm error d seen as the GNSS offset -R_n_b R_b_v d that turns with the heading.
#include "sim/world/calibration_error.h"

#include <gtest/gtest.h>

#include <cstring>

#include "core/rotation.h"
#include "sim/gnss/gnss_generator.h"

namespace winta::sim {
namespace {

Eigen::Matrix3d rot_deg(double r, double p, double y) {
  return quat_from_euler(r * kDegToRad, p * kDegToRad, y * kDegToRad).toRotationMatrix();
}

VehicleOptions tilted_suv() {
  VehicleOptions v = default_vehicle_options("suv");
  v.rpy_v_imu_deg = Eigen::Vector3d(1.0, -2.0, 90.0);
  v.rpy_v_lidar_deg = Eigen::Vector3d(0.0, 3.0, -5.0);
  return v;
}

TEST(CalibrationError, NoErrorIsTheTrueMountingBitForBit) {
  for (const VehicleOptions& v : {default_vehicle_options("suv"), default_vehicle_options("robot"), tilted_suv()}) {
    const Mounting t = mounting_from_vehicle(v), n = nominal_mounting(v, CalibrationError{});
    EXPECT_EQ(std::memcmp(t.p_b_antenna_m.data(), n.p_b_antenna_m.data(), 3 * sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(t.p_b_lidar_m.data(), n.p_b_lidar_m.data(), 3 * sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(t.q_b_lidar.coeffs().data(), n.q_b_lidar.coeffs().data(), 4 * sizeof(double)), 0);
  }
}

TEST(CalibrationError, LidarRotationErrorActsInTheLidarFrame) {
  const VehicleOptions v = tilted_suv();
  CalibrationError e;
  e.lidar_rpy_deg = Eigen::Vector3d(0.3, -0.2, 0.5);
  const Mounting t = mounting_from_vehicle(v), n = nominal_mounting(v, e);
  const Eigen::Matrix3d expected = t.q_b_lidar.toRotationMatrix() * rot_deg(0.3, -0.2, 0.5);
  EXPECT_LT((n.q_b_lidar.toRotationMatrix() - expected).norm(), 1e-12);
  EXPECT_LT((n.p_b_lidar_m - t.p_b_lidar_m).norm(), 1e-12);
  EXPECT_LT((n.p_b_antenna_m - t.p_b_antenna_m).norm(), 1e-12);
  // an upright LiDAR: a yaw error e turns the nominal LiDAR x axis e to the left (CCW from above),
  // i.e. by -e about the body's down axis
  VehicleOptions upright = default_vehicle_options("robot");
  CalibrationError yaw;
  yaw.lidar_rpy_deg = Eigen::Vector3d(0.0, 0.0, 2.0);
  const Eigen::Vector3d x_b = nominal_mounting(upright, yaw).q_b_lidar * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::atan2(x_b.y(), x_b.x()) * kRadToDeg, -2.0, 1e-9) << "y_b points right: left is negative";
}

TEST(CalibrationError, LeverArmErrorsAddInTheVehicleFrame) {
  const VehicleOptions v = tilted_suv();
  CalibrationError e;
  e.gnss_lever_arm_m = Eigen::Vector3d(0.05, -0.02, 0.01);
  e.lidar_xyz_m = Eigen::Vector3d(-0.03, 0.04, 0.0);
  const Mounting t = mounting_from_vehicle(v), n = nominal_mounting(v, e);
  const Eigen::Matrix3d R_b_v = R_v_b(v).transpose();
  EXPECT_LT((n.p_b_antenna_m - t.p_b_antenna_m - R_b_v * e.gnss_lever_arm_m).norm(), 1e-12);
  EXPECT_LT((n.p_b_lidar_m - t.p_b_lidar_m - R_b_v * e.lidar_xyz_m).norm(), 1e-12);
  EXPECT_LT((n.q_b_lidar.toRotationMatrix() - t.q_b_lidar.toRotationMatrix()).norm(), 1e-12);
}

TEST(CalibrationError, ImuRotationErrorTurnsEverySensorSeenFromTheImu) {
  const VehicleOptions v = tilted_suv();
  CalibrationError e;
  e.imu_rpy_deg = Eigen::Vector3d(0.5, 0.25, -1.0);
  const Mounting t = mounting_from_vehicle(v), n = nominal_mounting(v, e);
  const Eigen::Matrix3d Et = rot_deg(0.5, 0.25, -1.0).transpose();
  EXPECT_LT((n.p_b_antenna_m - Et * t.p_b_antenna_m).norm(), 1e-12);
  EXPECT_LT((n.p_b_lidar_m - Et * t.p_b_lidar_m).norm(), 1e-12);
  EXPECT_LT((n.q_b_lidar.toRotationMatrix() - Et * t.q_b_lidar.toRotationMatrix()).norm(), 1e-12);
}

TEST(CalibrationError, ValidateNamesTheKeyAndTheBound) {
  CalibrationError e;
  EXPECT_TRUE(e.validate().empty());
  e.lidar_rpy_deg.z() = 12.0;
  e.gnss_lever_arm_m.x() = std::nan("");
  const auto problems = e.validate();
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].rfind("lidar_rpy_deg must be", 0), 0u) << problems[0];
  EXPECT_NE(problems[0].find("10 deg"), std::string::npos) << problems[0];
  EXPECT_EQ(problems[1].rfind("gnss_lever_arm_m must be", 0), 0u) << problems[1];
}

// The GNSS antenna is simulated at the true lever arm; an estimator that removes the nominal one
// from a FIX is left with p_gnss - (p + R_n_b p_b_nominal) = R_n_b (p_b_true - p_b_nominal)
// = -R_n_b R_b_v d: d itself at heading 0, turned with the heading.
TEST(CalibrationError, LeverArmErrorIsAGnssOffsetTurningWithTheHeading) {
  VehicleOptions v = default_vehicle_options("robot");
  CalibrationError e;
  e.gnss_lever_arm_m = Eigen::Vector3d(0.05, 0.0, 0.0);  // believed 5 cm further forward
  const Mounting truth_mount = mounting_from_vehicle(v), nominal = nominal_mounting(v, e);
  GnssOptions o;
  o.fix = GnssStateError{1e-7, 1e-7, 0.0, 0.0, 60.0, 0.0};  // noise-free FIX
  const LocalNedFrame frame(Geodetic{30.5 * kDegToRad, 114.3 * kDegToRad, 20.0});
  for (double yaw_deg : {0.0, 90.0, 180.0, -45.0}) {
    TruthTrajectory truth;
    TruthSample s;
    s.p_n_m = Eigen::Vector3d(3.0, -4.0, -0.5);
    s.q_n_b = quat_from_euler(0.0, 0.0, yaw_deg * kDegToRad);
    truth.samples = {s, s};
    truth.samples[1].t_s = 5.0;
    const GnssResult g = generate_gnss(truth, truth_mount, frame, o, {}, 1);
    ASSERT_FALSE(g.samples.empty());
    const Eigen::Vector3d residual = g.samples.front().p_n_m - (s.p_n_m + s.q_n_b * nominal.p_b_antenna_m);
    const double y = yaw_deg * kDegToRad;
    EXPECT_NEAR(residual.x(), -0.05 * std::cos(y), 1e-5) << "yaw " << yaw_deg;
    EXPECT_NEAR(residual.y(), -0.05 * std::sin(y), 1e-5) << "yaw " << yaw_deg;
    EXPECT_NEAR(residual.z(), 0.0, 1e-5);
  }
}

}  // namespace
}  // namespace winta::sim

#include "sim/world/calibration_error.h"

#include <sstream>

#include "core/rotation.h"

namespace winta::sim {

namespace {

Eigen::Matrix3d rotation_deg(const Eigen::Vector3d& rpy_deg) {
  return quat_from_euler(rpy_deg.x() * kDegToRad, rpy_deg.y() * kDegToRad, rpy_deg.z() * kDegToRad).toRotationMatrix();
}

void check(const Eigen::Vector3d& v, double bound, const std::string& name, const char* unit,
           std::vector<std::string>& errors) {
  if (v.allFinite() && v.cwiseAbs().maxCoeff() <= bound) return;
  std::ostringstream msg;
  msg << name << " must be 3 finite values within +-" << bound << " " << unit;
  errors.push_back(msg.str());
}

}  // namespace

bool CalibrationError::any() const {
  return !lidar_rpy_deg.isZero(0.0) || !lidar_xyz_m.isZero(0.0) || !gnss_lever_arm_m.isZero(0.0) ||
         !imu_rpy_deg.isZero(0.0);
}

std::vector<std::string> CalibrationError::validate() const {
  std::vector<std::string> e;
  check(lidar_rpy_deg, kMaxCalibrationAngleDeg, "lidar_rpy_deg", "deg", e);
  check(lidar_xyz_m, kMaxCalibrationOffsetM, "lidar_xyz_m", "m", e);
  check(gnss_lever_arm_m, kMaxCalibrationOffsetM, "gnss_lever_arm_m", "m", e);
  check(imu_rpy_deg, kMaxCalibrationAngleDeg, "imu_rpy_deg", "deg", e);
  return e;
}

winta::Mounting nominal_mounting(const VehicleOptions& vehicle, const CalibrationError& error) {
  if (!error.any()) return mounting_from_vehicle(vehicle);
  const Eigen::Matrix3d R_b_v = (R_v_b(vehicle) * rotation_deg(error.imu_rpy_deg)).transpose();
  const Eigen::Matrix3d R_v_lidar_nominal = R_v_lidar(vehicle) * rotation_deg(error.lidar_rpy_deg);
  winta::Mounting m;
  m.p_b_antenna_m = R_b_v * (vehicle.p_v_antenna_m + error.gnss_lever_arm_m - vehicle.p_v_imu_m);
  m.p_b_lidar_m = R_b_v * (vehicle.p_v_lidar_m + error.lidar_xyz_m - vehicle.p_v_imu_m);
  m.q_b_lidar = Eigen::Quaterniond(R_b_v * R_v_lidar_nominal).normalized();
  return m;
}

}  // namespace winta::sim

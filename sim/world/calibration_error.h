#pragma once
// Extrinsic calibration errors: the simulator mounts the sensors where VehicleOptions says (the
// truth); the estimator is given the nominal mounting, the true one perturbed by these errors,
// as a real system is given the result of an imperfect calibration.
//
// Sign convention: nominal = true composed with the error, the error acting in the sensor's own
// frame (on the right), lever-arm errors added in the vehicle frame v (FRD) in which the
// scenario gives the lever arms:
//   R_v_lidar_nominal = R_v_lidar_true * R(lidar_rpy_deg)   (ZYX about the LiDAR's FLU axes)
//   R_v_b_nominal     = R_v_b_true     * R(imu_rpy_deg)     (ZYX about the IMU's FRD axes)
//   p_v_lidar_nominal   = p_v_lidar_true   + lidar_xyz_m
//   p_v_antenna_nominal = p_v_antenna_true + gnss_lever_arm_m
// and the nominal Mounting (relative to b, what the estimator uses) follows from these exactly
// as mounting_from_vehicle() makes the true one. Example: lidar_rpy_deg = (0, 0, +1) means the
// estimator believes the LiDAR is turned 1 deg further to the left (counter-clockwise seen from
// above) than it is. The IMU stays where it is (p_v_imu_m): the estimator works in b, so only
// where the other sensors sit relative to b matters, and an IMU rotation error turns all of them.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/mounting.h"
#include "sim/world/vehicle.h"

namespace winta::sim {

struct CalibrationError {
  Eigen::Vector3d lidar_rpy_deg = Eigen::Vector3d::Zero();     // LiDAR rotation error, roll pitch yaw [deg]
  Eigen::Vector3d lidar_xyz_m = Eigen::Vector3d::Zero();       // LiDAR position error in v [m]
  Eigen::Vector3d gnss_lever_arm_m = Eigen::Vector3d::Zero();  // antenna position error in v [m]
  Eigen::Vector3d imu_rpy_deg = Eigen::Vector3d::Zero();       // IMU-to-vehicle rotation error [deg]

  bool any() const;  // some error is non-zero
  // Names every invalid field; empty when valid (finite, angles within kMaxCalibrationAngleDeg, offsets
  // within kMaxCalibrationOffsetM: beyond those it is a different mounting, not a calibration error).
  std::vector<std::string> validate() const;
};

inline constexpr double kMaxCalibrationAngleDeg = 10.0;
inline constexpr double kMaxCalibrationOffsetM = 1.0;

// The mounting the estimator is given. With no error it is mounting_from_vehicle(vehicle), bit
// for bit.
winta::Mounting nominal_mounting(const VehicleOptions& vehicle, const CalibrationError& error);

}  // namespace winta::sim

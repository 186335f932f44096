#pragma once
// IMU-driven motion compensation: every point, measured in the sensor frame at its own time, is
// moved into the body frame at the scan end time using the propagated poses inside the scan
// (FAST-LIO2's backward propagation, here evaluated in closed form per IMU step).
#include <Eigen/Core>
#include <vector>

#include "core/lidar_scan.h"
#include "core/mounting.h"
#include "estimator/lio/imu_propagator.h"

namespace winta::est {

struct DeskewInput {
  double min_range_m = 1.0;   // [m] points closer are dropped
  double max_range_m = 120.0; // [m] points farther are dropped
  int point_stride = 1;       // [-] keep every n-th point
};

// nodes: propagation steps covering the scan (sorted by t_s, non-empty); R_l_end/p_l_end: body pose
// at scan.t_end_s from the same propagation. Returns points in the body frame at the scan end.
std::vector<Eigen::Vector3f> deskew_scan(const LidarScan& scan, const Mounting& mounting,
                                         const std::vector<ImuPoseNode>& nodes, const Eigen::Matrix3d& R_l_end,
                                         const Eigen::Vector3d& p_l_end, const DeskewInput& in);

// The propagation nodes of a scan moved onto a corrected end state (pose R/p and velocity v at
// t_end_s), for a second deskew after the update: the correction's rigid part (end pose prior ->
// posterior) is applied to every node, and its velocity part dv = v_post - R_corr v_prior as a
// constant velocity error over the scan (p -= dv (t_end - t)). A rigid correction leaves the
// deskewed points unchanged; dv moves each point by dv (t_end - t), up to 0.3 m in a 0.1 s sweep at
// the 3 m/s of a start in motion. The in-scan acceleration error (gravity correction, dg dt^2 / 2,
// below 1 cm for a 0.1 s sweep and a 1.5 m/s^2 tilt error) is left in.
struct NodeEndState {
  Eigen::Matrix3d R_l_b;
  Eigen::Vector3d p_l_m;
  Eigen::Vector3d v_l_mps;
};
void correct_nodes(std::vector<ImuPoseNode>* nodes, double t_end_s, const NodeEndState& prior,
                   const NodeEndState& posterior);

}  // namespace winta::est

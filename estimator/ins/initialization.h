#pragma once
// Initialization shared by every method (so that comparisons are fair):
//  - static start only from evidence: the IMU's statistics against its noise, confirmed by
//    GNSS where available (static_detector.h); no levelling and no ZUPT over data that moves;
//  - roll/pitch from the mean specific force of the static start (levelling), or, starting in
//    motion, from the specific force minus the acceleration GNSS observes (motion_alignment.h);
//  - gyro bias from the static gyro mean minus the Earth rate (optional);
//  - heading = a prior supplied by the caller (truth + N(0, sigma) in simulation): a low-cost
//    IMU cannot gyrocompass (Earth rate 15 deg/h is below its bias), see estimator/docs/math.md;
//  - position from the first usable GNSS epoch minus the rotated lever arm.
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "core/geodesy.h"
#include "core/gnss_sample.h"
#include "core/imu_sample.h"
#include "core/mounting.h"
#include "estimator/ins/error_state_ekf.h"
#include "estimator/ins/initialization_options.h"
#include "estimator/ins/motion_alignment.h"
#include "estimator/ins/static_detector.h"
#include "estimator/ins/nav_state.h"

namespace winta::est {

// Heading prior of the body at the start: yaw of R_n_b (ZYX) and its 1-sigma.
struct InitialHeading {
  double yaw_rad = 0.0;    // [rad]
  double sigma_rad = 0.0;  // [rad]; 0 = exact (a tiny floor keeps P positive definite)
};

// Roll and pitch [rad] of R_n_b from a static specific force f_b = C_b_n (0, 0, -g).
std::pair<double, double> level_from_specific_force(const Eigen::Vector3d& f_b_mps2);

struct Initialization {
  bool ok = false;
  std::string reason;                  // why not ok
  NavState x0;                         // at the first usable GNSS epoch (static) or the third (in motion)
  ImuErrors errors0;
  EkfMatrix P0;
  StaticStart static_start;
  std::size_t first_gnss_index = 0;    // index of the epoch that gave the position
  bool in_motion = false;              // initialised by the in-motion alignment
  std::string note;                    // how it was initialized (for the event log)
};

Initialization initialize_navigation(const LocalNedFrame& frame, const std::vector<ImuSample>& imu,
                                     const std::vector<GnssSample>& gnss, const Mounting& mounting,
                                     const InitialHeading& heading, const InitOptions& init_options,
                                     const EkfOptions& ekf_options);

// Splits one IMU interval at t_split_s (strictly inside it) by linear apportioning of the
// increments (constant rate within the interval).
std::pair<ImuSample, ImuSample> split_imu(const ImuSample& s, double t_split_s);

}  // namespace winta::est

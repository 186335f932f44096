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
#include <optional>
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

// Heading prior of the body: yaw of R_n_b (ZYX) at time t_s and its 1-sigma. A method that starts
// at another epoch (the in-motion alignment's third fix, lio_only after the LIO settled, the first
// FIX after a start in an outage) carries the yaw there by the gyro (heading_at).
struct InitialHeading {
  double yaw_rad = 0.0;    // [rad]
  double sigma_rad = 0.0;  // [rad]; 0 = exact (a tiny floor keeps P positive definite)
  std::optional<double> t_s;  // [s] the epoch the yaw belongs to; none = whichever epoch a method starts at
};

// The prior carried to t_s by the body-z yaw rate (gyro_yaw_change from a level attitude: the
// start's roll and pitch are not known yet; for a ground vehicle that tilt turns yaw at second
// order). Unchanged if the prior has no time or already belongs to t_s.
InitialHeading heading_at(const InitialHeading& prior, const std::vector<ImuSample>& imu, double t_s, double lat_rad);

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

#pragma once
// Options of the initialization shared by every method: static detection, levelling, the
// in-motion alignment and the gyro-bias initialisation. Plain struct with defaults; the lead
// maps the scenario's `estimator.init` block onto it.
#include <string>
#include <vector>

#include "core/gnss_sample.h"

namespace winta::est {

struct InitOptions {
  // --- static detection (static_detector.h) ---
  double static_window_s = 0.5;            // sliding window of the static detector [s]. Default 0.5.
  double static_gyro_max_rad_s = 0.0175;   // max |window-mean gyro rate| [rad/s]. Default 0.0175 (1 deg/s).
  double static_accel_std_max_mps2 = 0.1;  // max std of |f| within the window [m/s^2]. Default 0.1.
  double static_accel_dev_max_mps2 = 0.3;  // max ||f| - g| of the window mean [m/s^2]. Default 0.3.
  double static_accel_change_max_mps2 = 0.1;  // max |window-mean f - first-window mean f| [m/s^2]. Default 0.1.
  // Per-axis std of the samples in a window against the IMU's white noise: at most
  // static_noise_ratio x the per-sample sigma (VRW / sqrt(dt), ARW / sqrt(dt)), but never
  // below the floors (an ideal IMU has no noise; an idling engine shakes the sensor).
  double static_noise_ratio = 3.0;         // [-]. Default 3.
  double static_accel_noise_floor_mps2 = 0.05;  // [m/s^2]. Default 0.05.
  double static_gyro_noise_floor_rad_s = 0.005; // [rad/s]. Default 0.005.
  // Onset refinement: a sample more than this many sigmas from the static mean, followed by a
  // mean that is too, starts the motion (refine_motion_onset). Default 4.
  double static_onset_sigma = 4.0;         // [-]
  // GNSS confirmation: an epoch farther from the first usable epoch than
  // max(floor, factor * combined horizontal sigma) shows motion.
  double static_gnss_sigma_factor = 3.0;   // [-]. Default 3.
  double static_gnss_motion_floor_m = 0.02;  // displacement always tolerated [m]. Default 0.02.
  // A GNSS epoch confirms a standstill only if it also rules out a level vehicle accelerating
  // with the IMU's horizontal specific force, unless that acceleration would tilt the levelling
  // by less than this [deg]. Default 0.2.
  double static_tilt_ambiguity_deg = 0.2;
  double min_static_s = 1.0;               // shorter static starts are not used for levelling [s]. Default 1.0.
  bool init_gyro_bias = true;              // gyro bias = static gyro mean - C_b_n omega_ie. Default true.
  GnssStatus min_first_fix_status = GnssStatus::Single;  // worst status accepted for the initial position. Default Single.

  // --- in-motion alignment (motion_alignment.h) ---
  double unlevelled_roll_pitch_sigma_deg = 3.0;  // roll/pitch sigma when neither a static start nor an in-motion
                                                 // alignment is possible (roll = pitch = 0) [deg]. Default 3.
  double moving_roll_pitch_sigma_deg = 1.0;  // roll/pitch sigma of the in-motion alignment [deg]. Default 1.
  double moving_velocity_sigma_mps = 0.5;  // initial velocity sigma when starting in motion (GNSS differences) [m/s]. Default 0.5.
  double alignment_max_gap_s = 2.5;        // max gap between the three GNSS epochs of the alignment [s]. Default 2.5.
  bool heading_from_course = false;        // in motion, take the yaw from the GNSS course instead of the prior
                                           // (assumes body x along the direction of travel). Default false: the
                                           // prior stays the experiment's factor.
  double course_min_speed_mps = 2.0;       // ... only above this horizontal speed [m/s]. Default 2.
  double course_yaw_sigma_deg = 2.0;       // ... yaw sigma of the course (side slip, mounting) [deg]. Default 2.

  std::vector<std::string> validate() const;
};

}  // namespace winta::est

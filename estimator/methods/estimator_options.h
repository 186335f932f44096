#pragma once
// Options of all methods: the EKF, the common initialization, WinTA-GIL and the runner itself.
// The lead maps the scenario's `estimator` JSON block onto this struct.
#include <string>
#include <vector>

#include "estimator/ins/ekf_options.h"
#include "estimator/ins/initialization.h"
#include "estimator/methods/lio_pose_fusion.h"
#include "estimator/winta/winta_options.h"

namespace winta::est {

// The testbed's additions to WinTA-GIL that make its injection consistent with the filter it feeds
// (estimator/docs/math.md, "Re-used GNSS information"); used by winta_gil_consistent only, so
// that winta_gil stays the paper's method.
struct WintaConsistency {
  bool discount_reused_gnss = true;      // inject only the yaw information the filter lacks. Default true.
  double informative_sigma_ratio = 0.8;  // inject only when sigma <= ratio * the filter's yaw sigma; 0 = off [-]. Default 0.8.
  bool geometric_sigma_floor = true;     // floor sigma_psi at the window-geometry yaw sigma. Default true.
};

// How the Baseline family (baseline, winta_gil and its variants) fuses the LIO (math.md,
// "Baseline LIO fusion"). Velocity: the LIO body velocity, which needs no l->n yaw. Pose: the
// LIO pose through an l->n transform anchored from the filter (lio_pose_fusion.h).
enum class LioFusion { Velocity = 0, Pose = 1 };

struct EstimatorOptions {
  EkfOptions ekf;        // INS/EKF noise and initial uncertainty
  InitOptions init;      // static detection, levelling, gyro-bias init
  WintaOptions winta;    // WinTA-GIL as published (methods 5-9; the runner sets the ablation flags and method name)
  WintaConsistency winta_consistent;  // what winta_gil_consistent adds

  double output_rate_hz = 10.0;            // fused methods output on this grid plus at every GNSS epoch [Hz]. Default 10.

  // --- GNSS position updates (gnss_ins, baseline, winta_*) ---
  GnssStatus min_update_status = GnssStatus::Single;  // worse epochs are not used. Default Single.
  double sigma_scale_fix = 1.0;            // reported sigma multiplier for FIX epochs [-]. Default 1.
  double sigma_scale_float = 1.0;          // ... FLOAT [-]. Default 1.
  double sigma_scale_dgps = 1.0;           // ... DGPS [-]. Default 1.
  double sigma_scale_single = 1.0;         // ... SINGLE [-]. Default 1.
  double gnss_sigma_floor_m = 0.005;       // per-axis floor of the used sigma [m]. Default 0.005.
  double gnss_nis_gate = 0.0;              // reject an epoch whose NIS exceeds this (3 dof); 0 = off [-]. Default 0.

  // --- zero-velocity updates during the detected static start (all fused methods alike) ---
  bool zupt_static_start = true;           // Default true.
  double zupt_sigma_mps = 0.01;            // per-axis sigma [m/s]. Default 0.01.
  double zupt_rate_hz = 10.0;              // [Hz]. Default 10.

  // --- non-holonomic constraint (land vehicles; all fused methods alike) ---
  // Body lateral and vertical velocity = 0 with this per-axis sigma, applied at zupt_rate_hz
  // after the static start; 0 = off [m/s]. Default 0 (KF-GINS has no NHC). Needs body x
  // along the vehicle's forward axis. It bounds the tilt-driven drift of a vibrating
  // consumer IMU in GNSS outages (tools/app/replay_notes.md).
  double nhc_sigma_mps = 0.0;

  // --- LIO relative-motion updates (baseline, winta_*) ---
  // The update's covariance is the LIO's own velocity covariance rotated into the body, with its
  // eigenvalues floored at this sigma^2 (lio_velocity_covariance.h). Default 0.05.
  double lio_velocity_sigma_mps = 0.05;    // floor of the per-axis sigma of the LIO body velocity R_l_b^T v_l [m/s].
  bool lio_velocity_use_covariance = true; // use the LIO's velocity covariance (false: the floor alone). Default true.
  // The velocity error's correlation time: the LIO's covariance is multiplied by
  // (1 + rho) / (1 - rho), rho = exp(-dt / tau), dt the interval since the previous LIO update,
  // before the floor (lio_velocity_covariance.h); 0 = off (white) [s]. Default 1:
  // the measured integrated autocorrelation of the LIO velocity error is 20-46 outputs at 10 Hz on
  // seq001 (tau ~ 1-2.3 s), 4-50 elsewhere (math.md, "LIO covariances").
  double lio_velocity_correlation_s = 1.0;
  double lio_update_rate_hz = 10.0;        // at most this many LIO updates per second [Hz]. Default 10.
  LioFusion lio_fusion = LioFusion::Velocity;  // Default velocity (the reason: math.md, "Baseline LIO fusion").
  LioPoseFusionOptions lio_pose;           // pose fusion only; its drift model is taken from lio_drift_* below
  bool lio_skip_degenerate = true;         // do not use samples flagged degenerate. Default true.
  // Do not use samples the LIO flags `settling` (its registrations not yet consistent with its own
  // prediction after a start in motion: OdometrySample::settling). Default true.
  bool lio_skip_settling = true;
  // Reject a LIO body-velocity update whose NIS (3 dof) exceeds this: a LIO that has lost its map
  // (a velocity metres per second off with a centimetre-per-second sigma) must not pull a filter that
  // GNSS holds. chi2(3) at 1 - 1e-4 = 21.1; 0 = off [-]. Default 21.1 (math.md, "LIO velocity gate").
  double lio_velocity_nis_gate = 21.1;

  // --- lio_only: drift of the dead-reckoned LIO (random walk in distance; lio_drift_model.h) ---
  // Defaults: moment fits over 8 Mid-360 runs of building02/street02 (tools/calibrate_lio_drift.py,
  // math.md "lio_only drift model"): sigma after 100 m = 0.043 deg yaw, 2.1 cm per horizontal axis, 5.1 cm vertical.
  double lio_drift_yaw_rad2_per_m = 5.7e-9;  // yaw variance per metre travelled [rad^2/m]. Default 5.7e-9.
  double lio_drift_pos_h_m2_per_m = 4.5e-6;  // horizontal position variance per axis per metre [m^2/m]. Default 4.5e-6.
  double lio_drift_pos_v_m2_per_m = 2.6e-5;  // vertical position variance per metre [m^2/m]. Default 2.6e-5.
  // 10: the LIO's own velocity variance is ~12x larger on degenerate than on good Mid-70 scans
  // (6.6 vs 1.9 cm/s); the measured Mid-70 drift needs far more (it is a scale error, not a walk: math.md).
  double lio_drift_degenerate_factor = 10.0; // a metre covered by a degenerate scan counts this many times [-]. Default 10.
  // The distortion of the displacement a degenerate LIO reports, a constant linear map per run
  // (lio_drift_model.h). 0.1: moment fit over 11 held-out Mid-70 runs (seq001 and seq002, seeds 901-906;
  // math.md "lio_only drift model"), 0.105, rounded down; Mid-360 worlds are rarely degenerate.
  double lio_drift_degenerate_scale_sigma = 0.1;  // [-]. Default 0.1.

  // --- gnss_only ---
  double course_min_speed_mps = 1.0;       // the GNSS course gives the lever-arm yaw above this speed [m/s]. Default 1.

  std::vector<std::string> validate() const;  // names every bad field (including the nested structs)
};

}  // namespace winta::est

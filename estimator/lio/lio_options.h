#pragma once
// Options of the LiDAR-inertial odometry (FAST-LIO2 / Faster-LIO style iterated ESKF).
// Defaults follow REFERENCE.md "LiDAR odometry practice" and a loosely tuned ADIS16465-class IMU.
#include <string>
#include <vector>

#include "estimator/lio/voxel_downsample.h"

namespace winta::est {

// Which voxels of the hashed map are searched for the approximate k nearest neighbours.
enum class NeighbourVoxels {
  Centre7 = 7,   // the query's voxel and its 6 face neighbours
  Octant8 = 8,   // the 2x2x2 block of voxels nearest to the query (covers >= voxel/2 each way)
  Full27 = 27,   // the full 3x3x3 block
};

struct LioOptions {
  // --- static-start initialization (levelling + gyro bias) ---
  double init_static_duration_s = 1.0;    // [s] static IMU data that completes the init; default 1.0
  double init_min_duration_s = 0.3;       // [s] if motion starts earlier, init on at least this much; default 0.3
  double init_gyro_motion_rad_s = 0.03;   // [rad/s] |omega| above this counts as motion; default 0.03
  double init_accel_motion_mps2 = 0.3;    // [m/s^2] |f - window mean| above this counts as motion; default 0.3
  double init_trend_window_s = 0.2;       // [s] means compared by the trend test (static_initializer.h); default 0.2

  // --- scan preprocessing ---
  double min_range_m = 1.0;     // [m] drop points closer than this (vehicle body, noise); default 1.0
  double max_range_m = 120.0;   // [m] drop points farther than this; default 120
  int point_stride = 1;         // [-] keep every n-th raw point before deskew (1 = all); default 1
  double scan_voxel_m = 0.5;    // [m] voxel edge of the scan downsampling; default 0.5
  DownsampleMode downsample_mode = DownsampleMode::NearestToCentroid;  // keep real points; default NearestToCentroid

  // --- local map (hashed voxels, iVox / KISS-ICP style) ---
  double map_voxel_m = 1.0;               // [m] voxel edge of the map hash; default 1.0
  // 10 rather than 20: with 1 m voxels and 0.2 m spacing a planar voxel holds ~25 candidates, and
  // keeping the first 10 halves the kNN work; on the paper analogs it also lowered the yaw drift
  // (building02: max |yaw error| 0.87 -> 0.07 deg), as stale points seen from far are fewer.
  int map_max_points_per_voxel = 10;      // [-] capacity of one map voxel; default 10
  double map_min_point_spacing_m = 0.2;   // [m] a new map point must be this far from the voxel's points; default 0.2
  double map_radius_m = 150.0;            // [m] voxels farther than this from the pose are removed; default 150
  double map_prune_travel_m = 10.0;       // [m] prune the map after this much travel; default 10
  NeighbourVoxels neighbour_voxels = NeighbourVoxels::Octant8;  // kNN search set; default Octant8

  // --- point-to-plane registration inside the iterated update ---
  // FAST-LIO2 fits planes to 5 neighbours. On ring-structured scans (VLP-16-like, 1-2 m between
  // rings on far walls) 5 neighbours are often from one or two rings, and near box edges a few of
  // them span two faces within 0.1 m; 8 neighbours plus the extent test below removed a drift of
  // metres on the synthetic room drive (tests/estimator/lio) to centimetres.
  int knn = 8;                         // [-] neighbours for one plane fit; default 8
  double max_neighbour_dist_m = 2.236; // [m] reject if the k-th neighbour is farther (sqrt 5); default 2.236
  double plane_threshold_m = 0.1;      // [m] every neighbour within this of the fitted plane; default 0.1
  double plane_min_extent_m = 0.2;     // [m] neighbours' std along the 2nd principal axis (not a line); default 0.2
  // Correspondences from cached per-voxel planes first (VoxelMap-style; VoxelHashMap::voxel_plane):
  // a point whose map voxel holds >= voxel_plane_min_points points that pass the plane tests above
  // is matched to that voxel's plane, and only the rest run kNN + fit.
  bool voxel_planes = true;            // [-] default true
  int voxel_plane_min_points = 8;      // [-] points a voxel needs for its own plane; default 8
  double voxel_plane_threshold_m = 0.05;  // [m] every point of the voxel within this of its plane; default 0.05
  double residual_gate = 0.9;          // [-] FAST-LIO score 1 - 0.9|r|/sqrt(|q|) must exceed this; default 0.9
  int max_iterations = 4;              // [-] iterations of the iterated update; default 4
  double research_rot_rad = 0.005;     // [rad] re-run the kNN search if the pose moved more than this; default 0.005
  double research_trans_m = 0.05;      // [m] ... or more than this since the last search; default 0.05
  double converge_rot_rad = 1e-4;      // [rad] iteration converged below this rotation step; default 1e-4
  double converge_trans_m = 1e-3;      // [m] ... and below this translation step; default 1e-3
  // FAST-LIO2 / Faster-LIO register ~1-2 k downsampled points per scan; the correspondence search
  // is most of the LIO's cost, so this cap sets it. 800 is the smallest that keeps the >= 500 m
  // VLP-16 street canyon under 0.5 % drift (the measured trade-off: estimator/lio/README.md).
  int max_registration_points = 800;   // [-] evenly thinned to at most this many for the update (0 = all); default 800
  double point_sigma_m = 0.05;         // [m] std of one point-to-plane residual; default 0.05
  // A scan is deskewed with the predicted velocity. When the update corrects that velocity by dv,
  // the sweep was smeared by up to |dv| T_sweep (0.3 m at the 3 m/s of a start in motion), a bias
  // the point-to-plane residuals do not model: the scan is deskewed again with the corrected
  // velocity and registered again from the same prediction, up to deskew_max_passes times, while
  // |dv| T_sweep exceeds redeskew_min_shift_m. In steady tracking dv is mm/s and one pass is made.
  int deskew_max_passes = 3;           // [-] deskew + update passes per scan (1 = FAST-LIO's single pass); default 3
  double redeskew_min_shift_m = 0.01;  // [m] deskew again when the velocity correction moves points this much; default 0.01
  // Both thresholds are sums over the registered points (an "effective number of points" along the
  // weakest direction). The flag scales with max_registration_points (5 at 1000 -> 4 at 800), so a scan
  // is called degenerate about as often as before. The remapping threshold stays 5: lowered with the
  // cap it let weakly constrained directions into the update and the synthetic room drive's yaw error grew
  // from 0.02 to 0.13-0.18 deg (tests/estimator/lio); at 5 the prior decides there.
  double degeneracy_min_eig = 4.0;     // [-] flag degenerate if min eig of sum(n n^T) (translation) is below; default 4
  double degeneracy_project_eig = 5.0; // [-] pose directions with info eigenvalue (sum h h^T) below this are
                                       //     left to the IMU prediction; default 5

  // --- IMU noise (continuous-time densities) ---
  double gyro_noise_rad_s_rthz = 2e-3;     // [rad/s/sqrt(Hz)] angle random walk; default 2e-3
  double accel_noise_mps2_rthz = 2e-2;     // [m/s^2/sqrt(Hz)] velocity random walk; default 2e-2
  double gyro_bias_rw_rad_s2_rthz = 1e-5;  // [rad/s^2/sqrt(Hz)] gyro bias random walk; default 1e-5
  double accel_bias_rw_mps3_rthz = 1e-4;   // [m/s^3/sqrt(Hz)] accel bias random walk; default 1e-4

  // --- initial state uncertainty ---
  double init_sigma_rot_rad = 0.01;     // [rad] roll/pitch (yaw is 0 by definition of l); default 0.01
  double init_sigma_vel_mps = 0.05;     // [m/s] velocity at an assumed standstill; default 0.05
  double init_sigma_gyro_bias_rad_s = 1e-3;  // [rad/s] residual gyro bias; default 1e-3
  double init_sigma_accel_bias_mps2 = 0.05;  // [m/s^2] accel bias; default 0.05
  // --- the start is not a standstill (static_initializer.h: motion seen before the window, or the
  // first registrations refute it): it may be a constant velocity or acceleration the IMU cannot
  // see, so the start velocity 0 and the levelling are guesses ---
  int standstill_check_scans = 5;       // registrations after an assumed standstill that test it; default 5
  double standstill_check_alpha = 1e-4;  // [-] false-refutation probability of the chi-square test; default 1e-4
  double init_moving_sigma_vel_mps = 3.0;           // [m/s] velocity; default 3
  double init_moving_sigma_gravity_tilt_rad = 0.2;  // [rad] gravity direction (atan(a/g), a <= 2 m/s^2); default 0.2
  // After a refuted standstill the velocity is the registrations' mean since the last position fix:
  // it differs from the current one by up to a dt / 2 (0.3 m/s at 2 m/s^2 over 0.3 s) plus the
  // registration noise over dt (a few cm / 0.1-0.3 s).
  double refuted_standstill_sigma_vel_mps = 0.5;  // [m/s] that velocity's sigma; default 0.5
  // After a start in motion the outputs are flagged `settling` (OdometrySample) until settle_scans
  // consecutive non-degenerate registrations have pose corrections (rotation and position, 6 dof)
  // whose NIS against the predicted covariance is below the chi-square quantile at 1 - settle_alpha.
  // Rotation counts: a LIO can keep its positions consistent while its yaw turns against its own
  // prediction (math.md, "After a refuted standstill", 4).
  int settle_scans = 10;        // default 10 (1 s at 10 Hz)
  double settle_alpha = 0.01;   // [-] default 0.01 (chi2(6) quantile 16.8)

  // Names every field that is out of range; empty when the options are usable.
  std::vector<std::string> validate() const;
};

}  // namespace winta::est

#include "estimator/lio/lio_options.h"

namespace winta::est {

std::vector<std::string> LioOptions::validate() const {
  std::vector<std::string> bad;
  auto need = [&bad](bool ok, const char* what) {
    if (!ok) bad.emplace_back(what);
  };
  need(init_static_duration_s > 0, "init_static_duration_s must be > 0");
  need(init_min_duration_s > 0 && init_min_duration_s <= init_static_duration_s,
       "init_min_duration_s must be in (0, init_static_duration_s]");
  need(init_gyro_motion_rad_s > 0, "init_gyro_motion_rad_s must be > 0");
  need(init_accel_motion_mps2 > 0, "init_accel_motion_mps2 must be > 0");
  need(init_trend_window_s > 0 && 2.0 * init_trend_window_s <= init_static_duration_s,
       "init_trend_window_s must be in (0, init_static_duration_s / 2]");
  need(min_range_m >= 0 && max_range_m > min_range_m, "min_range_m/max_range_m must satisfy 0 <= min < max");
  need(point_stride >= 1, "point_stride must be >= 1");
  need(scan_voxel_m > 0, "scan_voxel_m must be > 0");
  need(map_voxel_m > 0, "map_voxel_m must be > 0");
  need(map_max_points_per_voxel >= 1, "map_max_points_per_voxel must be >= 1");
  need(map_min_point_spacing_m >= 0, "map_min_point_spacing_m must be >= 0");
  need(map_radius_m > map_voxel_m, "map_radius_m must exceed map_voxel_m");
  need(map_prune_travel_m > 0, "map_prune_travel_m must be > 0");
  need(neighbour_voxels == NeighbourVoxels::Centre7 || neighbour_voxels == NeighbourVoxels::Octant8 ||
           neighbour_voxels == NeighbourVoxels::Full27,
       "neighbour_voxels must be 7, 8 or 27");
  need(knn >= 3 && knn <= 16, "knn must be in [3, 16]");
  need(max_neighbour_dist_m > 0, "max_neighbour_dist_m must be > 0");
  need(plane_threshold_m > 0, "plane_threshold_m must be > 0");
  need(plane_min_extent_m >= 0, "plane_min_extent_m must be >= 0");
  need(voxel_plane_min_points >= 3 && voxel_plane_min_points <= 255, "voxel_plane_min_points must be in [3, 255]");
  need(voxel_plane_threshold_m > 0, "voxel_plane_threshold_m must be > 0");
  need(residual_gate >= 0 && residual_gate < 1, "residual_gate must be in [0, 1)");
  need(max_iterations >= 1 && max_iterations <= 20, "max_iterations must be in [1, 20]");
  need(research_rot_rad >= 0 && research_trans_m >= 0, "research_rot_rad/research_trans_m must be >= 0");
  need(converge_rot_rad > 0 && converge_trans_m > 0, "converge_rot_rad/converge_trans_m must be > 0");
  need(max_registration_points >= 0, "max_registration_points must be >= 0");
  need(point_sigma_m > 0, "point_sigma_m must be > 0");
  need(degeneracy_min_eig >= 0, "degeneracy_min_eig must be >= 0");
  need(degeneracy_project_eig >= 0, "degeneracy_project_eig must be >= 0");
  need(gyro_noise_rad_s_rthz > 0, "gyro_noise_rad_s_rthz must be > 0");
  need(accel_noise_mps2_rthz > 0, "accel_noise_mps2_rthz must be > 0");
  need(gyro_bias_rw_rad_s2_rthz >= 0, "gyro_bias_rw_rad_s2_rthz must be >= 0");
  need(accel_bias_rw_mps3_rthz >= 0, "accel_bias_rw_mps3_rthz must be >= 0");
  need(init_sigma_rot_rad > 0, "init_sigma_rot_rad must be > 0");
  need(init_sigma_vel_mps > 0, "init_sigma_vel_mps must be > 0");
  need(deskew_max_passes >= 1 && deskew_max_passes <= 10, "deskew_max_passes must be in [1, 10]");
  need(redeskew_min_shift_m > 0, "redeskew_min_shift_m must be > 0");
  need(standstill_check_scans >= 0, "standstill_check_scans must be >= 0");
  need(standstill_check_alpha > 0 && standstill_check_alpha < 0.5, "standstill_check_alpha must be in (0, 0.5)");
  need(init_moving_sigma_vel_mps > 0, "init_moving_sigma_vel_mps must be > 0");
  need(refuted_standstill_sigma_vel_mps > 0, "refuted_standstill_sigma_vel_mps must be > 0");
  need(settle_scans >= 0, "settle_scans must be >= 0");
  need(settle_alpha > 0 && settle_alpha < 0.5, "settle_alpha must be in (0, 0.5)");
  need(init_moving_sigma_gravity_tilt_rad > 0 && init_moving_sigma_gravity_tilt_rad < 1.0,
       "init_moving_sigma_gravity_tilt_rad must be in (0, 1)");
  need(init_sigma_gyro_bias_rad_s > 0, "init_sigma_gyro_bias_rad_s must be > 0");
  need(init_sigma_accel_bias_mps2 > 0, "init_sigma_accel_bias_mps2 must be > 0");
  return bad;
}

}  // namespace winta::est

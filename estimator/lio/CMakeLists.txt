# winta_lio: LiDAR-inertial odometry (iterated ESKF, IMU deskew, voxel-hash map, point-to-plane).
add_library(winta_lio STATIC
  lio_options.cpp
  voxel_downsample.cpp
  voxel_hash_map.cpp
  plane_fit.cpp
  imu_propagator.cpp
  static_initializer.cpp
  gravity_levelling.cpp
  scan_deskew.cpp
  iterated_update.cpp
  lidar_inertial_odometry.cpp
)
winta_target_defaults(winta_lio)
target_link_libraries(winta_lio PUBLIC winta_core Eigen3::Eigen)

# winta_ins: strapdown mechanization, error-state EKF and the common initialization (static
# detection, levelling, in-motion alignment).
add_library(winta_ins STATIC
  strapdown.cpp
  error_state_ekf.cpp
  initialization.cpp
  static_detector.cpp
  motion_alignment.cpp
  covariance_utils.cpp
  nhc_update.cpp
  gyro_yaw_change.cpp
)
winta_target_defaults(winta_ins)
target_link_libraries(winta_ins PUBLIC winta_core Eigen3::Eigen)

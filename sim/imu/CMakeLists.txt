# winta_sim_imu: IMU error models, presets, truth -> increment generator, Allan deviation, vibration.
add_library(winta_sim_imu STATIC
  allan.cpp
  imu_error_model.cpp
  imu_generator.cpp
  imu_kinematics.cpp
  imu_options.cpp
  vibration.cpp
  vibration_options.cpp
)
winta_target_defaults(winta_sim_imu)
target_link_libraries(winta_sim_imu PUBLIC winta_core Eigen3::Eigen)

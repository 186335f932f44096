# winta_methods: the nine named methods on one run's precomputed streams (IMU, GNSS, LIO
# odometry). Never links the LIO or the simulator.
add_library(winta_methods STATIC
  method_id.cpp
  estimator_options.cpp
  run_method.cpp
  gnss_only.cpp
  lio_only.cpp
  fused_methods.cpp
  lio_velocity_covariance.cpp
  lio_drift_model.cpp
  lio_pose_fusion.cpp
)
winta_target_defaults(winta_methods)
target_link_libraries(winta_methods PUBLIC winta_core winta_ins winta_wintagil Eigen3::Eigen)

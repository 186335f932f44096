# winta_sim_timing: sensor clocks (LiDAR offset, GNSS latency and stamp, IMU stamp jitter) applied
# to the simulated streams' stamps.
add_library(winta_sim_timing STATIC
  timing_options.cpp
  sensor_stamps.cpp
)
winta_target_defaults(winta_sim_timing)
target_link_libraries(winta_sim_timing PUBLIC winta_core Eigen3::Eigen)

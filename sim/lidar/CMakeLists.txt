# winta_sim_lidar: Embree scene built from the MuJoCo world, scan patterns (spinning, Livox
# Mid-70 rosette, Mid-360 approximation) and the ray-cast scan simulator with per-point time.
add_library(winta_sim_lidar STATIC
  geom_tessellation.cpp
  embree_scene.cpp
  lidar_options.cpp
  scan_pattern.cpp
  dynamic_scene.cpp
  lidar_simulator.cpp
  lidar_bench.cpp
)
winta_target_defaults(winta_sim_lidar)
target_link_libraries(winta_sim_lidar PUBLIC winta_core winta_sim_world Eigen3::Eigen embree mujoco::mujoco
                      PRIVATE OpenMP::OpenMP_CXX)

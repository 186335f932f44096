# winta_sim_world: procedural worlds, MuJoCo vehicles, routes, route-following controller and
# the IMU-frame ground truth of a drive.
add_library(winta_sim_world STATIC
  world_options.cpp
  world_layout.cpp
  world_mjcf.cpp
  vehicle.cpp
  calibration_error.cpp
  route.cpp
  route_check.cpp
  speed_profile.cpp
  controller.cpp
  sim_model.cpp
  drive.cpp
  dynamic_objects.cpp
  dynamic_crowd.cpp
)
winta_target_defaults(winta_sim_world)
target_link_libraries(winta_sim_world PUBLIC winta_core Eigen3::Eigen mujoco::mujoco)

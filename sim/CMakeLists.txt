# winta_sim: everything that produces synthetic truth and sensor data. Never linked by the
# estimator. Each subfolder is its own static library so the parts build and test on their own.
add_subdirectory(world)    # winta_sim_world: procedural worlds, vehicles, routes, MuJoCo drive, truth
add_subdirectory(imu)      # winta_sim_imu: IMU error models and increment generator
add_subdirectory(gnss)     # winta_sim_gnss: RTK solution-state chain, errors, sky occlusion
add_subdirectory(lidar)    # winta_sim_lidar: Embree scene, scan patterns, ray-cast scans
add_subdirectory(timing)   # winta_sim_timing: sensor clocks (stamp offsets, latency, jitter)

add_library(winta_sim INTERFACE)
target_link_libraries(winta_sim INTERFACE winta_sim_world winta_sim_imu winta_sim_gnss winta_sim_lidar winta_sim_timing)

winta_add_gtest(NAME test_sim_lidar LABEL unit
  SOURCES test_embree_scene.cpp test_scan_pattern.cpp test_lidar_simulator.cpp test_lidar_bench.cpp
    test_rotate3.cpp
  LIBS winta_sim_lidar winta_io)

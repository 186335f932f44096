winta_add_gtest(NAME test_sim_lidar LABEL unit
  SOURCES embree_scene_test.cpp scan_pattern_test.cpp lidar_simulator_test.cpp lidar_bench_test.cpp
    rotate3_test.cpp dynamic_scene_test.cpp
  LIBS winta_sim_lidar winta_io)

add_library(winta_lio_test_scene STATIC synthetic_scene.cpp)
winta_target_defaults(winta_lio_test_scene)
target_link_libraries(winta_lio_test_scene PUBLIC winta_core Eigen3::Eigen)

winta_add_gtest(NAME lio_unit_tests LABEL unit
  SOURCES lio_map_test.cpp lio_filter_test.cpp lio_odometry_test.cpp gravity_levelling_test.cpp
  LIBS winta_lio winta_lio_test_scene)

# On the simulator's streams (needs the sim parts).
if(TARGET winta_sim_world AND TARGET winta_sim_imu AND TARGET winta_sim_lidar)
  winta_add_gtest(NAME lio_sim_tests LABEL integration
    SOURCES lio_sim_test.cpp
    LIBS winta_lio winta_sim_world winta_sim_imu winta_sim_lidar)
endif()

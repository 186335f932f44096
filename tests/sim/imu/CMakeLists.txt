winta_add_gtest(NAME sim_imu_tests LABEL unit
  SOURCES imu_generator_test.cpp imu_options_test.cpp reference_strapdown_test.cpp vibration_test.cpp
  LIBS winta_sim_imu)
winta_add_gtest(NAME sim_imu_allan_tests LABEL statistical
  SOURCES allan_test.cpp
  LIBS winta_sim_imu)
# Strapdown consistency against the MuJoCo drive and the project's INS: only once both exist.
set(_winta_root ${CMAKE_CURRENT_SOURCE_DIR}/../../..)
if(EXISTS ${_winta_root}/estimator/ins/strapdown.h AND EXISTS ${_winta_root}/sim/world/drive.h
   AND TARGET winta_ins AND TARGET winta_sim_world)
  winta_add_gtest(NAME sim_imu_strapdown_consistency_tests LABEL integration
    SOURCES strapdown_consistency_test.cpp
    LIBS winta_sim_world winta_sim_imu winta_ins)
endif()

winta_add_gtest(NAME sim_gnss_tests LABEL unit
  SOURCES gnss_generator_test.cpp gnss_chain_test.cpp constellation_test.cpp gnss_error_correlation_test.cpp
          false_fix_test.cpp
  LIBS winta_sim_gnss)
# Sky occlusion against a real world (MuJoCo drive + Embree scene): only once both parts exist.
set(_winta_root ${CMAKE_CURRENT_SOURCE_DIR}/../../..)
if(EXISTS ${_winta_root}/sim/lidar/embree_scene.h AND EXISTS ${_winta_root}/sim/world/drive.h
   AND TARGET winta_sim_lidar AND TARGET winta_sim_world)
  winta_add_gtest(NAME sim_gnss_occlusion_tests LABEL integration
    SOURCES tunnel_occlusion_test.cpp
    LIBS winta_sim_world winta_sim_lidar winta_sim_gnss)
endif()

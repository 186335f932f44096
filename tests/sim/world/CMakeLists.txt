winta_add_gtest(NAME sim_world_model_test LABEL unit SOURCES world_model_test.cpp LIBS winta_sim_world)
winta_add_gtest(NAME sim_world_route_test LABEL unit SOURCES route_test.cpp LIBS winta_sim_world)
winta_add_gtest(NAME sim_world_drive_test LABEL integration SOURCES drive_test.cpp LIBS winta_sim_world)

# Speed of a 60 s drive (Google Benchmark; not a ctest test).
if(WINTA_BUILD_BENCHMARKS AND TARGET benchmark::benchmark)
  add_executable(sim_world_drive_bench drive_bench.cpp)
  winta_target_defaults(sim_world_drive_bench)
  target_link_libraries(sim_world_drive_bench PRIVATE winta_sim_world benchmark::benchmark)
  set_target_properties(sim_world_drive_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endif()
winta_add_gtest(NAME sim_world_calibration_error_test LABEL unit SOURCES calibration_error_test.cpp
  LIBS winta_sim_world winta_sim_gnss)
winta_add_gtest(NAME sim_world_dynamic_objects_test LABEL unit SOURCES dynamic_objects_test.cpp LIBS winta_sim_world)

winta_add_gtest(NAME sim_timing_tests LABEL unit
  SOURCES sensor_stamps_test.cpp
  LIBS winta_sim_timing)

winta_add_gtest(NAME strapdown_test LABEL unit SOURCES strapdown_test.cpp LIBS winta_ins)
winta_add_gtest(NAME ekf_test LABEL unit SOURCES ekf_test.cpp initialization_test.cpp LIBS winta_ins)
winta_add_gtest(NAME ekf_consistency_test LABEL statistical SOURCES ekf_consistency_test.cpp LIBS winta_ins)
winta_add_gtest(NAME gnss_error_state_test LABEL statistical SOURCES gnss_error_state_test.cpp LIBS winta_ins)

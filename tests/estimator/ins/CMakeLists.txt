winta_add_gtest(NAME strapdown_test LABEL unit SOURCES strapdown_test.cpp LIBS winta_ins)
winta_add_gtest(NAME ekf_test LABEL unit SOURCES ekf_test.cpp initialization_test.cpp LIBS winta_ins)
# every measurement Jacobian of the EKF (and the NHC's) against a numerical one
winta_add_gtest(NAME measurement_jacobian_test LABEL unit SOURCES measurement_jacobian_test.cpp LIBS winta_ins)
winta_add_gtest(NAME gyro_yaw_change_test LABEL unit SOURCES gyro_yaw_change_test.cpp LIBS winta_ins)
winta_add_gtest(NAME nhc_update_test LABEL unit SOURCES nhc_update_test.cpp LIBS winta_ins)
winta_add_gtest(NAME ekf_consistency_test LABEL statistical SOURCES ekf_consistency_test.cpp LIBS winta_ins)
winta_add_gtest(NAME gnss_error_state_test LABEL statistical SOURCES gnss_error_state_test.cpp LIBS winta_ins)
winta_add_gtest(NAME init_in_motion_test LABEL unit SOURCES static_detector_test.cpp motion_alignment_test.cpp LIBS winta_ins)

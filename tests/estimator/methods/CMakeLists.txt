winta_add_gtest(NAME methods_test LABEL integration SOURCES methods_test.cpp LIBS winta_methods)
winta_add_gtest(NAME lio_covariance_test LABEL unit SOURCES lio_covariance_test.cpp LIBS winta_methods)

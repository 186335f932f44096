# Tests mirror the source tree. winta_add_gtest(NAME ... LABEL unit|integration|statistical
# SOURCES ... LIBS ...) builds one GoogleTest executable and registers its cases with ctest.
include(GoogleTest)

function(winta_add_gtest)
  cmake_parse_arguments(T "" "NAME;LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  winta_target_defaults(${T_NAME})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} winta_test_support GTest::gtest GTest::gtest_main)
  set_target_properties(${T_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  set_property(GLOBAL APPEND PROPERTY WINTA_TEST_TARGETS_${T_LABEL} ${T_NAME})
  gtest_discover_tests(${T_NAME}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT}
    DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(estimator)
add_subdirectory(evaluation)
add_subdirectory(tools)
add_subdirectory(statistical)

# `cmake --build ... --target winta_unit_tests` builds only what the `unit` label runs (the unit
# GoogleTest executables and the winta binary the CLI unit tests drive). The ASan CI job uses it:
# instrumented builds of the integration/statistical executables and the benchmarks are never run
# there and cost several minutes of compile time on a 2-core machine.
get_property(_unit_targets GLOBAL PROPERTY WINTA_TEST_TARGETS_unit)
add_custom_target(winta_unit_tests DEPENDS winta ${_unit_targets})

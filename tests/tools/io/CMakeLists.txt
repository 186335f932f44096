# winta_io tests: format round trips, known-value parses, bad input (InputError with the right
# line), crash-safe output, and the real car log (skipped when ../shared/data/real is absent; a
# failure with CI=true, tests/support/real_data.h).
winta_add_gtest(NAME io_tests LABEL unit
  SOURCES atomic_file_test.cpp kfgins_test.cpp pcd_test.cpp pcd_directory_test.cpp rtklib_pos_test.cpp rtklibexplorer_log_test.cpp tum_test.cpp
  LIBS winta_io)

# libFuzzer targets (issue 9): configure with clang and -DWINTA_FUZZ=ON, or run
# tests/tools/io/fuzz/run_fuzzers.sh [seconds].
option(WINTA_FUZZ "Build the libFuzzer targets for the winta_io readers (clang only)" OFF)
if(WINTA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "WINTA_FUZZ=ON needs clang (CMAKE_CXX_COMPILER=clang++)")
  endif()
  # Instrument the library code itself (coverage feedback + ASan/UBSan), not just the harnesses.
  foreach(lib winta_core winta_io)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  endforeach()
  foreach(reader kfgins_imu kfgins_gnss kfgins_nav rtklib_pos tum pcd time_tag real_log_csv)
    add_executable(fuzz_${reader} fuzz/fuzz_${reader}.cpp)
    winta_target_defaults(fuzz_${reader})
    target_compile_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
    target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_${reader} PRIVATE winta_io)
    set_target_properties(fuzz_${reader} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  endforeach()
endif()

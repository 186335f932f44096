# CLI-level reliability tests (issue 9): scripts that drive the winta binary. They run with
# cwd = the source dir and get the binary as $<TARGET_FILE:winta>.
set(_cli ${CMAKE_CURRENT_SOURCE_DIR})

# >= 50 mutated scenario files + bad --set overrides: exit 2, file + JSON pointer, no --out dir.
add_test(NAME cli_bad_scenarios
  COMMAND /usr/bin/python3 ${_cli}/mutate_scenarios.py $<TARGET_FILE:winta> ${PROJECT_SOURCE_DIR}/scenarios
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_bad_scenarios PROPERTIES LABELS unit TIMEOUT 300)

# SIGKILL at random points + --resume, --rerun-failed on deterministic failures, --out refusal.
add_test(NAME cli_batch_resilience
  COMMAND /usr/bin/python3 ${_cli}/batch_resilience.py $<TARGET_FILE:winta> ${_cli}/data/short_mc.json --runs 6 --kills 4
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_batch_resilience PROPERTIES LABELS integration TIMEOUT 600)

# Per-epoch NEES (issue 16): recomputed from the sidecar; shards merged, kills + resumes, a resumed
# batch without a sidecar.
add_test(NAME cli_nees_epochs
  COMMAND /usr/bin/python3 ${_cli}/nees_epochs_batch.py $<TARGET_FILE:winta> ${_cli}/data/short_mc.json --runs 6 --kills 3
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_nees_epochs PROPERTIES LABELS integration TIMEOUT 300)

# Same seed -> same bytes: threads 1 vs 2, shards merged vs one batch, `winta run` twice.
add_test(NAME cli_determinism
  COMMAND /usr/bin/python3 ${_cli}/determinism.py $<TARGET_FILE:winta> ${_cli}/data/short_mc.json --runs 4
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_determinism PROPERTIES LABELS integration TIMEOUT 600)

# winta sweep (common random numbers == mc --set), report files, Slurm shards + merge == single (issue 7, H8).
add_test(NAME cli_sweep_report
  COMMAND /usr/bin/python3 ${_cli}/sweep_report_test.py $<TARGET_FILE:winta>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_sweep_report PROPERTIES LABELS integration TIMEOUT 600)
# mpirun -np 2 winta mc == one process (only with -DWINTA_MPI=ON).
if(WINTA_MPI)
  find_program(WINTA_MPIEXEC NAMES mpirun mpiexec REQUIRED)
  add_test(NAME cli_mpi_mc
    COMMAND /usr/bin/python3 ${_cli}/mpi_mc_test.py $<TARGET_FILE:winta> ${WINTA_MPIEXEC}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli_mpi_mc PROPERTIES LABELS integration TIMEOUT 600)
endif()

# Mutated KF-GINS logs (truncated, non-numeric, NaN, duplicated / non-monotonic time) through
# `winta replay`: exit 2 naming file:line, no --out dir. Exit 77 = skipped (no replay command).
add_test(NAME cli_replay_bad_logs
  COMMAND /usr/bin/python3 ${_cli}/replay_bad_logs.py $<TARGET_FILE:winta> ${_cli}/data/short_mc.json
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_replay_bad_logs PROPERTIES LABELS integration TIMEOUT 300 SKIP_RETURN_CODE 77)

# Hostile scenarios/stress/*.json: exit 0, no NaN, WinTA-GIL rejection counts (long ones shortened).
add_test(NAME cli_stress_scenarios
  COMMAND /usr/bin/python3 ${_cli}/stress_scenarios.py $<TARGET_FILE:winta> ${PROJECT_SOURCE_DIR}/scenarios/stress
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_stress_scenarios PROPERTIES LABELS integration TIMEOUT 900)

# Starts in motion whose LIO transient broke the fused filters (issue 23): guarded, no divergence;
# unguarded, the known failures.
add_test(NAME cli_moving_start_cases
  COMMAND /usr/bin/python3 ${_cli}/moving_start_cases.py $<TARGET_FILE:winta> ${PROJECT_SOURCE_DIR}/scenarios/paper/seq003.json
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_moving_start_cases PROPERTIES LABELS integration TIMEOUT 600)

# `winta export --batch-run I` is run I of the batch (its seed and its vary draws).
add_test(NAME cli_export_batch_run
  COMMAND /usr/bin/python3 ${_cli}/export_batch_run.py $<TARGET_FILE:winta> ${PROJECT_SOURCE_DIR}/scenarios/paper/street02.json
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_export_batch_run PROPERTIES LABELS integration TIMEOUT 300)

# Black-box mutational fuzzing of `winta validate` (fuzz/fuzz_cli.py): the real binary end to end,
# including the route-in-world check that fuzz_scenario_loader leaves out; a fixed seed and input
# count, so a finding reproduces. Exit codes other than 0/2, or exit 2 without a file name, fail.
add_test(NAME cli_fuzz_validate
  COMMAND /usr/bin/python3 ${_cli}/fuzz/fuzz_cli.py $<TARGET_FILE:winta> ${PROJECT_SOURCE_DIR}/scenarios
          --seed 1 --inputs 300 --seconds 240
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_fuzz_validate PROPERTIES LABELS integration TIMEOUT 300)

# libFuzzer target for the scenario loader (issue 9): clang + -DWINTA_FUZZ=ON (option defined in
# tests/tools/io), i.e. `cmake --preset fuzz`; run with `tools/fuzz.sh [seconds] scenario_loader`.
if(WINTA_FUZZ)
  # The loader's own sources (document, binder, bindings, cross-field checks) plus the sources of
  # the options structs' validate() lists, compiled into the target and instrumented (coverage
  # feedback + ASan/UBSan). Linking winta_app instead would need the whole project (LIO, filters,
  # LiDAR) built with clang for code the loader never runs. The route-in-world check is not
  # fuzzed (it builds the MuJoCo world), so only winta_sim_world is linked as a library.
  set(_loader_sources
    tools/app/scenario_document.cpp tools/app/scenario_reader.cpp tools/app/binder.cpp
    tools/app/scenario.cpp tools/app/scenario_bindings.cpp
    sim/imu/imu_options.cpp sim/imu/vibration_options.cpp sim/gnss/gnss_options.cpp sim/lidar/lidar_options.cpp sim/timing/timing_options.cpp
    estimator/ins/error_state_ekf.cpp estimator/ins/initialization.cpp estimator/ins/strapdown.cpp
    estimator/ins/static_detector.cpp estimator/ins/motion_alignment.cpp
    estimator/ins/covariance_utils.cpp estimator/ins/gyro_yaw_change.cpp estimator/lio/lio_options.cpp
    estimator/methods/estimator_options.cpp estimator/methods/method_id.cpp estimator/winta/winta_options.cpp
    evaluation/gnss_outages.cpp evaluation/metrics.cpp evaluation/divergence.cpp evaluation/error_series.cpp
    evaluation/trajectory_metrics.cpp evaluation/matched_poses.cpp evaluation/error_statistics.cpp
    evaluation/trajectory_alignment.cpp evaluation/absolute_pose_error.cpp evaluation/relative_pose_error.cpp
    evaluation/segment_drift.cpp)
  list(TRANSFORM _loader_sources PREPEND ${PROJECT_SOURCE_DIR}/)
  add_executable(fuzz_scenario_loader fuzz/fuzz_scenario_loader.cpp ${_loader_sources})
  winta_target_defaults(fuzz_scenario_loader)
  target_compile_definitions(fuzz_scenario_loader PRIVATE WINTA_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")
  target_compile_options(fuzz_scenario_loader PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(fuzz_scenario_loader PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_scenario_loader PRIVATE winta_sim_world winta_core nlohmann_json::nlohmann_json Eigen3::Eigen)
  set_target_properties(fuzz_scenario_loader PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endif()

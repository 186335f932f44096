winta_add_gtest(NAME app_scenario_tests LABEL unit
  SOURCES scenario_document_test.cpp scenario_test.cpp key_ranges_test.cpp
  LIBS winta_app)

# Replay of real logs (issue 6, H9). The real-log tests skip when ../shared/data/real is absent, and
# fail instead with CI=true (tests/support/real_data.h).
winta_add_gtest(NAME app_replay_tests LABEL integration
  SOURCES replay_test.cpp
  LIBS winta_app)
# CLI level: bad description keys -> exit 2; a replay of `winta export` output reproduces the run.
add_test(NAME cli_replay
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/replay_cli_test.py $<TARGET_FILE:winta>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_replay PROPERTIES LABELS integration TIMEOUT 300)
winta_add_gtest(NAME app_sweep_tests LABEL unit
  SOURCES sweep_test.cpp
  LIBS winta_app)
# Hostile worlds (issue 9): the tunnel degenerates the LIO, the slope lifts the truth.
winta_add_gtest(NAME app_stress_world_tests LABEL integration
  SOURCES stress_world_test.cpp
  LIBS winta_app)
# Calibration and clock errors inside a run (issue 18): the LiDAR yaw error's closed form on the LIO.
winta_add_gtest(NAME app_realism_tests LABEL integration
  SOURCES realism_test.cpp
  LIBS winta_app)
# run_batch's sidecar nees_epochs.jsonl through threads, kills, resumes and --rerun-failed (fake runs).
winta_add_gtest(NAME app_batch_tests LABEL unit
  SOURCES batch_test.cpp
  LIBS winta_app)

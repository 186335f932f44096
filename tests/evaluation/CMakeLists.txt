# evaluation tests: metrics vs hand-computed values, statistics vs textbook/scipy values,
# samplers and Sobol indices vs analytic results, run records and summaries.
winta_add_gtest(NAME winta_eval_metrics_test LABEL unit
  SOURCES metrics_test.cpp gnss_outages_test.cpp odometry_drift_test.cpp divergence_test.cpp
          fix_reference_metrics_test.cpp
  LIBS winta_evaluation)
# evo-style aligned and relative trajectory metrics against planted transforms and drifts with
# closed-form answers (APE under four alignments, RPE per distance/time delta, KITTI drift).
winta_add_gtest(NAME winta_eval_trajectory_test LABEL unit
  SOURCES matched_poses_test.cpp error_statistics_test.cpp trajectory_alignment_test.cpp
          absolute_pose_error_test.cpp relative_pose_error_test.cpp segment_drift_test.cpp
          trajectory_metrics_test.cpp
  LIBS winta_evaluation)
winta_add_gtest(NAME winta_eval_statistics_test LABEL unit
  SOURCES statistics_test.cpp wilcoxon_test.cpp chi_square_test.cpp nees_epochs_test.cpp samplers_test.cpp
  LIBS winta_evaluation)
winta_add_gtest(NAME winta_eval_batch_test LABEL unit
  SOURCES run_record_test.cpp summary_test.cpp sweep_test.cpp report_series_test.cpp nees_epochs_log_test.cpp
          nees_epochs_summary_test.cpp
  LIBS winta_evaluation)
winta_add_gtest(NAME winta_eval_report_test LABEL unit
  SOURCES report_test.cpp
  LIBS winta_evaluation)
# winta report read as a reader would: labels, paired identical-run counts, WinTA-GIL decisions
# against runs.jsonl, and report.html rendered by headless Chromium (skipped, exit 77, without it).
add_test(NAME eval_report_html
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report_html_test.py $<TARGET_FILE:winta>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(eval_report_html PROPERTIES LABELS integration TIMEOUT 600 SKIP_RETURN_CODE 77)
# The report's Python parts (verdicts, WinTA-GIL decisions from events, page writers, labels)
# against hand-made inputs.
add_test(NAME eval_report_python
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report_python_test.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(eval_report_python PROPERTIES LABELS unit TIMEOUT 120)

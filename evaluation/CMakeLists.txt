# winta_evaluation: metrics of estimated trajectories against truth, statistics (summaries,
# bootstrap, Wilcoxon, chi-square, LHS/Sobol samplers, Sobol indices), batch run records and
# summaries with paper-style tables. Depends only on the core types (never on sim/estimator).
add_library(winta_evaluation STATIC
  gnss_outages.cpp
  error_series.cpp
  metrics.cpp
  divergence.cpp
  heading_observations.cpp
  odometry_drift.cpp
  fix_reference_metrics.cpp
  matched_poses.cpp
  error_statistics.cpp
  trajectory_alignment.cpp
  absolute_pose_error.cpp
  relative_pose_error.cpp
  segment_drift.cpp
  trajectory_metrics.cpp
  run_evaluation.cpp
  statistics.cpp
  wilcoxon.cpp
  chi_square.cpp
  nees_epochs.cpp
  nees_epochs_log.cpp
  nees_epochs_summary.cpp
  samplers.cpp
  sobol_indices.cpp
  run_record.cpp
  summary.cpp
  summary_tables.cpp
  sweep.cpp
  sweep_design.cpp
  report_series.cpp
  method_labels.cpp
)
winta_target_defaults(winta_evaluation)
target_link_libraries(winta_evaluation PUBLIC winta_core Eigen3::Eigen nlohmann_json::nlohmann_json)
# method_labels.json is the one source of the methods' display names (report.py reads it too);
# it is embedded as a string constant, and a change to it reconfigures.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/method_labels.json WINTA_METHOD_LABELS_JSON)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/method_labels.json)
configure_file(method_labels_json.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/evaluation/method_labels_json.h @ONLY)
target_include_directories(winta_evaluation PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

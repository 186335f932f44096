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
  run_evaluation.cpp
  statistics.cpp
  wilcoxon.cpp
  chi_square.cpp
  samplers.cpp
  sobol_indices.cpp
  run_record.cpp
  summary.cpp
  summary_tables.cpp
  sweep.cpp
  sweep_design.cpp
  report_series.cpp
)
winta_target_defaults(winta_evaluation)
target_link_libraries(winta_evaluation PUBLIC winta_core Eigen3::Eigen nlohmann_json::nlohmann_json)

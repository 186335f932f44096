# winta_app: the application layer. Scenario files -> validated options -> one run's pipeline
# (sim -> sensor streams -> estimators -> evaluation) -> batches. The only target that sees
# sim, estimator and evaluation together.
add_library(winta_app STATIC
  scenario_document.cpp
  scenario_reader.cpp
  binder.cpp
  scenario.cpp
  scenario_bindings.cpp
  monte_carlo.cpp
  world_assets.cpp
  sensor_streams.cpp
  simulate_streams.cpp
  load_streams.cpp
  method_runs.cpp
  evaluate_methods.cpp
  run_pipeline.cpp
  run_outputs.cpp
  output_dir.cpp
  batch.cpp
  batch_summary.cpp
  batch_commands.cpp
  bench.cpp
  exit_codes.cpp
  export_run.cpp
  replay_description.cpp
  replay.cpp
  sweep.cpp
  mpi_session.cpp
)
winta_target_defaults(winta_app)
target_link_libraries(winta_app PUBLIC winta_core winta_sim winta_estimator winta_evaluation winta_io
  nlohmann_json::nlohmann_json Eigen3::Eigen OpenMP::OpenMP_CXX)
# -DWINTA_MPI=ON: `mpirun -np P winta mc ...` spreads runs over ranks (Debian: apt-get install libopenmpi-dev).
# Only mpi_session.cpp sees MPI; without the option it is a rank-0-of-1 stub.
option(WINTA_MPI "Build winta mc with MPI (OpenMPI) support" OFF)
if(WINTA_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  set_source_files_properties(mpi_session.cpp PROPERTIES COMPILE_DEFINITIONS WINTA_MPI=1)
  target_link_libraries(winta_app PRIVATE MPI::MPI_CXX)
endif()

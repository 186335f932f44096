// winta: simulation and Monte-Carlo evaluation testbed for WinTA-GIL heading refinement.
#include <iostream>

#include "app/exit_codes.h"
#include "cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"winta: GNSS/IMU/LiDAR simulation and Monte-Carlo testbed for WinTA-GIL heading refinement"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "winta 0.1.0");
  winta::cli::Action action;
  winta::cli::add_validate_command(app, action);
  winta::cli::add_run_command(app, action);
  winta::cli::add_mc_command(app, action);
  winta::cli::add_merge_command(app, action);
  winta::cli::add_export_command(app, action);
  winta::cli::add_bench_command(app, action);
  winta::cli::add_replay_command(app, action);
  winta::cli::add_sweep_command(app, action);
  winta::cli::add_report_command(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return winta::app::run_with_exit_codes(action, std::cerr);
}

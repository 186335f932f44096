// winta report DIR [--python PATH] [--max-series-runs N]: figures (PNG + SVG), DIR/report.md and
// the self-contained DIR/report.html for a `winta run`, `winta mc`, `winta merge` or `winta sweep`
// directory, made by
// evaluation/report/report.py with Debian's python3-matplotlib. The interpreter is
// /usr/bin/python3 by default because the python3 first on PATH may be another one without
// matplotlib.
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "cli/commands.h"

#ifndef WINTA_SOURCE_DIR
#define WINTA_SOURCE_DIR ""
#endif

namespace winta::cli {

namespace {
namespace fs = std::filesystem;

// Runs argv[0] with argv (no shell, so paths need no quoting); returns the exit status, or -1
// if it could not be started or was killed.
int run_process(const std::vector<std::string>& args, bool silence) {
  std::vector<char*> argv;
  for (const auto& s : args) argv.push_back(const_cast<char*>(s.c_str()));
  argv.push_back(nullptr);
  std::cout.flush();
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    if (silence) {
      // A failing probe should not print a Python traceback; the caller explains.
      if (std::freopen("/dev/null", "w", stderr) == nullptr) _exit(127);
    }
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// report.py: next to the binary first (an installed tree: <bin>/../share/winta/report/ or
// <bin>/report/), then the source tree the binary was built from.
std::string find_report_script() {
  std::vector<fs::path> candidates;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back(exe.parent_path() / "report" / "report.py");
    candidates.push_back(exe.parent_path().parent_path() / "share" / "winta" / "report" / "report.py");
  }
  if (std::string(WINTA_SOURCE_DIR).size() > 0)
    candidates.push_back(fs::path(WINTA_SOURCE_DIR) / "evaluation" / "report" / "report.py");
  for (const auto& c : candidates)
    if (fs::is_regular_file(c)) return c.string();
  std::string tried;
  for (const auto& c : candidates) tried += "\n  " + c.string();
  throw std::runtime_error("report: expected evaluation/report/report.py, found it in none of:" + tried);
}

}  // namespace

void add_report_command(CLI::App& app, Action& action) {
  struct Args {
    std::string dir;
    std::string python = "/usr/bin/python3";
    int max_series_runs = -1;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "report", "Figures (PNG + SVG), report.md and a self-contained report.html for a run, mc, merge or sweep directory");
  cmd->add_option("dir", a->dir, "Results directory")->required();
  cmd->add_option("--python", a->python, "Python interpreter with matplotlib (default /usr/bin/python3)");
  cmd->add_option("--max-series-runs", a->max_series_runs, "Runs whose time series are plotted (default: script's)");
  cmd->callback([&action, a] {
    action = [a] {
      if (!fs::is_directory(a->dir))
        throw std::invalid_argument("report: expected a results directory, found no directory " + a->dir);
      const bool has_input = fs::exists(a->dir + "/summary.json") || fs::exists(a->dir + "/runs.jsonl") ||
                             fs::exists(a->dir + "/sweep.json") || fs::exists(a->dir + "/metrics.json") ||
                             fs::is_directory(a->dir + "/series");
      if (!has_input)
        throw std::invalid_argument("report: expected summary.json, runs.jsonl, sweep.json, metrics.json or series/ in " +
                                    a->dir + ", found none of them");
      const std::string script = find_report_script();
      if (access(a->python.c_str(), X_OK) != 0)
        throw std::runtime_error("report: expected a Python interpreter at " + a->python +
                                 ", found none (install python3-matplotlib: apt-get install python3-matplotlib)");
      if (run_process({a->python, "-c", "import matplotlib"}, /*silence=*/true) != 0)
        throw std::runtime_error("report: " + a->python +
                                 " cannot import matplotlib (install it: apt-get install python3-matplotlib)");
      std::vector<std::string> args = {a->python, script, a->dir};
      if (a->max_series_runs >= 0) {
        args.push_back("--max-series-runs");
        args.push_back(std::to_string(a->max_series_runs));
      }
      const int rc = run_process(args, /*silence=*/false);
      if (rc != 0) throw std::runtime_error("report: " + script + " exited with status " + std::to_string(rc));
      std::cout << "report: " << a->dir << "/report.md, " << a->dir << "/report.html\n";
      return 0;
    };
  });
}

}  // namespace winta::cli

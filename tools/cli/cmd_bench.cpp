// winta bench sim|lidar|lio|mc [SCENARIO] [--json]: speed figures measured in one process, as
// ratios against a reference measured in the same run where the issue asks for one (shared,
// noisy machines make absolute timings in tests meaningless).
#include <iostream>

#include "app/bench.h"
#include "app/scenario.h"
#include "cli/commands.h"

namespace winta::cli {
using nlohmann::json;

namespace {
void print_human(const json& j, const std::string& indent = "") {
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it->is_object()) {
      std::cout << indent << it.key() << ":\n";
      print_human(*it, indent + "  ");
    } else {
      std::cout << indent << it.key() << ": " << it->dump() << "\n";
    }
  }
}
}  // namespace

void add_bench_command(CLI::App& app, Action& action) {
  struct Args {
    std::string what, scenario = "scenarios/default.json";
    std::vector<std::string> sets;
    bool json_out = false;
    int runs = 4;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("bench", "Speed benchmarks: sim, lidar, lio, mc (figures and ratios from one process)");
  cmd->add_option("what", a->what, "sim | lidar | lio | mc")->required()->check(CLI::IsMember({"sim", "lidar", "lio", "mc"}));
  cmd->add_option("scenario", a->scenario, "Scenario (default scenarios/default.json)");
  cmd->add_option("--set", a->sets, "Override a scenario value: path.to.key=value (repeatable)");
  cmd->add_option("--runs", a->runs, "mc: runs per thread-count arm (default 4)")->check(CLI::Range(2, 1000));
  cmd->add_flag("--json", a->json_out, "Print one JSON object");
  cmd->callback([&action, a] {
    action = [a] {
      const app::Scenario s = app::load_scenario(a->scenario, parse_sets(a->sets));
      const json out = app::run_bench(a->what, s, a->runs);
      if (a->json_out) std::cout << out.dump() << "\n";
      else print_human(out);
      return 0;
    };
  });
}

}  // namespace winta::cli

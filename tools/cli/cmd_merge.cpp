// winta merge --out DIR SHARD_DIR...: combine the runs of shards (or of several machines) into
// one runs.jsonl and the same summary a single-machine batch gives.
#include <iostream>

#include "app/batch_commands.h"
#include "cli/commands.h"

namespace winta::cli {

void add_merge_command(CLI::App& app, Action& action) {
  struct Args {
    std::vector<std::string> inputs;
    std::string out;
    bool force = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("merge", "Merge sharded batch directories into one runs.jsonl and summary");
  cmd->add_option("inputs", a->inputs, "Shard output directories (each with runs.jsonl and batch.json)")->required();
  cmd->add_option("--out", a->out, "Merged output directory")->required();
  cmd->add_flag("--force", a->force, "Overwrite results in an existing output directory");
  cmd->callback([&action, a] {
    action = [a] { return app::merge_batches({a->inputs, a->out, a->force}, std::cout); };
  });
}

}  // namespace winta::cli

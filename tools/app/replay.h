#pragma once
// `winta replay`: the estimators on real (or exported) sensor files named by a replay
// description (app/replay_description.h): load_streams -> run_methods -> evaluate against the
// held-back fixes (app/load_streams.h, app/method_runs.h, app/evaluate_methods.h; the metrics
// are listed in evaluation/fix_reference_metrics.h). No truth is needed. Methods that need a LIO
// are reported with applicable = 0 when no odometry source is given.
#include <ostream>
#include <string>
#include <vector>

#include "app/load_streams.h"
#include "app/method_runs.h"
#include "app/replay_description.h"

namespace winta::app {

struct ReplayResult {
  LoadedStreams input;             // streams (gnss = what the estimators saw) and the held-back reference
  std::vector<MethodRun> methods;
};

ReplayResult execute_replay(const ReplayDescription& d);
// Same with already loaded streams (the CLI loads before it creates the output directory).
ReplayResult execute_replay(const ReplayDescription& d, LoadedStreams input);

void write_replay_outputs(const std::string& dir, const ReplayDescription& d, const ReplayResult& r);
void print_replay_table(std::ostream& os, const ReplayResult& r);

}  // namespace winta::app

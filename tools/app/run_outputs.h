#pragma once
// Files of one run: <method>.tum (TUM + ov_eval covariance columns), truth.tum, metrics.json
// (methods.<name>.<metric>), events.jsonl, gnss.jsonl (the receiver stream, for plots) and
// scenario.resolved.json. Every file is written atomically (temp + rename).
#include <ostream>
#include <string>

#include "app/run_pipeline.h"
#include "app/scenario.h"

namespace winta::app {

void write_run_outputs(const std::string& dir, const Scenario& scenario, const RunResult& run);

// Every method's events (WinTA-GIL's windows, refusals and injections, filter updates), one JSON
// object per line: {"t_s", "method", "kind", "values": {..}, "note"}; the text of events.jsonl.
std::string events_jsonl(const RunResult& run);

// The resolved scenario, written once per output directory.
void write_resolved_scenario(const std::string& dir, const Scenario& scenario);

// Human-readable table of the main metrics per method.
void print_run_table(std::ostream& os, const RunResult& run);

// Truth decimated to `rate_hz` as a Trajectory (for TUM export).
Trajectory truth_as_trajectory(const TruthTrajectory& truth, double rate_hz);
// The LIO trajectory in its own level frame l (written as lio.tum; positions/attitude are l, not n).
Trajectory lio_as_trajectory(const std::vector<OdometrySample>& lio);

}  // namespace winta::app

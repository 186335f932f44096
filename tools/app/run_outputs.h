#pragma once
// Files of one run, simulated or replayed: <method>.tum (TUM + ov_eval covariance columns),
// metrics.json (the source's run facts + methods.<name>.<metric>), events.jsonl, gnss.jsonl (the
// receiver stream, for plots), the resolved options, and per source: truth.tum (truth
// reference), lio.tum (the LIO in its level frame l) and lio.csv (simulated LIO health). Every
// file is written atomically (temp + rename).
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/method_runs.h"
#include "app/reference.h"
#include "app/sensor_streams.h"
#include "core/trajectory.h"
#include "core/truth.h"

namespace winta::app {

struct RunOutputs {
  const SensorStreams& streams;
  const Reference& reference;
  const std::vector<MethodRun>& methods;
  nlohmann::json header;      // metrics.json members besides "methods" (what the source knows of the run)
  std::string resolved_file;  // "scenario.resolved.json" | "replay.resolved.json"
  nlohmann::json resolved;    // the effective options
};

void write_outputs(const std::string& dir, const RunOutputs& out);

// metrics.json's methods.<name>: the truth or the held-back-fix metrics, "failed" 0/1 and the
// reason; a method that was not applicable gets {"applicable": 0, "note"}.
nlohmann::json methods_json(const Reference& reference, const std::vector<MethodRun>& methods);

// Every method's events (WinTA-GIL's windows, refusals and injections, filter updates), one JSON
// object per line: {"t_s", "method", "kind", "values": {..}, "note"}; the text of events.jsonl.
std::string events_jsonl(const std::vector<MethodRun>& methods);

// One JSON object per epoch; with scheduled outage windows, each epoch says whether it was withheld.
std::string gnss_jsonl(const std::vector<GnssSample>& epochs, const std::vector<TimeWindow>* withheld_windows);

// Truth decimated to `rate_hz` as a Trajectory (for TUM export).
Trajectory truth_as_trajectory(const TruthTrajectory& truth, double rate_hz);
// The LIO trajectory in its own level frame l (written as lio.tum; positions/attitude are l, not n).
Trajectory lio_as_trajectory(const std::vector<OdometrySample>& lio);

// JSON number, or null for NaN and infinities.
nlohmann::json number_or_null(double v);

}  // namespace winta::app

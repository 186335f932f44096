#pragma once
// One finished run -> its runs.jsonl record. The one definition of when a run counts as failed:
// `winta mc` and `winta sweep` (app::to_run_record) write exactly what this returns.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "evaluation/metrics.h"
#include "evaluation/run_record.h"

namespace winta::eval {

// One method's result as the run produced it: its metrics, with `failed` set when the method
// diverged, produced NaN or threw.
struct NamedMethodMetrics {
  std::string method;
  MethodMetrics metrics;
};

// methods[<method>] = its values with "failed" = 0/1 taken from MethodMetrics::failed (a method
// that threw has no failure in its values). Status "failed" when the run as a whole failed
// (run_failure set: reason = *run_failure, the methods it did produce are kept) or when any method
// failed (reason "methods failed: <method>: <reason>; ..."): a diverged method makes the run a
// failure, and the metrics of every method stay in the record. Otherwise "ok" with an empty reason.
// Throws std::runtime_error on an empty or duplicate method name.
RunRecord run_record(std::uint64_t run, std::uint64_t seed, const std::vector<NamedMethodMetrics>& methods,
                     const std::optional<std::string>& run_failure = std::nullopt);

// A run that produced no methods at all (e.g. its scenario could not be drawn): status "failed",
// the reason, no methods. summarize_batch counts it in runs.failed only.
RunRecord failed_run(std::uint64_t run, std::uint64_t seed, const std::string& reason);

}  // namespace winta::eval

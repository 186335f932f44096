#include "evaluation/run_evaluation.h"

#include <stdexcept>

namespace winta::eval {

RunRecord run_record(std::uint64_t run, std::uint64_t seed, const std::vector<NamedMethodMetrics>& methods,
                     const std::optional<std::string>& run_failure) {
  RunRecord r;
  r.run = run;
  r.seed = seed;
  std::string failed_methods;
  for (const NamedMethodMetrics& m : methods) {
    if (m.method.empty()) throw std::runtime_error("run_record: a method has no name");
    if (r.methods.count(m.method)) throw std::runtime_error("run_record: duplicate method " + m.method);
    auto values = m.metrics.values;
    values["failed"] = m.metrics.failed ? 1.0 : 0.0;
    r.methods[m.method] = std::move(values);
    if (m.metrics.failed) failed_methods += (failed_methods.empty() ? "" : "; ") + m.method + ": " + m.metrics.failure_reason;
  }
  if (run_failure) {
    r.status = "failed";
    r.reason = *run_failure;
  } else if (!failed_methods.empty()) {
    r.status = "failed";
    r.reason = "methods failed: " + failed_methods;
  } else {
    r.status = "ok";
  }
  return r;
}

RunRecord failed_run(std::uint64_t run, std::uint64_t seed, const std::string& reason) {
  RunRecord r;
  r.run = run;
  r.seed = seed;
  r.status = "failed";
  r.reason = reason;
  return r;
}

}  // namespace winta::eval

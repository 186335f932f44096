#pragma once
// Every selected method on one set of sensor streams, and what each produced and scored.
#include <string>
#include <vector>

#include "app/sensor_streams.h"
#include "estimator/methods/estimator_options.h"
#include "estimator/methods/estimator_input.h"
#include "estimator/methods/method_id.h"
#include "estimator/methods/run_method.h"
#include "evaluation/fix_reference_metrics.h"
#include "evaluation/metrics.h"

namespace winta::app {

struct MethodRun {
  est::MethodId id = est::MethodId::GnssOnly;
  std::string name;            // est::to_string(id): the key of every result file
  bool applicable = true;      // false: the streams lack what the method needs (note says what)
  std::string note;
  est::MethodResult result;
  eval::MethodMetrics metrics;            // against truth (ReferenceKind::Truth)
  eval::FixReferenceMetrics fix_metrics;  // against held-back fixes (ReferenceKind::HeldBackFixes)
};

// The requested methods in MethodId table order; empty = all of them. Unknown names are left
// out (the option parsers reject them first).
std::vector<est::MethodId> selected_methods(const std::vector<std::string>& requested);

// True for the methods that need a LiDAR odometry.
bool needs_odometry(est::MethodId id);

// Runs each method; a method that throws becomes a failed result, and one whose input the
// streams cannot give (no odometry source) is not applicable.
std::vector<MethodRun> run_methods(const SensorStreams& streams, const std::vector<est::MethodId>& methods,
                                   const est::EstimatorOptions& options);

}  // namespace winta::app

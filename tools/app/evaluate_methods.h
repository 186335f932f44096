#pragma once
// Scores every method run against the run's reference: truth (evaluation/metrics.h, plus
// WinTA-GIL's decisions and the odometry's health) or held-back fixes
// (evaluation/fix_reference_metrics.h).
#include <vector>

#include "app/method_runs.h"
#include "app/reference.h"
#include "app/sensor_streams.h"
#include "evaluation/evaluation_context.h"
#include "evaluation/fix_reference_metrics.h"

namespace winta::app {

struct EvaluationSettings {
  eval::EvaluationOptions truth;      // ReferenceKind::Truth (scenario evaluation.*)
  eval::FixReferenceOptions fixes;    // ReferenceKind::HeldBackFixes (replay evaluation.*)
};

// What the truth metrics need besides the trajectories.
eval::EvaluationContext evaluation_context(const Reference& ref, const eval::EvaluationOptions& opts);

// Fills MethodRun::metrics (Truth) or MethodRun::fix_metrics (HeldBackFixes) of every
// applicable method.
void evaluate(const Reference& ref, const SensorStreams& streams, const EvaluationSettings& settings,
              std::vector<MethodRun>& methods);

}  // namespace winta::app

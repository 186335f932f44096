#pragma once
// Drift of a local odometry (LIO) against the truth, the way odometry papers report it: the
// odometry's frame l is tied to n once, at its first output, by the truth pose there (yaw and
// position only: l is level by construction, so a levelling error stays in the figures), and
// never re-aligned afterwards.
#include <vector>

#include "core/odometry_sample.h"
#include "core/truth.h"

namespace winta::eval {

struct OdometryDriftOptions {
  double segment_length_m = 100.0;  // [m] KITTI-style relative drift over path segments of this length; default 100
  double segment_step_m = 10.0;     // [m] start a segment every this much path; default 10
};

struct OdometryDrift {
  int samples = 0;
  int degenerate_samples = 0;              // outputs flagged degenerate by the odometry
  double distance_m = 0.0;                 // truth path length between first and last output
  double final_position_error_m = 0.0;     // |p_est - p_true| at the last output
  double max_position_error_m = 0.0;
  double final_position_error_pct = 0.0;   // final error / distance * 100
  double final_yaw_error_deg = 0.0;        // wrapped, signed (estimate - truth)
  double max_abs_yaw_error_deg = 0.0;
  double segment_translation_drift_pct = 0.0;  // mean over segments of |error growth| / segment length * 100
  double segment_yaw_drift_deg_per_100m = 0.0;  // mean |yaw error growth| per 100 m over the segments
  int segments = 0;
  bool finite = true;                      // every output pose was finite
};

// `odometry` in time order; samples outside the truth span are ignored.
OdometryDrift odometry_drift(const TruthTrajectory& truth, const std::vector<OdometrySample>& odometry,
                             const OdometryDriftOptions& options = {});

}  // namespace winta::eval

#pragma once
// KITTI odometry benchmark drift (devkit evaluate_odometry.cpp, calcSequenceErrors) of any
// trajectory with attitude: from every first pose (one per step_s, the devkit's step_size of 10
// frames = 1 s at 10 Hz) and every segment length L, the last pose is the first whose *true* path
// from the first exceeds L; the segment's error is the pose error of the two relative motions
// (relative_pose_error.h, pose_pair_error; the devkit's inv(dP) dQ has the same norms), divided
// by L. The results are the means over all segments of all lengths:
//   translation_pct       = 100 * mean(|t(E)| / L)              [%]
//   rotation_deg_per_100m = 100 * mean(angle(R(E)) / L) * 180/pi [deg/100 m]
// The devkit's lengths are 100..800 m for drives of kilometres; the default here is scaled to
// runs of 60-300 s at 1-2 m/s (80-500 m): 10, 20, 50 and 100 m, each used where the run is long
// enough. Unlike odometry_drift.h (the LIO in its own frame, tied to n once, yaw only), this
// takes the full 6-DoF relative poses of a trajectory already in n.
#include <vector>

#include "evaluation/matched_poses.h"

namespace winta::eval {

struct SegmentDriftOptions {
  std::vector<double> lengths_m = {10.0, 20.0, 50.0, 100.0};  // [m] segment lengths (> 0)
  double step_s = 1.0;  // [s] a segment starts at the first pose of every step_s (default 1)
};

struct SegmentDrift {
  double translation_pct = 0.0;        // NaN when there is no segment
  double rotation_deg_per_100m = 0.0;  // NaN when there is no segment
  int segments = 0;                    // segments of all lengths together
};

// Needs attitudes: NaN (0 segments) when a pose has none.
SegmentDrift segment_drift(const std::vector<MatchedPose>& poses, const SegmentDriftOptions& options = {});

}  // namespace winta::eval

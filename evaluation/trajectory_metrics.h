#pragma once
// The evo-style (aligned and relative) trajectory metrics of one method, registered beside the
// unaligned ones of metrics.h under these keys (README.md, "Aligned and relative metrics"):
//   ape_<a>_rmse_m, ape_<a>_mean_m, ape_<a>_median_m, ape_<a>_max_m   a = none | se3 | sim3 | 4dof
//     absolute_pose_error.h after the alignment of trajectory_alignment.h; every method
//   ape_sim3_scale      the Sim(3) scale correction applied to the estimate (1 = no scale error)
//   rpe_<d>_trans_rmse_m, rpe_<d>_trans_mean_m, rpe_<d>_rot_rmse_deg, rpe_<d>_rot_mean_deg
//     relative_pose_error.h for each delta d (default 10m and 1s); attitude methods only
//   kitti_drift_pct, kitti_rot_deg_per_100m   segment_drift.h; attitude methods only
// The heading metrics of metrics.h stay unaligned on purpose: an alignment would remove the very
// heading error WinTA-GIL corrects.
#include <map>
#include <string>
#include <vector>

#include "evaluation/matched_poses.h"
#include "evaluation/relative_pose_error.h"
#include "evaluation/segment_drift.h"

namespace winta::eval {

struct TrajectoryMetricsOptions {
  // RPE deltas; default 10 m of path and 1 s (evo `--delta 10 --delta_unit m`; 10 frames at 10 Hz)
  std::vector<RpeDelta> rpe_deltas = {{10.0, DeltaUnit::Meters}, {1.0, DeltaUnit::Seconds}};
  SegmentDriftOptions segments;  // KITTI segment lengths and start step

  // Names every bad field; empty when valid.
  std::vector<std::string> validate() const;
};

// "rpe_10m_", "rpe_1s_", "rpe_0p5s_": the key prefix of one delta (value with '.' -> 'p').
std::string rpe_key_prefix(const RpeDelta& delta);

// Adds the keys above to `values`, from the estimate's poses matched to the truth; the RPE and
// KITTI keys only when the method has attitude (NaN when it has but no pair / segment fits).
void add_trajectory_metrics(const std::vector<MatchedPose>& poses, bool has_attitude,
                            const TrajectoryMetricsOptions& options, std::map<std::string, double>& values);

}  // namespace winta::eval

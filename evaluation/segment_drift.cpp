#include "evaluation/segment_drift.h"

#include <cmath>
#include <limits>

#include "core/rotation.h"
#include "evaluation/relative_pose_error.h"

namespace winta::eval {
namespace {

// devkit trajectoryDistances: true path length from the first pose to each pose.
std::vector<double> true_path_m(const std::vector<MatchedPose>& poses) {
  std::vector<double> s(poses.size(), 0.0);
  for (std::size_t i = 1; i < poses.size(); ++i)
    s[i] = s[i - 1] + (poses[i].p_true_n_m - poses[i - 1].p_true_n_m).norm();
  return s;
}

// devkit lastFrameFromSegmentLength: the first pose whose path exceeds (strictly) the first's
// by len_m; poses.size() when the run ends before.
std::size_t last_of_segment(const std::vector<double>& path_m, std::size_t first, double len_m) {
  for (std::size_t i = first; i < path_m.size(); ++i)
    if (path_m[i] > path_m[first] + len_m) return i;
  return path_m.size();
}

}  // namespace

SegmentDrift segment_drift(const std::vector<MatchedPose>& poses, const SegmentDriftOptions& options) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  SegmentDrift d;
  d.translation_pct = d.rotation_deg_per_100m = kNaN;
  if (!all_have_attitude(poses)) return d;
  const std::vector<double> path_m = true_path_m(poses);
  double sum_t_per_m = 0.0, sum_r_rad_per_m = 0.0;
  for (const std::size_t first : indices_every(poses, options.step_s)) {
    for (const double len_m : options.lengths_m) {
      if (!(len_m > 0.0)) continue;
      const std::size_t last = last_of_segment(path_m, first, len_m);
      if (last >= poses.size()) continue;
      const PairError e = pose_pair_error(poses[first], poses[last]);
      sum_t_per_m += e.translation_m / len_m;
      sum_r_rad_per_m += e.rotation_rad / len_m;
      ++d.segments;
    }
  }
  if (d.segments == 0) return d;
  d.translation_pct = 100.0 * sum_t_per_m / d.segments;
  d.rotation_deg_per_100m = 100.0 * kRadToDeg * sum_r_rad_per_m / d.segments;
  return d;
}

}  // namespace winta::eval

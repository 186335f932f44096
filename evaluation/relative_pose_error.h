#pragma once
// Relative pose error as evo_rpe defines it (TUM RGB-D benchmark, Sturm et al. 2012, eq. 2):
//   E_i = (Q_i^-1 Q_j)^-1 (P_i^-1 P_j),   Q = truth, P = estimate, (i, j) a pair Delta apart;
// translation error |t(E_i)| [m] (`-r trans_part`), rotation error angle(R(E_i)) [deg]
// (`-r angle_deg`). Invariant under any rigid alignment of the estimate, so none is applied
// (evo's default without --align).
//
// Pairs, evo's consecutive mode (all_pairs off, the default):
//   Meters  evo.core.filters.filter_pairs_by_path on the *estimate's* positions (evo's default,
//           pairs_from_reference off): walk the path, take a pose each time the path since the
//           last taken pose reaches Delta (the first one Delta from the start), pair neighbours.
//   Seconds evo has no time delta (frames, m, deg, rad only); the pairs here are neighbours of
//           indices_every(Delta) (matched_poses.h): at a uniform output rate f this is evo's
//           `--delta Delta*f --delta_unit f` (filter_pairs_by_index), and it stays a time delta
//           where the rate is not uniform.
#include <cstddef>
#include <utility>
#include <vector>

#include "evaluation/error_statistics.h"
#include "evaluation/matched_poses.h"

namespace winta::eval {

enum class DeltaUnit { Meters, Seconds };

struct RpeDelta {
  double value = 10.0;  // [m] or [s], > 0
  DeltaUnit unit = DeltaUnit::Meters;
};

using PosePairIndices = std::pair<std::size_t, std::size_t>;  // (i, j), i < j

std::vector<PosePairIndices> rpe_pairs(const std::vector<MatchedPose>& poses, const RpeDelta& delta);

// The relative error of one pair: |t(E)| [m] and angle(R(E)) [rad], E as above.
struct PairError {
  double translation_m = 0.0;
  double rotation_rad = 0.0;
};
PairError pose_pair_error(const MatchedPose& i, const MatchedPose& j);

struct RelativePoseError {
  ErrorStatistics translation_m;
  ErrorStatistics rotation_deg;
};

// Needs attitudes: all NaN (n = 0) when a pose has none or no pair is Delta apart.
RelativePoseError relative_pose_error(const std::vector<MatchedPose>& poses, const RpeDelta& delta);

}  // namespace winta::eval

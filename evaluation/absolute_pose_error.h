#pragma once
// Absolute pose error, translation part, as evo_ape computes it (`-r trans_part`, the default):
// after the alignment (trajectory_alignment.h) the error of pose i is |p_aligned_i - p_true_i|,
// evo's |t(E_i)| with E_i = P_true_i^-1 P_aligned_i (the rotation of the reference does not
// change the norm). Statistics over all matched poses (error_statistics.h).
#include <vector>

#include "evaluation/error_statistics.h"
#include "evaluation/matched_poses.h"
#include "evaluation/trajectory_alignment.h"

namespace winta::eval {

struct AbsolutePoseError {
  ErrorStatistics translation_m;  // NaN (n = 0) when the alignment is not determined
  AlignmentTransform alignment;   // the transform applied to the estimate
};

AbsolutePoseError absolute_pose_error(const std::vector<MatchedPose>& poses, Alignment alignment);

}  // namespace winta::eval

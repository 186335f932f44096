#include "evaluation/absolute_pose_error.h"

namespace winta::eval {

AbsolutePoseError absolute_pose_error(const std::vector<MatchedPose>& poses, Alignment alignment) {
  AbsolutePoseError ape;
  const Eigen::Matrix3Xd p_est_e_m = estimated_positions(poses);
  const Eigen::Matrix3Xd p_true_n_m = true_positions(poses);
  ape.alignment = align_trajectory(p_est_e_m, p_true_n_m, alignment);
  if (!ape.alignment.valid) {
    ape.translation_m = error_statistics({});
    return ape;
  }
  const Eigen::Matrix3Xd e_n_m = apply_alignment(ape.alignment, p_est_e_m) - p_true_n_m;
  std::vector<double> err_m(static_cast<std::size_t>(e_n_m.cols()));
  for (Eigen::Index i = 0; i < e_n_m.cols(); ++i) err_m[static_cast<std::size_t>(i)] = e_n_m.col(i).norm();
  ape.translation_m = error_statistics(std::move(err_m));
  return ape;
}

}  // namespace winta::eval

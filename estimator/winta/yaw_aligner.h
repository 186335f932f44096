#pragma once
// Windowed heading alignment (paper Section III-D, Eq. 8-11): find the yaw psi of the LIO frame
// l in n and the translation t minimising
//   J(psi, t) = sum_k w_k || p_G,k - t - R_l^n(psi) a_k ||^2,   a_k = p_L,k + R_b^l l^b   (Eq. 8)
// R_l^n(psi) is a rotation about the down axis (l is gravity-aligned like n).
#include <Eigen/Core>
#include <string>
#include <vector>

namespace winta::est {

struct AlignPoint {
  Eigen::Vector3d p_n_m = Eigen::Vector3d::Zero();  // p_G,k: GNSS antenna position in n [m]
  Eigen::Vector3d p_l_m = Eigen::Vector3d::Zero();  // a_k: LIO antenna position in l [m]
  double weight = 1.0;                              // w_k (Eq. 9), > 0
  double sigma_m = 0.0;  // per-axis horizontal 1-sigma of the pair (GNSS and LIO); only for yaw_sigma_pred_rad
};

struct AlignmentResult {
  bool ok = false;
  std::string message;        // why not ok, or the solver's brief report
  double yaw_rad = 0.0;       // psi, wrapped to (-pi, pi]
  Eigen::Vector3d t_n_m = Eigen::Vector3d::Zero();
  double residual_rms_m = 0.0;    // Delta P: unweighted RMS of the 3-D residual norms [m]
  double residual_rms_h_m = 0.0;  // same, horizontal part only [m]
  int iterations = 0;         // Ceres iterations (0 for the closed form)
  int pairs = 0;
  double cost = 0.0;          // J(psi, t) of Eq. (8) at the solution [m^2]
  double yaw_sigma_pred_rad = 0.0;  // weighted-LS yaw 1-sigma from the geometry and sigma_m (sandwich form)
};

// Exact minimiser of Eq. (8): weighted centroids, psi = atan2(sum w (a' x g')_z, sum w a'.g')
// over the centred horizontal coordinates, t = g_bar - R(psi) a_bar (vertical: weighted mean
// difference). Needs >= 2 points with a horizontal spread.
AlignmentResult align_closed_form(const std::vector<AlignPoint>& points);

// Ceres refinement of Eq. (8) from (yaw0, t0): one 4-D parameter block, auto-diff, dense normal
// Cholesky, silent. The reduced cost in psi is periodic, so a far start can stall.
AlignmentResult align_ceres(const std::vector<AlignPoint>& points, double yaw0_rad, const Eigen::Vector3d& t0_n_m,
                            int max_iterations);

// Closed form, then Ceres from it (max_iterations = 0: closed form only).
AlignmentResult align_window(const std::vector<AlignPoint>& points, int max_iterations);

// Residual statistics and the predicted yaw sigma of (yaw, t) on the points; fills the
// residual_rms_*, cost, pairs and yaw_sigma_pred_rad fields of r.
void fill_alignment_statistics(const std::vector<AlignPoint>& points, AlignmentResult& r);

// Cramer-Rao lower bound of the yaw 1-sigma for the window's geometry: with independent,
// isotropic horizontal errors sigma_k per pair, the Fisher information of psi after the
// translation is marginalised is I = sum_k |a_k,h - a_bar_h|^2 / sigma_k^2, a_bar the
// 1/sigma^2-weighted centroid (estimator/docs/math.md, "Cramer-Rao bound of a window").
// +inf when the points have no spread or a sigma is not positive.
double yaw_crb_sigma_rad(const std::vector<AlignPoint>& points);

}  // namespace winta::est

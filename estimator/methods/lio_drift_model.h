#pragma once
// Absolute covariance of a dead-reckoned LIO trajectory (lio_only). The LIO's own covariance
// (OdometrySample::cov_pose) is local: a scan-to-map odometry treats its map as truth, so its P
// stays ~cm^2 while the pose drifts with the distance travelled. lio_only places the whole
// trajectory in n once and never corrects it, so its covariance must carry that drift.
//
// Model: random walk in the distance s travelled (math.md, "lio_only drift model"):
//   yaw:          d(sigma_psi^2)/ds = q_psi                                  [rad^2/m]
//   translation:  dSigma_t/ds       = q_h (I - e_D e_D^T) + q_v e_D e_D^T     [m^2/m per axis]
//   the position error the yaw walk drags along (a yaw error dpsi made at s(u) rotates the rest
//   of the path about p(u)):
//     Sigma_psi,p(s) = q_psi * Int_0^s [e_D x (p(s) - p(u))] [e_D x (p(s) - p(u))]^T du
//                    = q_psi K (p p^T W0 - p W1^T - W1 p^T + W2) K^T,  K = [e_D x],
//   with W0 = Int du, W1 = Int p(u) du, W2 = Int p(u) p(u)^T du accumulated exactly over the
//   straight pieces between outputs. Distance covered by a scan flagged degenerate counts
//   `degenerate_factor` times (du = kappa |dp|): there the scans do not hold the pose.
//   A degenerate LIO also distorts the displacement it covers in degenerate scans: a linear map B
//   on it, a random constant per run (the Mid-70 analogs drift like s, not like sqrt(s); math.md
//   "lio_only drift model"). With D = the sum of the degenerate pieces' horizontal displacements
//   and B's entries iid N(0, sigma_b^2) (scale along and skew across the unconstrained axis alike:
//   which one a world leaves free is not known here), e_h = B D and
//     Sigma_scale = sigma_b^2 |D|^2 (I - e_D e_D^T).
#include <Eigen/Core>

namespace winta::est {

struct LioDriftModel {
  double yaw_rad2_per_m = 0.0;     // q_psi [rad^2/m]
  double pos_h_m2_per_m = 0.0;     // q_h, per horizontal axis [m^2/m]
  double pos_v_m2_per_m = 0.0;     // q_v, vertical [m^2/m]
  double degenerate_factor = 1.0;  // kappa [-]
  double degenerate_scale_sigma = 0.0;  // sigma_b: 1-sigma distortion of the degenerate displacement [-]
};

class LioDriftAccumulator {
 public:
  explicit LioDriftAccumulator(const LioDriftModel& model) : m_(model) {}

  // The next output position in n (NED; any Cartesian frame with e_D = (0, 0, 1)); the piece from
  // the previous position is weighted by this output's degenerate flag. The first call only sets
  // the start.
  void add(const Eigen::Vector3d& p_n_m, bool degenerate);

  double effective_distance_m() const { return W0_; }  // W0 = Int du
  double yaw_variance_rad2() const { return m_.yaw_rad2_per_m * W0_; }
  Eigen::Matrix3d position_covariance_m2() const;  // at the last added position

 private:
  LioDriftModel m_;
  bool started_ = false;
  Eigen::Vector3d p0_ = Eigen::Vector3d::Zero();      // start; the sums below are relative to it
  Eigen::Vector3d p_last_ = Eigen::Vector3d::Zero();  // last position minus p0_
  double W0_ = 0.0;
  Eigen::Vector3d W1_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d W2_ = Eigen::Matrix3d::Zero();
  Eigen::Vector3d D_ = Eigen::Vector3d::Zero();  // sum of the degenerate pieces' displacements (horizontal used)
};

}  // namespace winta::est

#pragma once
// LIO pose fusion for the Baseline family (estimator.baseline.lio_fusion = "pose"): the common
// loosely-coupled design that feeds the LIO pose, mapped into n through an l->n transform fixed
// once (estimator/docs/math.md, "Baseline LIO fusion"). Unlike the body-velocity update, this
// needs the l->n yaw, which is what WinTA-GIL estimates: the transform is anchored from the
// filter's own pose once its yaw sigma is below a threshold, and the WinTA-GIL methods re-anchor
// it after each injected heading.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/odometry_sample.h"
#include "estimator/ins/error_state_ekf.h"
#include "estimator/methods/lio_drift_model.h"

namespace winta::est {

struct LioPoseFusionOptions {
  double anchor_yaw_sigma_rad = 0.0175;  // anchor once the filter's yaw sigma is below this [rad]
  double position_sigma_floor_m = 0.05;  // per-axis floor of the LIO position sigma [m]
  double yaw_sigma_floor_rad = 0.0035;   // floor of the LIO yaw sigma [rad]
  LioDriftModel drift;                   // growth of the LIO error with the distance since the anchor
};

class LioPoseFusion {
 public:
  explicit LioPoseFusion(const LioPoseFusionOptions& options) : o_(options), drift_(options.drift) {}

  bool anchored() const { return anchored_; }
  // Fixes R_n_l (a yaw) and the offset from the filter's current pose and the LIO sample at the
  // same time: p_n = p_anchor + R_n_l (p_l - p_l,anchor), yaw_n = yaw(R_n_l q_l_b).
  void anchor(const NavState& x, const OdometrySample& lio);
  // Position and yaw update from one LIO sample (anchored only); the covariance is the LIO's
  // local one plus the drift since the anchor, floored.
  UpdateResult update(ErrorStateEkf& ekf, const OdometrySample& lio);

 private:
  LioPoseFusionOptions o_;
  bool anchored_ = false;
  Eigen::Quaterniond q_n_l_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d p_n_anchor_m_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_l_anchor_m_ = Eigen::Vector3d::Zero();
  LioDriftAccumulator drift_;
};

}  // namespace winta::est

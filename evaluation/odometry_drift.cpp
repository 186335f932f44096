#include "evaluation/odometry_drift.h"

#include <algorithm>
#include <cmath>

#include "core/rotation.h"

namespace winta::eval {

namespace {
struct Aligned {
  double t_s, s_m;           // time, truth path length from the first output
  Eigen::Vector3d p_est, p_true;
  double yaw_est, yaw_true;  // [rad]
};
}  // namespace

OdometryDrift odometry_drift(const TruthTrajectory& truth, const std::vector<OdometrySample>& odometry,
                             const OdometryDriftOptions& options) {
  OdometryDrift d;
  if (truth.empty()) return d;
  std::vector<const OdometrySample*> in;
  for (const auto& o : odometry) {
    if (o.t_s < truth.t_begin() || o.t_s > truth.t_end()) continue;
    if (!o.p_l_m.allFinite() || !o.q_l_b.coeffs().allFinite()) {
      d.finite = false;
      continue;
    }
    in.push_back(&o);
  }
  if (in.empty()) return d;

  // T_n_l from the first output: yaw_n_l = yaw_true - yaw_l, p_n = p_true - Rz p_l.
  const TruthSample t0 = truth.interpolate(in.front()->t_s);
  const double yaw_n_l = yaw_from_quat(t0.q_n_b) - yaw_from_quat(in.front()->q_l_b);
  const Eigen::Matrix3d R_n_l = Eigen::AngleAxisd(yaw_n_l, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d p_n_l = t0.p_n_m - R_n_l * in.front()->p_l_m;

  std::vector<Aligned> a;
  a.reserve(in.size());
  double s = 0.0;
  Eigen::Vector3d p_prev = t0.p_n_m;
  // Path length from the truth at the odometry times plus the truth samples between them.
  std::size_t k = 0;
  for (const OdometrySample* o : in) {
    while (k < truth.samples.size() && truth.samples[k].t_s < o->t_s) {
      if (truth.samples[k].t_s > in.front()->t_s) {
        s += (truth.samples[k].p_n_m - p_prev).norm();
        p_prev = truth.samples[k].p_n_m;
      }
      ++k;
    }
    const TruthSample tt = truth.interpolate(o->t_s);
    s += (tt.p_n_m - p_prev).norm();
    p_prev = tt.p_n_m;
    a.push_back({o->t_s, s, p_n_l + R_n_l * o->p_l_m, tt.p_n_m, yaw_n_l + yaw_from_quat(o->q_l_b), yaw_from_quat(tt.q_n_b)});
    d.degenerate_samples += o->degenerate ? 1 : 0;
  }
  d.samples = static_cast<int>(a.size());
  d.distance_m = a.back().s_m;
  for (const auto& x : a) {
    d.max_position_error_m = std::max(d.max_position_error_m, (x.p_est - x.p_true).norm());
    d.max_abs_yaw_error_deg = std::max(d.max_abs_yaw_error_deg, std::abs(wrap_pi(x.yaw_est - x.yaw_true)) * kRadToDeg);
  }
  d.final_position_error_m = (a.back().p_est - a.back().p_true).norm();
  d.final_position_error_pct = d.distance_m > 0 ? 100.0 * d.final_position_error_m / d.distance_m : 0.0;
  d.final_yaw_error_deg = wrap_pi(a.back().yaw_est - a.back().yaw_true) * kRadToDeg;

  // Segments: relative pose error between i and the first j with s_j >= s_i + L, expressed
  // in the truth frame of i (KITTI's relative error, translation and yaw only).
  double sum_t = 0.0, sum_y = 0.0;
  std::size_t j = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (i > 0 && std::floor(a[i].s_m / options.segment_step_m) == std::floor(a[i - 1].s_m / options.segment_step_m)) continue;
    j = std::max(j, i);
    while (j < a.size() && a[j].s_m < a[i].s_m + options.segment_length_m) ++j;
    if (j >= a.size()) break;
    const Eigen::Matrix3d R_true_i = Eigen::AngleAxisd(a[i].yaw_true, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Matrix3d R_est_i = Eigen::AngleAxisd(a[i].yaw_est, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d rel_true = R_true_i.transpose() * (a[j].p_true - a[i].p_true);
    const Eigen::Vector3d rel_est = R_est_i.transpose() * (a[j].p_est - a[i].p_est);
    const double len = a[j].s_m - a[i].s_m;
    sum_t += (rel_est - rel_true).norm() / len;
    const double dyaw = wrap_pi((a[j].yaw_est - a[i].yaw_est) - (a[j].yaw_true - a[i].yaw_true));
    sum_y += std::abs(dyaw) * kRadToDeg * 100.0 / len;
    ++d.segments;
  }
  if (d.segments > 0) {
    d.segment_translation_drift_pct = 100.0 * sum_t / d.segments;
    d.segment_yaw_drift_deg_per_100m = sum_y / d.segments;
  }
  return d;
}

}  // namespace winta::eval

#include "estimator/lio/static_initializer.h"

#include <cmath>


#include "core/rotation.h"

namespace winta::est {

Eigen::Matrix3d level_rotation_from_specific_force(const Eigen::Vector3d& f_b_mps2) {
  // At rest f_b = -R_l_b^T g_l with g_l = (0, 0, g): f_b = -g (-sin(pitch), sin(roll) cos(pitch), cos(roll) cos(pitch)).
  const double roll = std::atan2(-f_b_mps2.y(), -f_b_mps2.z());
  const double pitch = std::atan2(f_b_mps2.x(), std::hypot(f_b_mps2.y(), f_b_mps2.z()));
  return quat_from_euler(roll, pitch, 0.0).toRotationMatrix();
}

void StaticInitializer::restart() {
  duration_s_ = 0.0;
  sum_dtheta_.setZero();
  sum_dvel_.setZero();
  count_ = 0;
  head_dvel_.setZero();
  head_s_ = 0.0;
  tail_.clear();
  tail_dvel_.setZero();
  tail_s_ = 0.0;
  seen_s_ = 0.0;
}

bool StaticInitializer::trend_moves(const ImuSample& s) {
  const double T = opt_.init_trend_window_s;
  if (head_s_ < T - 1e-9) {
    head_dvel_ += s.dvel_b_mps;
    head_s_ += s.dt_s;
  }
  tail_.push_back(s);
  tail_dvel_ += s.dvel_b_mps;
  tail_s_ += s.dt_s;
  seen_s_ += s.dt_s;
  while (tail_s_ - tail_.front().dt_s >= T - 1e-9) {
    tail_dvel_ -= tail_.front().dvel_b_mps;
    tail_s_ -= tail_.front().dt_s;
    tail_.pop_front();
  }
  if (seen_s_ < 2.0 * T - 1e-9) return false;  // head and tail must not overlap
  // difference of two independent means over T: sigma = sqrt(2) * density / sqrt(T) per axis
  const double sigma = std::sqrt(2.0 / T) * opt_.accel_noise_mps2_rthz;
  return (tail_dvel_ / tail_s_ - head_dvel_ / head_s_).norm() > 4.0 * sigma;
}

std::optional<StaticInitResult> StaticInitializer::finish() const {
  if (count_ == 0 || !(duration_s_ > 0)) return std::nullopt;
  StaticInitResult r;
  const Eigen::Vector3d f = sum_dvel_ / duration_s_;
  r.t_s = t_last_s_;
  r.R_l_b = level_rotation_from_specific_force(f);
  r.gyro_bias_rad_s = sum_dtheta_ / duration_s_;
  r.gravity_mps2 = f.norm();
  r.duration_s = duration_s_;
  r.standstill_assumed = !motion_seen_ && duration_s_ >= opt_.init_static_duration_s - 1e-9;
  return r;
}

std::optional<StaticInitResult> StaticInitializer::add(const ImuSample& s) {
  if (!(s.dt_s > 0)) return std::nullopt;
  const Eigen::Vector3d omega = s.dtheta_b_rad / s.dt_s;
  const Eigen::Vector3d f = s.dvel_b_mps / s.dt_s;
  bool moving = omega.norm() > opt_.init_gyro_motion_rad_s;
  if (count_ > 0) {
    const Eigen::Vector3d f_mean = sum_dvel_ / duration_s_;
    moving = moving || (f - f_mean).norm() > opt_.init_accel_motion_mps2;
  }
  if (!moving) moving = trend_moves(s);
  if (moving) {
    if (duration_s_ >= opt_.init_min_duration_s) return finish();
    restart();
    motion_seen_ = true;
    return std::nullopt;
  }
  if (count_ == 0) t_first_s_ = s.t_s - s.dt_s;
  t_last_s_ = s.t_s;
  duration_s_ += s.dt_s;
  sum_dtheta_ += s.dtheta_b_rad;
  sum_dvel_ += s.dvel_b_mps;
  ++count_;
  if (duration_s_ >= opt_.init_static_duration_s - 1e-9) return finish();
  return std::nullopt;
}

}  // namespace winta::est

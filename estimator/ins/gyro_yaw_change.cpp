#include "estimator/ins/gyro_yaw_change.h"

#include <algorithm>

#include "core/geodesy.h"
#include "core/rotation.h"

namespace winta::est {
namespace {

// The part of sample s inside [t_a, t_b] as a body rotation vector, the vertical Earth rate removed
// in the body frame of q.
Eigen::Vector3d increment_inside(const ImuSample& s, const Eigen::Quaterniond& q, double t_a, double t_b,
                                 const Eigen::Vector3d& omega_ie_vertical_n) {
  const double lo = std::max(s.t_s - s.dt_s, t_a), hi = std::min(s.t_s, t_b);
  if (hi <= lo || !(s.dt_s > 0.0)) return Eigen::Vector3d::Zero();
  return s.dtheta_b_rad * ((hi - lo) / s.dt_s) - q.conjugate() * omega_ie_vertical_n * (hi - lo);
}

}  // namespace

double gyro_yaw_change(const std::vector<ImuSample>& imu, const Eigen::Quaterniond& q_ref, double t_a, double t_b,
                       double lat_rad, YawAnchor anchor) {
  const Eigen::Vector3d omega_v(0.0, 0.0, earth_rate_n_rad_s(lat_rad).z());
  Eigen::Quaterniond q = q_ref;
  if (anchor == YawAnchor::AtStart) {
    for (const ImuSample& s : imu) q = (q * so3_exp(increment_inside(s, q, t_a, t_b, omega_v))).normalized();
    return wrap_pi(yaw_from_quat(q) - yaw_from_quat(q_ref));
  }
  for (auto s = imu.rbegin(); s != imu.rend(); ++s)
    q = (q * so3_exp(-increment_inside(*s, q, t_a, t_b, omega_v))).normalized();
  return wrap_pi(yaw_from_quat(q_ref) - yaw_from_quat(q));
}

}  // namespace winta::est

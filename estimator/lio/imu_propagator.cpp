#include "estimator/lio/imu_propagator.h"

#include "core/rotation.h"

namespace winta::est {

LioState boxplus(const LioState& x, const LioErrorVector& dx) {
  LioState y = x;
  y.R_l_b = x.R_l_b * so3_exp(dx.segment<3>(kRot)).toRotationMatrix();
  y.p_l_m += dx.segment<3>(kPos);
  y.v_l_mps += dx.segment<3>(kVel);
  y.bg_rad_s += dx.segment<3>(kBg);
  y.ba_mps2 += dx.segment<3>(kBa);
  y.g_l_mps2 += dx.segment<3>(kGrav);
  return y;
}

LioErrorVector boxminus(const LioState& x, const LioState& y) {
  LioErrorVector d;
  d.segment<3>(kRot) = so3_log(Eigen::Quaterniond(y.R_l_b.transpose() * x.R_l_b));
  d.segment<3>(kPos) = x.p_l_m - y.p_l_m;
  d.segment<3>(kVel) = x.v_l_mps - y.v_l_mps;
  d.segment<3>(kBg) = x.bg_rad_s - y.bg_rad_s;
  d.segment<3>(kBa) = x.ba_mps2 - y.ba_mps2;
  d.segment<3>(kGrav) = x.g_l_mps2 - y.g_l_mps2;
  return d;
}

void propagate_step(const LioOptions& opt, const Eigen::Vector3d& dtheta_b_rad, const Eigen::Vector3d& dvel_b_mps,
                    double dt_s, LioState* x, std::vector<ImuPoseNode>* nodes) {
  if (!(dt_s > 0)) return;
  const Eigen::Vector3d dth = dtheta_b_rad - x->bg_rad_s * dt_s;
  const Eigen::Vector3d dv = dvel_b_mps - x->ba_mps2 * dt_s;
  const Eigen::Matrix3d R0 = x->R_l_b;
  const Eigen::Matrix3d dR = so3_exp(dth).toRotationMatrix();
  // Specific force rotated with the mid-step attitude (second-order in the rotation).
  const Eigen::Matrix3d R_mid = R0 * so3_exp(0.5 * dth).toRotationMatrix();
  const Eigen::Vector3d a_l = (R_mid * dv) / dt_s + x->g_l_mps2;

  if (nodes) {
    ImuPoseNode n;
    n.t_s = x->t_s;
    n.R_l_b = R0;
    n.p_l_m = x->p_l_m;
    n.v_l_mps = x->v_l_mps;
    n.omega_b_rad_s = dth / dt_s;
    n.a_l_mps2 = a_l;
    nodes->push_back(n);
  }

  // Error-state transition (right perturbation), first order in dt.
  LioCovariance F = LioCovariance::Identity();
  F.block<3, 3>(kRot, kRot) = dR.transpose();
  F.block<3, 3>(kRot, kBg) = -Eigen::Matrix3d::Identity() * dt_s;
  F.block<3, 3>(kPos, kVel) = Eigen::Matrix3d::Identity() * dt_s;
  F.block<3, 3>(kVel, kRot) = -R0 * skew(dv);
  F.block<3, 3>(kVel, kBa) = -R0 * dt_s;
  F.block<3, 3>(kVel, kGrav) = Eigen::Matrix3d::Identity() * dt_s;  // gravity is constant in l: no process noise
  LioCovariance Q = LioCovariance::Zero();
  const double qg = opt.gyro_noise_rad_s_rthz * opt.gyro_noise_rad_s_rthz * dt_s;
  const double qa = opt.accel_noise_mps2_rthz * opt.accel_noise_mps2_rthz * dt_s;
  const double qbg = opt.gyro_bias_rw_rad_s2_rthz * opt.gyro_bias_rw_rad_s2_rthz * dt_s;
  const double qba = opt.accel_bias_rw_mps3_rthz * opt.accel_bias_rw_mps3_rthz * dt_s;
  Q.diagonal().segment<3>(kRot).setConstant(qg);
  Q.diagonal().segment<3>(kVel).setConstant(qa);
  Q.diagonal().segment<3>(kBg).setConstant(qbg);
  Q.diagonal().segment<3>(kBa).setConstant(qba);
  LioCovariance P = F * x->P * F.transpose() + Q;
  x->P = 0.5 * (P + P.transpose());

  // Mean.
  x->p_l_m += x->v_l_mps * dt_s + 0.5 * a_l * dt_s * dt_s;
  x->v_l_mps += a_l * dt_s;
  x->R_l_b = R0 * dR;
  x->t_s += dt_s;
}

void propagate_to(const LioOptions& opt, double t_target_s, std::deque<ImuSample>* buffer, LioState* x,
                  std::vector<ImuPoseNode>* nodes, ImuSample* last_used) {
  constexpr double kEps = 1e-9;
  while (x->t_s < t_target_s - kEps) {
    while (!buffer->empty() && buffer->front().t_s <= x->t_s + kEps) buffer->pop_front();
    const bool have = !buffer->empty() && buffer->front().dt_s > 0;
    const ImuSample& s = have ? buffer->front() : *last_used;
    if (!(s.dt_s > 0)) {
      // No IMU at all yet: hold the state (a zero-rate step keeps the bookkeeping uniform).
      propagate_step(opt, x->bg_rad_s * (t_target_s - x->t_s),
                     -x->R_l_b.transpose() * x->g_l_mps2 * (t_target_s - x->t_s) + x->ba_mps2 * (t_target_s - x->t_s),
                     t_target_s - x->t_s, x, nodes);
      return;
    }
    // Steps end at the sample end or the target; gaps before a sample are bridged with its rates.
    const double seg_end = have ? std::min(s.t_s, t_target_s) : t_target_s;
    const double h = seg_end - x->t_s;
    const double scale = h / s.dt_s;
    propagate_step(opt, s.dtheta_b_rad * scale, s.dvel_b_mps * scale, h, x, nodes);
    if (have) {
      *last_used = s;
      if (seg_end >= s.t_s - kEps) buffer->pop_front();
    }
  }
}

}  // namespace winta::est

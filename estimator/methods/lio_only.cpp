// lio_only: the LIO trajectory placed in n with the initial alignment only (the paper's
// FAST-LIO column): R_n_l = Rz(psi0) with psi0 = prior body yaw - LIO body yaw at the start
// epoch (the first usable GNSS epoch, as for the EKF, or the first after the LIO settled from a
// start in motion: anchor_epoch), translation from that epoch's GNSS
// position minus the rotated lever arm. No further correction. Its covariance is absolute: the
// LIO's local covariance, the heading prior acting about the start point, the start fix, and the
// drift accumulated since the start (random walk in distance, lio_drift_model.h).
#include <algorithm>
#include <cmath>
#include <optional>

#include "core/rotation.h"
#include "estimator/ins/gyro_yaw_change.h"
#include "estimator/methods/lio_drift_model.h"
#include "estimator/methods/methods_internal.h"

namespace winta::est::detail {
namespace {

// LIO pose at t (linear position, slerp attitude); clamps to the ends.
std::pair<Eigen::Vector3d, Eigen::Quaterniond> lio_at(const std::vector<OdometrySample>& lio, double t) {
  if (t <= lio.front().t_s) return {lio.front().p_l_m, lio.front().q_l_b};
  if (t >= lio.back().t_s) return {lio.back().p_l_m, lio.back().q_l_b};
  const auto it = std::upper_bound(lio.begin(), lio.end(), t,
                                   [](double x, const OdometrySample& s) { return x < s.t_s; });
  const OdometrySample& b = *it;
  const OdometrySample& a = *(it - 1);
  const double u = (t - a.t_s) / (b.t_s - a.t_s);
  return {a.p_l_m + u * (b.p_l_m - a.p_l_m), a.q_l_b.slerp(u, b.q_l_b)};
}

// The GNSS epoch lio_only is aligned at: the filters' start epoch, or, when the LIO flags its first
// outputs `settling` (a start in motion: their yaw and position carry the transient of a guessed
// velocity), the first usable epoch at or after its first settled output. Aligning inside the
// transient would freeze the transient's yaw error into the whole trajectory (math.md, "After a
// refuted standstill", 4). Without a usable epoch after it, the start epoch.
std::size_t anchor_epoch(const EstimatorInput& in, std::size_t start_index, GnssStatus min_status) {
  const std::optional<std::size_t> settled = first_settled_index(in.lio);
  if (!settled || *settled == 0) return start_index;
  const double t_settled = in.lio[*settled].t_s;
  for (std::size_t i = start_index; i < in.gnss.size(); ++i) {
    const GnssSample& g = in.gnss[i];
    if (g.t_s >= t_settled - 1e-6 && static_cast<int>(g.status) >= static_cast<int>(min_status) &&
        g.p_n_m.allFinite() && g.sigma_ned_m.allFinite())
      return i;
  }
  return start_index;
}

}  // namespace

MethodResult run_lio_only(const EstimatorInput& in, const EstimatorOptions& o) {
  MethodResult r;
  if (in.lio.empty()) {
    r.failed = true;
    r.failure_reason = "no LIO samples";
    return r;
  }
  const LocalNedFrame frame(in.origin);
  const Initialization init =
      initialize_navigation(frame, in.imu, in.gnss, in.mounting, in.heading_prior, o.init, o.ekf);
  if (!init.ok) {
    r.failed = true;
    r.failure_reason = "initialization: " + init.reason;
    return r;
  }
  const std::size_t i0 = o.lio_skip_settling ? anchor_epoch(in, init.first_gnss_index, o.min_update_status)
                                             : init.first_gnss_index;
  const GnssSample& g0 = in.gnss[i0];
  const auto [p_l0, q_l0] = lio_at(in.lio, g0.t_s);
  // the prior is the yaw at its own epoch (the first GNSS epoch in simulation, before an in-motion
  // alignment's third fix); aligned later, it is carried there by the gyro, backwards from the settled
  // attitude at g0 (the start epoch's is the transient's: seq003 moving run 15 has a 57 deg pitch
  // there, which turned a 90 deg turn into 102.5 deg integrated forwards)
  const double t_prior = in.heading_prior.t_s.value_or(in.gnss[init.first_gnss_index].t_s);
  const double yaw_prior_at_g0 =
      std::abs(t_prior - g0.t_s) < 1e-9
          ? in.heading_prior.yaw_rad
          : in.heading_prior.yaw_rad + (t_prior < g0.t_s ? 1.0 : -1.0) *
                                           gyro_yaw_change(in.imu, q_l0, std::min(t_prior, g0.t_s), std::max(t_prior, g0.t_s),
                                                           in.origin.lat_rad, t_prior < g0.t_s ? YawAnchor::AtEnd : YawAnchor::AtStart);
  const double psi0 = wrap_pi(yaw_prior_at_g0 - yaw_from_quat(q_l0));
  const Eigen::Matrix3d R_n_l = Eigen::AngleAxisd(psi0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // the IMU position at g0: antenna minus the lever arm rotated with the aligned LIO attitude
  const Eigen::Quaterniond q_n_b0 = Eigen::Quaterniond(R_n_l) * q_l0;
  const Eigen::Vector3d p_n0 = g0.p_n_m - q_n_b0 * in.mounting.p_b_antenna_m;
  const Eigen::Vector3d t_n = p_n0 - R_n_l * p_l0;
  Event e = make_event(g0.t_s, "lio_only", "init", init.note);
  e.values["psi0_deg"] = psi0 * kRadToDeg;
  e.values["aligned_after_settling"] = i0 != init.first_gnss_index ? 1.0 : 0.0;
  r.events.push_back(e);

  const double s2 = in.heading_prior.sigma_rad * in.heading_prior.sigma_rad;
  // The prior's yaw error d rotates the whole trajectory about the start antenna position g0 (t_n is
  // fixed by it): p - g0 -> Rz(d) (p - g0). With d ~ N(0, s2) the error (Rz(d) - I) r has, exactly,
  // E[sin^2 d] (e_D x r)(e_D x r)^T + E[(1 - cos d)^2] r r^T (the cross term is odd in d). The
  // second-order (radial) part matters: at s = 4 deg it is 12 cm at 50 m from g0, where the radial
  // sigma is a few cm. E[sin^2 d] = (1 - e^(-2 s2)) / 2, E[(1 - cos d)^2] = 3/2 - 2 e^(-s2/2) + e^(-2 s2) / 2.
  const double e_sin2 = 0.5 * (1.0 - std::exp(-2.0 * s2));
  const double e_1mcos2 = 1.5 - 2.0 * std::exp(-0.5 * s2) + 0.5 * std::exp(-2.0 * s2);
  const Eigen::Vector3d ez = Eigen::Vector3d::UnitZ();
  LioDriftModel dm;
  dm.yaw_rad2_per_m = o.lio_drift_yaw_rad2_per_m;
  dm.pos_h_m2_per_m = o.lio_drift_pos_h_m2_per_m;
  dm.pos_v_m2_per_m = o.lio_drift_pos_v_m2_per_m;
  dm.degenerate_factor = o.lio_drift_degenerate_factor;
  dm.degenerate_scale_sigma = o.lio_drift_degenerate_scale_sigma;
  LioDriftAccumulator drift(dm);  // starts at the first output at or after the start epoch g0
  for (const auto& s : in.lio) {
    if (!s.p_l_m.allFinite() || !s.q_l_b.coeffs().allFinite()) {
      r.failed = true;
      r.failure_reason = "non-finite LIO sample at t = " + std::to_string(s.t_s);
      return r;
    }
    if (!r.trajectory.samples.empty() && s.t_s <= r.trajectory.samples.back().t_s) continue;
    PoseSample p;
    p.t_s = s.t_s;
    p.p_n_m = t_n + R_n_l * s.p_l_m;
    p.q_n_b = (Eigen::Quaterniond(R_n_l) * s.q_l_b).normalized();
    p.v_n_mps = R_n_l * s.v_l_mps;
    // LIO covariance rotated into n plus the heading prior's effect (yaw about the start point)
    // plus the drift since g0
    if (s.t_s >= g0.t_s) drift.add(p.p_n_m, s.degenerate);
    p.has_covariance = true;
    p.cov_attitude_rad2 = R_n_l * s.cov_pose.block<3, 3>(0, 0) * R_n_l.transpose() +
                          (s2 + drift.yaw_variance_rad2()) * ez * ez.transpose();
    Eigen::Vector3d r_h = p.p_n_m - g0.p_n_m;
    r_h.z() = 0.0;
    const Eigen::Vector3d lever = ez.cross(r_h);
    p.cov_position_m2 = R_n_l * s.cov_pose.block<3, 3>(3, 3) * R_n_l.transpose() + e_sin2 * lever * lever.transpose() +
                        e_1mcos2 * r_h * r_h.transpose() +
                        g0.sigma_ned_m.cwiseAbs2().asDiagonal().toDenseMatrix() + drift.position_covariance_m2();
    r.trajectory.samples.push_back(p);
  }
  return r;
}

}  // namespace winta::est::detail

#include "estimator/ins/motion_alignment.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "core/rotation.h"
#include "estimator/ins/initialization.h"
#include "estimator/ins/strapdown.h"

namespace winta::est {

std::pair<double, double> level_in_motion(const Eigen::Vector3d& f_b, const Eigen::Vector3d& a_n, double yaw) {
  // fixed point of  f_b - C_b_n a_n = -C_b_n g_n: the gravity part of f levels the attitude, and
  // the attitude rotates a_n into b; a_n << g, so each pass shrinks the error by ~|a|/g
  auto [roll, pitch] = level_from_specific_force(f_b);
  for (int it = 0; it < 8; ++it) {
    const Eigen::Matrix3d C_b_n = quat_from_euler(roll, pitch, yaw).toRotationMatrix().transpose();
    const Eigen::Vector3d f_gravity = f_b - C_b_n * a_n;  // = -C_b_n g_n
    std::tie(roll, pitch) = level_from_specific_force(f_gravity);
  }
  return {roll, pitch};
}

namespace {

// Next usable epoch after i within max_gap_s, or gnss.size().
std::size_t next_usable(const std::vector<GnssSample>& gnss, std::size_t i, const InitOptions& o) {
  for (std::size_t j = i + 1; j < gnss.size(); ++j) {
    if (gnss[j].t_s - gnss[i].t_s > o.alignment_max_gap_s) break;
    if (static_cast<int>(gnss[j].status) >= static_cast<int>(o.min_first_fix_status) && gnss[j].p_n_m.allFinite())
      return j;
  }
  return gnss.size();
}

// Triangular kernel of the second difference over [t0, t1, t2] (math.md, "Initialization" 2).
double kernel(double t, double t0, double t1, double t2) {
  if (t <= t0 || t >= t2) return 0.0;
  return t < t1 ? (t - t0) / (t1 - t0) : (t2 - t) / (t2 - t1);
}

struct RotatedForce {
  Eigen::Vector3d f_b0 = Eigen::Vector3d::Zero();           // kernel-weighted mean specific force in b0
  Eigen::Quaterniond q_b0_b2 = Eigen::Quaterniond::Identity();  // attitude change t0 -> t2
  bool ok = false;
};

RotatedForce rotate_specific_force(const std::vector<ImuSample>& imu, double t0, double t1, double t2,
                                   const Eigen::Vector3d& bg) {
  RotatedForce out;
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  double weight = 0.0;
  for (const ImuSample& raw : imu) {
    if (raw.t_s <= t0 || raw.t_s - raw.dt_s >= t2 || !(raw.dt_s > 0)) continue;
    ImuSample s = raw;
    if (s.t_s - s.dt_s < t0) s = split_imu(s, t0).second;
    if (s.t_s > t2) s = split_imu(s, t2).first;
    const Eigen::Vector3d dtheta = s.dtheta_b_rad - bg * s.dt_s;
    const Eigen::Quaterniond q_mid = q * so3_exp(0.5 * dtheta);
    const double w = kernel(s.t_s - 0.5 * s.dt_s, t0, t1, t2);
    out.f_b0 += w * (q_mid * s.dvel_b_mps);
    weight += w * s.dt_s;
    q = (q * so3_exp(dtheta)).normalized();
  }
  if (!(weight > 0.0)) return out;
  out.f_b0 /= weight;
  out.q_b0_b2 = q;
  out.ok = true;
  return out;
}

}  // namespace

MotionAlignment align_in_motion(const LocalNedFrame& frame, const std::vector<ImuSample>& imu,
                                const std::vector<GnssSample>& gnss, std::size_t i0, double yaw_prior,
                                double yaw_prior_sigma, const Eigen::Vector3d& bg, const InitOptions& o) {
  MotionAlignment al;
  const std::size_t i1 = next_usable(gnss, i0, o);
  const std::size_t i2 = i1 < gnss.size() ? next_usable(gnss, i1, o) : gnss.size();
  if (i2 >= gnss.size()) { al.reason = "fewer than three usable GNSS epochs within alignment_max_gap_s"; return al; }
  const GnssSample &g0 = gnss[i0], &g1 = gnss[i1], &g2 = gnss[i2];
  if (imu.empty() || imu.front().t_s - imu.front().dt_s > g0.t_s + 1e-9 || imu.back().t_s < g2.t_s - 1e-9) {
    al.reason = "the IMU does not cover the alignment epochs";
    return al;
  }
  const double T0 = g1.t_s - g0.t_s, T1 = g2.t_s - g1.t_s;
  const Eigen::Vector3d v01 = (g1.p_n_m - g0.p_n_m) / T0, v12 = (g2.p_n_m - g1.p_n_m) / T1;
  al.a_n_mps2 = (v12 - v01) / (0.5 * (T0 + T1));
  // the second difference a = c0 p0 + c1 p1 + c2 p2 carries the GNSS noise as a tilt of ~sigma_a / g
  const double c0 = 2.0 / ((T0 + T1) * T0), c2 = 2.0 / ((T0 + T1) * T1), c1 = -(c0 + c2);
  auto sh = [](const GnssSample& g) { return std::max(g.sigma_ned_m.x(), g.sigma_ned_m.y()); };
  const double sigma_a = std::hypot(std::hypot(c0 * sh(g0), c1 * sh(g1)), c2 * sh(g2));
  const double tilt_sigma = std::atan2(sigma_a, 9.8);
  al.roll_pitch_sigma_rad = std::max(o.moving_roll_pitch_sigma_deg * kDegToRad, tilt_sigma);
  if (!(al.roll_pitch_sigma_rad < o.unlevelled_roll_pitch_sigma_deg * kDegToRad)) {
    al.reason = "GNSS too coarse for the in-motion levelling (tilt sigma " + std::to_string(tilt_sigma * kRadToDeg) + " deg)";
    return al;
  }
  const Eigen::Vector3d v_mean = (g2.p_n_m - g0.p_n_m) / (T0 + T1);
  const NavFrameRates rates = nav_frame_rates(frame, g1.p_n_m, v_mean);
  // f = C_b_n (a - g + 2 w_ie x v): the Coriolis term joins the kinematic acceleration
  const Eigen::Vector3d a_eff = al.a_n_mps2 + 2.0 * rates.omega_ie_n_rad_s.cross(v_mean);
  const RotatedForce rf = rotate_specific_force(imu, g0.t_s, g1.t_s, g2.t_s, bg);
  if (!rf.ok) { al.reason = "no IMU data between the alignment epochs"; return al; }
  al.v_n_mps = v12 + al.a_n_mps2 * (0.5 * T1);
  double yaw0 = yaw_prior;
  al.yaw_sigma_rad = yaw_prior_sigma;
  const double speed = al.v_n_mps.head<2>().norm();
  al.yaw_from_course = o.heading_from_course && speed >= o.course_min_speed_mps;
  for (int pass = 0; pass < (al.yaw_from_course ? 3 : 1); ++pass) {
    const auto [roll, pitch] = level_in_motion(rf.f_b0, a_eff, yaw0);
    al.q_n_b = (quat_from_euler(roll, pitch, yaw0) * rf.q_b0_b2).normalized();
    if (al.yaw_from_course)  // body x along the velocity at t2: shift the start yaw by the miss
      yaw0 += wrap_pi(std::atan2(al.v_n_mps.y(), al.v_n_mps.x()) - yaw_from_quat(al.q_n_b));
  }
  if (al.yaw_from_course) al.yaw_sigma_rad = o.course_yaw_sigma_deg * kDegToRad;
  al.gnss_index = i2;
  al.t_s = g2.t_s;
  al.ok = true;
  return al;
}

}  // namespace winta::est

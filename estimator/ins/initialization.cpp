#include "estimator/ins/initialization.h"

#include <cmath>
#include <stdexcept>

#include "core/rotation.h"

namespace winta::est {

std::vector<std::string> InitOptions::validate() const {
  std::vector<std::string> bad;
  auto positive = [&](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) bad.push_back(std::string(name) + " must be > 0");
  };
  positive(static_window_s, "static_window_s");
  positive(static_gyro_max_rad_s, "static_gyro_max_rad_s");
  positive(static_accel_std_max_mps2, "static_accel_std_max_mps2");
  positive(static_accel_dev_max_mps2, "static_accel_dev_max_mps2");
  positive(static_accel_change_max_mps2, "static_accel_change_max_mps2");
  positive(static_gnss_motion_m, "static_gnss_motion_m");
  if (!(min_static_s >= 0.0)) bad.push_back("min_static_s must be >= 0");
  positive(unlevelled_roll_pitch_sigma_deg, "unlevelled_roll_pitch_sigma_deg");
  positive(moving_velocity_sigma_mps, "moving_velocity_sigma_mps");
  return bad;
}

StaticStart detect_static_start(const std::vector<ImuSample>& imu, const std::vector<GnssSample>& gnss,
                                const InitOptions& o) {
  StaticStart st;
  if (imu.empty()) return st;
  st.t_begin_s = imu.front().t_s - imu.front().dt_s;
  // GNSS motion onset: first epoch farther than the threshold from the first usable epoch
  double t_gnss_motion = 1e300;
  const GnssSample* first = nullptr;
  for (const auto& g : gnss) {
    if (g.status == GnssStatus::None) continue;
    if (!first) { first = &g; continue; }
    if ((g.p_n_m - first->p_n_m).head<2>().norm() > o.static_gnss_motion_m) { t_gnss_motion = g.t_s; break; }
  }
  // IMU: slide a window of static_window_s; the static part ends at the start of the first
  // window that fails (so the motion onset itself is never averaged in).
  const double g_nom = 9.80;
  std::size_t end = imu.size();  // exclusive index of the static part
  std::size_t w0 = 0;
  Eigen::Vector3d sum_w = Eigen::Vector3d::Zero(), sum_fv = Eigen::Vector3d::Zero();
  Eigen::Vector3d f_ref = Eigen::Vector3d::Zero();  // mean specific force of the first full window
  bool have_ref = false;
  double sum_f = 0.0, sum_f2 = 0.0, sum_dt = 0.0;
  for (std::size_t k = 0; k < imu.size(); ++k) {
    const ImuSample& s = imu[k];
    if (s.t_s > t_gnss_motion) { end = k; break; }
    if (!(s.dt_s > 0)) continue;
    const double fn = s.dvel_b_mps.norm() / s.dt_s;
    sum_w += s.dtheta_b_rad; sum_fv += s.dvel_b_mps; sum_f += fn; sum_f2 += fn * fn; sum_dt += s.dt_s;
    while (w0 < k && imu[k].t_s - imu[w0].t_s >= o.static_window_s) {
      const ImuSample& r = imu[w0];
      const double fr = r.dt_s > 0 ? r.dvel_b_mps.norm() / r.dt_s : 0.0;
      if (r.dt_s > 0) { sum_w -= r.dtheta_b_rad; sum_fv -= r.dvel_b_mps; sum_f -= fr; sum_f2 -= fr * fr; sum_dt -= r.dt_s; }
      ++w0;
    }
    const double n = static_cast<double>(k - w0 + 1);
    if (s.t_s - st.t_begin_s < o.static_window_s || n < 2) continue;  // window not full yet
    const double mean_f = sum_f / n;
    const double var_f = std::max(0.0, sum_f2 / n - mean_f * mean_f);
    // a pure forward acceleration from rest barely changes |f| (9.80 -> 9.85 m/s^2 at 1 m/s^2):
    // also compare the window-mean specific-force vector with the first window's
    const Eigen::Vector3d mean_fv = sum_fv / sum_dt;
    if (!have_ref) { f_ref = mean_fv; have_ref = true; }
    const bool still = (sum_w / sum_dt).norm() < o.static_gyro_max_rad_s &&
                       (mean_fv - f_ref).norm() < o.static_accel_change_max_mps2 &&
                       std::sqrt(var_f) < o.static_accel_std_max_mps2 &&
                       std::abs(mean_f - g_nom) < o.static_accel_dev_max_mps2;
    if (!still) { end = w0; break; }
  }
  Eigen::Vector3d sw = Eigen::Vector3d::Zero(), sv = Eigen::Vector3d::Zero();
  double T = 0.0;
  for (std::size_t k = 0; k < end; ++k) {
    sw += imu[k].dtheta_b_rad; sv += imu[k].dvel_b_mps; T += imu[k].dt_s;
  }
  st.num_samples = static_cast<int>(end);
  st.t_end_s = end > 0 ? imu[end - 1].t_s : st.t_begin_s;
  if (T > 0) { st.mean_omega_b_rad_s = sw / T; st.mean_f_b_mps2 = sv / T; }
  st.found = T > 0 && (st.t_end_s - st.t_begin_s) >= o.min_static_s;
  return st;
}

std::pair<double, double> level_from_specific_force(const Eigen::Vector3d& f) {
  // f_b = g (sin(pitch), -sin(roll) cos(pitch), -cos(roll) cos(pitch)) at rest
  const double roll = std::atan2(-f.y(), -f.z());
  const double pitch = std::atan2(f.x(), std::hypot(f.y(), f.z()));
  return {roll, pitch};
}

std::pair<ImuSample, ImuSample> split_imu(const ImuSample& s, double t_split_s) {
  const double t0 = s.t_s - s.dt_s;
  const double u = s.dt_s > 0 ? std::clamp((t_split_s - t0) / s.dt_s, 0.0, 1.0) : 0.0;
  ImuSample a = s, b = s;
  a.t_s = t_split_s; a.dt_s = s.dt_s * u;
  a.dtheta_b_rad = s.dtheta_b_rad * u; a.dvel_b_mps = s.dvel_b_mps * u;
  b.dt_s = s.dt_s - a.dt_s;
  b.dtheta_b_rad = s.dtheta_b_rad - a.dtheta_b_rad; b.dvel_b_mps = s.dvel_b_mps - a.dvel_b_mps;
  return {a, b};
}

namespace {

// Covariance of a gyro bias initialised from the static mean (math.md, "Initialization" 3):
// b^ = mean(w~) - C^_b_n w_ie, so with the true C_b_n = C^_b_n Exp(-phi) (phi in n)
//   db = b - b^ = -C^_b_n [w_ie x] phi - nu,   nu = the mean of the white gyro noise over T,
//   var(nu) = ARW^2 / T per axis (the filter's assumed ARW).
// The turn-on bias is thereby removed: keeping init_gyro_bias_sigma (50 deg/h) for it made the
// vertical bias, which a level vehicle observes only through slowly accumulated yaw information,
// feed a yaw variance that grows ~0.01 deg/s while the true yaw error stays flat (heading NEES
// 0.03 late in a run). The yaw prior error leaks into the horizontal bias through the Earth-rate
// term; that is the -C [w_ie x] P_phiphi cross-covariance.
void static_gyro_bias_covariance(const LocalNedFrame& frame, const Eigen::Matrix3d& C_n_b, const StaticStart& st,
                                 const EkfOptions& ekf, EkfMatrix& P) {
  const double T = st.t_end_s - st.t_begin_s;
  if (!(T > 0.0)) return;
  const double arw = ekf.gyro_arw_deg_sqrt_h * kDegToRad / 60.0;  // [rad/sqrt(s)]
  const Eigen::Matrix3d A = -C_n_b.transpose() * skew(earth_rate_n_rad_s(frame.origin().lat_rad));
  const Eigen::Matrix3d P_phi = P.block<3, 3>(PHI_ID, PHI_ID);
  // the static mean replaces the turn-on prior; the in-run instability keeps evolving from here
  // through the bias process noise of the propagation
  P.block<3, 3>(BG_ID, BG_ID) = A * P_phi * A.transpose() + (arw * arw / T) * Eigen::Matrix3d::Identity();
  P.block<3, 3>(BG_ID, PHI_ID) = A * P_phi;
  P.block<3, 3>(PHI_ID, BG_ID) = (A * P_phi).transpose();
}

}  // namespace

Initialization initialize_navigation(const LocalNedFrame& frame, const std::vector<ImuSample>& imu,
                                     const std::vector<GnssSample>& gnss, const Mounting& mounting,
                                     const InitialHeading& heading, const InitOptions& o,
                                     const EkfOptions& ekf) {
  Initialization init;
  const auto bad = o.validate();
  if (!bad.empty()) { init.reason = "InitOptions: " + bad.front(); return init; }
  if (imu.empty()) { init.reason = "no IMU data"; return init; }
  // first usable GNSS epoch inside the IMU span
  const double t_imu0 = imu.front().t_s - imu.front().dt_s;
  std::size_t i0 = gnss.size();
  for (std::size_t i = 0; i < gnss.size(); ++i) {
    if (gnss[i].t_s < t_imu0 || gnss[i].t_s > imu.back().t_s) continue;
    if (static_cast<int>(gnss[i].status) >= static_cast<int>(o.min_first_fix_status) &&
        gnss[i].p_n_m.allFinite()) { i0 = i; break; }
  }
  if (i0 == gnss.size()) { init.reason = "no usable GNSS epoch within the IMU span"; return init; }
  const GnssSample& g0 = gnss[i0];
  init.first_gnss_index = i0;
  init.static_start = detect_static_start(imu, gnss, o);
  const StaticStart& st = init.static_start;

  double roll = 0.0, pitch = 0.0;
  double rp_sigma_deg = ekf.init_roll_pitch_sigma_deg;
  const bool static_at_fix = st.found && g0.t_s <= st.t_end_s + 1e-9;
  if (st.found) {
    std::tie(roll, pitch) = level_from_specific_force(st.mean_f_b_mps2);
    init.note = "levelled from " + std::to_string(st.t_end_s - st.t_begin_s) + " s static start";
  } else {
    rp_sigma_deg = o.unlevelled_roll_pitch_sigma_deg;
    init.note = "no static start: roll = pitch = 0";
  }
  init.x0.t_s = g0.t_s;
  init.x0.q_n_b = quat_from_euler(roll, pitch, heading.yaw_rad);
  const Eigen::Matrix3d C = init.x0.q_n_b.toRotationMatrix();
  init.x0.p_n_m = g0.p_n_m - C * mounting.p_b_antenna_m;
  double vel_sigma = ekf.init_velocity_sigma_mps;
  if (!static_at_fix) {
    // in motion at the first fix: velocity from the next GNSS epoch (lever-arm rotation neglected)
    for (std::size_t i = i0 + 1; i < gnss.size(); ++i) {
      if (gnss[i].status == GnssStatus::None) continue;
      const double dt = gnss[i].t_s - g0.t_s;
      if (dt > 0 && dt < 2.5) init.x0.v_n_mps = (gnss[i].p_n_m - g0.p_n_m) / dt;
      break;
    }
    vel_sigma = o.moving_velocity_sigma_mps;
  }
  if (st.found && o.init_gyro_bias) {
    const Eigen::Vector3d w_ie_b = C.transpose() * earth_rate_n_rad_s(frame.origin().lat_rad);
    init.errors0.gyro_bias_b_rad_s = st.mean_omega_b_rad_s - w_ie_b;
  }
  EkfOptions e = ekf;
  e.init_roll_pitch_sigma_deg = rp_sigma_deg;
  e.init_velocity_sigma_mps = vel_sigma;
  const Eigen::Vector3d pos_sigma = ekf.init_position_sigma_m > 0
                                        ? Eigen::Vector3d::Constant(ekf.init_position_sigma_m)
                                        : Eigen::Vector3d(g0.sigma_ned_m);
  init.P0 = initial_covariance(e, pos_sigma, heading.sigma_rad);
  if (st.found && o.init_gyro_bias) static_gyro_bias_covariance(frame, C, st, ekf, init.P0);
  init.ok = true;
  return init;
}

}  // namespace winta::est

#include "estimator/ins/initialization.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/rotation.h"
#include "estimator/ins/gyro_yaw_change.h"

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
  positive(static_noise_ratio, "static_noise_ratio");
  positive(static_accel_noise_floor_mps2, "static_accel_noise_floor_mps2");
  positive(static_gyro_noise_floor_rad_s, "static_gyro_noise_floor_rad_s");
  positive(static_onset_sigma, "static_onset_sigma");
  positive(static_gnss_sigma_factor, "static_gnss_sigma_factor");
  if (!(static_gnss_motion_floor_m >= 0.0)) bad.push_back("static_gnss_motion_floor_m must be >= 0");
  if (!(static_tilt_ambiguity_deg >= 0.0)) bad.push_back("static_tilt_ambiguity_deg must be >= 0");
  if (!(min_static_s >= 0.0)) bad.push_back("min_static_s must be >= 0");
  positive(unlevelled_roll_pitch_sigma_deg, "unlevelled_roll_pitch_sigma_deg");
  positive(moving_roll_pitch_sigma_deg, "moving_roll_pitch_sigma_deg");
  positive(moving_velocity_sigma_mps, "moving_velocity_sigma_mps");
  positive(alignment_max_gap_s, "alignment_max_gap_s");
  if (!(course_min_speed_mps >= 0.0)) bad.push_back("course_min_speed_mps must be >= 0");
  positive(course_yaw_sigma_deg, "course_yaw_sigma_deg");
  return bad;
}

InitialHeading heading_at(const InitialHeading& prior, const std::vector<ImuSample>& imu, double t_s, double lat_rad) {
  if (!prior.t_s || std::abs(*prior.t_s - t_s) < 1e-9) return prior;
  InitialHeading out = prior;
  const double t_a = std::min(*prior.t_s, t_s), t_b = std::max(*prior.t_s, t_s);
  const double turn = gyro_yaw_change(imu, Eigen::Quaterniond::Identity(), t_a, t_b, lat_rad, YawAnchor::AtStart);
  out.yaw_rad = wrap_pi(prior.yaw_rad + (t_s > *prior.t_s ? turn : -turn));
  out.t_s = t_s;
  return out;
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


// The attitude, velocity and biases an initialization starts from, before the position and P0.
struct LevelledStart {
  std::size_t gnss_index = 0;
  NavState x0;  // position filled in by the caller
  ImuErrors errors0;
  double roll_pitch_sigma_deg = 0.0, velocity_sigma_mps = 0.0, yaw_sigma_rad = 0.0;
  // attitude while standing (the Earth rate removed from the static gyro mean is seen in it)
  Eigen::Matrix3d C_n_b_standstill = Eigen::Matrix3d::Identity();
  std::string note;
};

Eigen::Vector3d static_gyro_bias(const LocalNedFrame& frame, const Eigen::Matrix3d& C_n_b, const StaticStart& st) {
  return st.mean_omega_b_rad_s - C_n_b.transpose() * earth_rate_n_rad_s(frame.origin().lat_rad);
}

// The attitude of a standstill that ended before the first fix: level from the static mean, and the
// prior (a yaw at the fix t_fix) carried back over the drive since the motion onset by the gyro,
// integrated forwards from the standstill's level attitude (math.md, Initialization 3). With the
// prior's yaw instead, a turn between standstill and fix rotates the horizontal Earth rate removed
// from the gyro mean: 2 |w_ie| cos(lat) sin(turn / 2) of x/y bias error, 4.4e-5 rad/s (9 deg/h) for a
// 90 deg turn at 30 deg N, held with the static mean's sigma of a few 0.1 deg/h.
Eigen::Matrix3d standstill_attitude(const LocalNedFrame& frame, const std::vector<ImuSample>& imu,
                                    const StaticStart& st, double yaw_at_fix_rad, double t_fix_s) {
  const auto [roll, pitch] = level_from_specific_force(st.mean_f_b_mps2);
  const Eigen::Quaterniond q0 = quat_from_euler(roll, pitch, 0.0);
  const double turn = gyro_yaw_change(imu, q0, st.t_end_s, t_fix_s, frame.origin().lat_rad, YawAnchor::AtStart);
  return quat_from_euler(roll, pitch, wrap_pi(yaw_at_fix_rad - turn)).toRotationMatrix();
}

// At rest at the first fix: level from the static mean, zero velocity.
LevelledStart start_static(const LocalNedFrame& frame, const std::vector<GnssSample>& gnss, std::size_t i0,
                           const InitialHeading& heading, const StaticStart& st, const InitOptions& o,
                           const EkfOptions& ekf) {
  LevelledStart s;
  const GnssSample& g0 = gnss[i0];
  s.gnss_index = i0;
  const auto [roll, pitch] = level_from_specific_force(st.mean_f_b_mps2);
  s.x0.t_s = g0.t_s;
  s.x0.q_n_b = quat_from_euler(roll, pitch, heading.yaw_rad);
  s.C_n_b_standstill = s.x0.q_n_b.toRotationMatrix();
  if (o.init_gyro_bias) s.errors0.gyro_bias_b_rad_s = static_gyro_bias(frame, s.C_n_b_standstill, st);
  s.roll_pitch_sigma_deg = ekf.init_roll_pitch_sigma_deg;
  s.velocity_sigma_mps = ekf.init_velocity_sigma_mps;
  s.yaw_sigma_rad = heading.sigma_rad;
  s.note = "levelled from " + std::to_string(st.t_end_s - st.t_begin_s) + " s static start (" + st.end_reason + ")";
  return s;
}

// Moving at the first fix: the in-motion alignment (motion_alignment.h), or, without three
// close epochs, roll = pitch = 0 with a wide sigma and the velocity from the next epoch.
LevelledStart start_in_motion(const LocalNedFrame& frame, const std::vector<ImuSample>& imu,
                              const std::vector<GnssSample>& gnss, std::size_t i0, const InitialHeading& heading,
                              const StaticStart& st, const InitOptions& o) {
  LevelledStart s;
  const std::string why_not_static = st.found ? "static start ended before the first fix"
                                              : "no static start (" + st.end_reason + ")";
  Eigen::Vector3d bg = Eigen::Vector3d::Zero();
  if (st.found && o.init_gyro_bias) {  // the static mean still holds, seen in the standstill's own attitude
    s.C_n_b_standstill = standstill_attitude(frame, imu, st, heading.yaw_rad, gnss[i0].t_s);
    bg = static_gyro_bias(frame, s.C_n_b_standstill, st);
  }
  s.errors0.gyro_bias_b_rad_s = bg;
  s.velocity_sigma_mps = o.moving_velocity_sigma_mps;
  const MotionAlignment al = align_in_motion(frame, imu, gnss, i0, heading.yaw_rad, heading.sigma_rad, bg, o);
  if (al.ok) {
    s.gnss_index = al.gnss_index;
    s.x0.t_s = al.t_s;
    s.x0.q_n_b = al.q_n_b;
    s.x0.v_n_mps = al.v_n_mps;
    s.roll_pitch_sigma_deg = al.roll_pitch_sigma_rad * kRadToDeg;
    s.yaw_sigma_rad = al.yaw_sigma_rad;
    s.note = why_not_static + "; in-motion alignment at the third GNSS epoch, GNSS acceleration " +
             std::to_string(al.a_n_mps2.norm()) + " m/s^2 removed" + (al.yaw_from_course ? ", yaw from the GNSS course" : "");
    return s;
  }
  s.gnss_index = i0;
  s.x0.t_s = gnss[i0].t_s;
  s.x0.q_n_b = quat_from_euler(0.0, 0.0, heading.yaw_rad);
  for (std::size_t i = i0 + 1; i < gnss.size(); ++i) {  // velocity from the next epoch (one epoch of look-ahead)
    if (gnss[i].status == GnssStatus::None) continue;
    const double dt = gnss[i].t_s - gnss[i0].t_s;
    if (dt > 0 && dt < o.alignment_max_gap_s) {
      s.x0.v_n_mps = (gnss[i].p_n_m - gnss[i0].p_n_m) / dt;
      // the difference of two fixes carries both fixes' noise: with single-point fixes (sigma 15 m)
      // that is ~20 m/s, which a sigma of moving_velocity_sigma_mps would claim to know to 0.5 m/s
      const double sigma_diff = std::sqrt(gnss[i].sigma_ned_m.squaredNorm() + gnss[i0].sigma_ned_m.squaredNorm()) /
                                (std::sqrt(3.0) * dt);
      s.velocity_sigma_mps = std::max(s.velocity_sigma_mps, sigma_diff);
    }
    break;
  }
  s.roll_pitch_sigma_deg = o.unlevelled_roll_pitch_sigma_deg;
  s.yaw_sigma_rad = heading.sigma_rad;
  s.note = why_not_static + "; no in-motion alignment (" + al.reason + "): roll = pitch = 0";
  return s;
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
  ImuWhiteNoise noise;
  noise.gyro_arw_rad_sqrt_s = ekf.gyro_arw_deg_sqrt_h * kDegToRad / 60.0;
  noise.accel_vrw_mps_sqrt_s = ekf.accel_vrw_mps_sqrt_h / 60.0;
  init.static_start = detect_static_start(imu, gnss, o, noise);
  const StaticStart& st = init.static_start;
  const bool static_at_fix = st.found && g0.t_s <= st.t_end_s + 1e-9;
  const InitialHeading h0 = heading_at(heading, imu, g0.t_s, frame.origin().lat_rad);
  const LevelledStart start = static_at_fix ? start_static(frame, gnss, i0, h0, st, o, ekf)
                                            : start_in_motion(frame, imu, gnss, i0, h0, st, o);
  init.first_gnss_index = start.gnss_index;
  init.in_motion = !static_at_fix;
  init.note = start.note;
  init.x0 = start.x0;
  init.errors0 = start.errors0;
  const GnssSample& g = gnss[start.gnss_index];
  init.x0.p_n_m = g.p_n_m - init.x0.q_n_b.toRotationMatrix() * mounting.p_b_antenna_m;
  EkfOptions e = ekf;
  e.init_roll_pitch_sigma_deg = start.roll_pitch_sigma_deg;
  e.init_velocity_sigma_mps = start.velocity_sigma_mps;
  const Eigen::Vector3d pos_sigma = ekf.init_position_sigma_m > 0
                                        ? Eigen::Vector3d::Constant(ekf.init_position_sigma_m)
                                        : Eigen::Vector3d(g.sigma_ned_m);
  init.P0 = initial_covariance(e, pos_sigma, start.yaw_sigma_rad);
  if (st.found && o.init_gyro_bias) static_gyro_bias_covariance(frame, start.C_n_b_standstill, st, ekf, init.P0);
  // the position came from the antenna fix through the lever arm and the attitude estimate
  couple_lever_arm_to_position(init.P0, init.x0.q_n_b.toRotationMatrix() * mounting.p_b_antenna_m);
  init.ok = true;
  return init;
}

}  // namespace winta::est

#pragma once
// A planar synthetic drive for the WinTA-GIL tests: speed and yaw-rate profiles integrated at
// 1 ms, then sampled into exact IMU increments, LIO outputs in a planted local frame l and
// GNSS antenna fixes with optional noise. Level vehicle (roll = pitch = 0), NED / FRD.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <vector>

#include "core/gnss_sample.h"
#include "core/imu_sample.h"
#include "core/mounting.h"
#include "core/odometry_sample.h"
#include "core/random.h"

namespace winta::est::test {

struct DriveState {
  Eigen::Vector3d p_n_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_n_mps = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;       // body yaw in n
  double yaw_rate = 0.0;      // about down [rad/s]
};

class SyntheticDrive {
 public:
  // speed(t) [m/s] along the body x axis, yaw_rate(t) [rad/s] about down, over [0, duration].
  SyntheticDrive(std::function<double(double)> speed, std::function<double(double)> yaw_rate, double duration_s,
                 double yaw0_rad = 0.0)
      : dt_(1e-3) {
    const int n = static_cast<int>(std::ceil(duration_s / dt_)) + 1;
    DriveState s;
    s.yaw_rad = yaw0_rad;
    for (int k = 0; k < n; ++k) {
      const double t = k * dt_;
      s.yaw_rate = yaw_rate(t);
      s.v_n_mps = speed(t) * Eigen::Vector3d(std::cos(s.yaw_rad), std::sin(s.yaw_rad), 0.0);
      states_.push_back(s);
      // midpoint integration of yaw and position
      const double ym = s.yaw_rad + 0.5 * dt_ * yaw_rate(t);
      const double vm = speed(t + 0.5 * dt_);
      s.p_n_m += dt_ * vm * Eigen::Vector3d(std::cos(ym), std::sin(ym), 0.0);
      s.yaw_rad += dt_ * yaw_rate(t + 0.5 * dt_);
    }
  }

  DriveState at(double t) const {
    double u = t / dt_;
    int k = static_cast<int>(std::floor(u));
    if (k < 0) return states_.front();
    if (k + 1 >= static_cast<int>(states_.size())) return states_.back();
    const double f = u - k;
    const DriveState& a = states_[k];
    const DriveState& b = states_[k + 1];
    DriveState s;
    s.p_n_m = a.p_n_m + f * (b.p_n_m - a.p_n_m);
    s.v_n_mps = a.v_n_mps + f * (b.v_n_mps - a.v_n_mps);
    s.yaw_rad = a.yaw_rad + f * (b.yaw_rad - a.yaw_rad);
    s.yaw_rate = a.yaw_rate + f * (b.yaw_rate - a.yaw_rate);
    return s;
  }
  Eigen::Quaterniond q_n_b(double t) const {
    return Eigen::Quaterniond(Eigen::AngleAxisd(at(t).yaw_rad, Eigen::Vector3d::UnitZ()));
  }
  Eigen::Vector3d antenna_n(double t, const Mounting& m) const { return at(t).p_n_m + q_n_b(t) * m.p_b_antenna_m; }

  // Exact gyro increments (level vehicle: rotation about body z = down) at rate_hz, plus a bias.
  std::vector<ImuSample> imu(double rate_hz, double t_end, const Eigen::Vector3d& bias_b_rad_s = Eigen::Vector3d::Zero()) const {
    std::vector<ImuSample> out;
    const double dt = 1.0 / rate_hz;
    for (int k = 1; k * dt <= t_end + 1e-9; ++k) {
      ImuSample s;
      s.t_s = k * dt;
      s.dt_s = dt;
      s.dtheta_b_rad = Eigen::Vector3d(0, 0, at(s.t_s).yaw_rad - at(s.t_s - dt).yaw_rad) + bias_b_rad_s * dt;
      s.dvel_b_mps = Eigen::Vector3d(0, 0, -9.81 * dt);
      out.push_back(s);
    }
    return out;
  }

  // LIO outputs at t0 + k/rate in the frame l with R_n_l = Rz(psi_ln), origin p_n_origin.
  std::vector<OdometrySample> lio(double rate_hz, double t0, double t_end, double psi_ln_rad,
                                  const Eigen::Vector3d& p_n_origin, double pos_noise_m = 0.0, Rng* rng = nullptr,
                                  double cov_growth_m2_per_s = 0.0, double cov_offset_m2 = 0.0) const {
    std::vector<OdometrySample> out;
    const Eigen::Matrix3d R_l_n = Eigen::AngleAxisd(-psi_ln_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (double t = t0; t <= t_end + 1e-9; t += 1.0 / rate_hz) {
      const DriveState s = at(t);
      OdometrySample o;
      o.t_s = t;
      o.p_l_m = R_l_n * (s.p_n_m - p_n_origin);
      if (rng) o.p_l_m += pos_noise_m * Eigen::Vector3d(rng->normal(), rng->normal(), rng->normal());
      o.v_l_mps = R_l_n * s.v_n_mps;
      o.q_l_b = Eigen::Quaterniond(R_l_n) * q_n_b(t);
      o.cov_pose = Eigen::Matrix<double, 6, 6>::Identity() * 1e-6;
      // an absolute LIO covariance grows with time (drift since the start)
      o.cov_pose.block<3, 3>(3, 3) += Eigen::Matrix3d::Identity() * (cov_offset_m2 + cov_growth_m2_per_s * t);
      out.push_back(o);
    }
    return out;
  }

  // GNSS antenna fixes at t0 + k/rate with per-axis noise sigma (reported as sigma_ned).
  std::vector<GnssSample> gnss(double rate_hz, double t0, double t_end, const Mounting& m, double sigma_m,
                               Rng* rng = nullptr) const {
    std::vector<GnssSample> out;
    for (double t = t0; t <= t_end + 1e-9; t += 1.0 / rate_hz) {
      GnssSample g;
      g.t_s = t;
      g.p_n_m = antenna_n(t, m);
      if (rng) g.p_n_m += sigma_m * Eigen::Vector3d(rng->normal(), rng->normal(), rng->normal());
      g.sigma_ned_m = Eigen::Vector3d::Constant(sigma_m);
      g.status = GnssStatus::Fix;
      g.num_sats = 20;
      out.push_back(g);
    }
    return out;
  }

 private:
  double dt_;
  std::vector<DriveState> states_;
};

}  // namespace winta::est::test

#pragma once
// In-motion alignment from three GNSS epochs and the IMU between them (estimator/docs/math.md,
// "Initialization" 2). The GNSS positions give the antenna's mean acceleration over the two
// intervals (their second difference); the same triangular kernel applied to the gyro-rotated
// specific force gives f = C_b0_n (a_n - g_n + 2 w_ie x v) exactly for a constant attitude, from
// which roll and pitch follow for a known yaw (the prior, or the GNSS course). The state is
// delivered at the third epoch, so nothing later than the data it starts from is used.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/geodesy.h"
#include "core/gnss_sample.h"
#include "core/imu_sample.h"
#include "estimator/ins/initialization_options.h"

namespace winta::est {

struct MotionAlignment {
  bool ok = false;
  std::string reason;                  // why not ok
  std::size_t gnss_index = 0;          // the epoch the state belongs to (the third one)
  double t_s = 0.0;                    // its time [s]
  Eigen::Quaterniond q_n_b = Eigen::Quaterniond::Identity();  // attitude at t_s
  Eigen::Vector3d v_n_mps = Eigen::Vector3d::Zero();          // antenna velocity at t_s (lever-arm rate neglected)
  Eigen::Vector3d a_n_mps2 = Eigen::Vector3d::Zero();         // GNSS mean acceleration the levelling removed
  double yaw_sigma_rad = 0.0;          // the yaw's 1-sigma (the prior's, or the course's)
  double roll_pitch_sigma_rad = 0.0;   // max(moving_roll_pitch_sigma_deg, the GNSS noise's tilt sigma_a / g)
  bool yaw_from_course = false;
};

// Roll and pitch [rad] of R_n_b for a known yaw from f_b = C_b_n (a_n - g_n), a_n in n and
// g_n = (0, 0, g) (normal gravity has no horizontal part in the local NED frame; only its
// direction matters to the levelling).
std::pair<double, double> level_in_motion(const Eigen::Vector3d& f_b_mps2, const Eigen::Vector3d& a_n_mps2,
                                          double yaw_rad);

// i0: the first usable epoch; yaw_prior_rad / sigma: the body yaw at gnss[i0].t_s;
// gyro_bias: removed from the gyro while rotating the specific force (zero if unknown).
MotionAlignment align_in_motion(const LocalNedFrame& frame, const std::vector<ImuSample>& imu,
                                const std::vector<GnssSample>& gnss, std::size_t i0, double yaw_prior_rad,
                                double yaw_prior_sigma_rad, const Eigen::Vector3d& gyro_bias_b_rad_s,
                                const InitOptions& options);

}  // namespace winta::est

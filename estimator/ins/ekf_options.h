#pragma once
// Error-state layout and noise options of the GNSS/INS error-state EKF (KF-GINS class).
// Continuous-time IMU error model (see estimator/docs/math.md):
//   gyro  w~ = (I + diag(s_g)) w + b_g + n_g,   n_g white, PSD = arw^2
//   accel f~ = (I + diag(s_a)) f + b_a + n_a,   n_a white, PSD = vrw^2
//   with estimate_accel_misalignment the accelerometer model is f~ = (I + diag(s_a) + M_a) f + b_a + n_a,
//   M_a the six off-diagonal cross-axis terms m_a = (m_xy, m_xz, m_yx, m_yz, m_zx, m_zy)
//   b_g, b_a, s_g, s_a, m_a: first-order Gauss-Markov, steady-state sigma, correlation time tau
//   (driving PSD 2 sigma^2 / tau); tau <= 0 means random walk with PSD sigma^2 per second.
// Optional GNSS position-error model (estimate_gnss_error): the reported variance sigma^2 of an
// epoch is split into a first-order Gauss-Markov part (gnss_error_fraction * sigma^2, correlation
// time gnss_error_tau_s, one state per NED axis) and white measurement noise (the rest).
#include <string>
#include <vector>

namespace winta::est {

// Offsets of the error-state blocks (3 components each, MA: 6). SG/SA exist only with scale
// factors, MA (accelerometer cross-axis misalignment) only with scale factors and misalignment.
// The GNSS position-error block (optional) follows the last IMU block: EkfOptions::gnss_error_index().
enum StateIndex : int { P_ID = 0, V_ID = 3, PHI_ID = 6, BG_ID = 9, BA_ID = 12, SG_ID = 15, SA_ID = 18, MA_ID = 21 };
inline constexpr int kStateDimBasic = 15;
inline constexpr int kStateDimScale = 21;
inline constexpr int kAccelMisalignmentDim = 6;                   // off-diagonal m_xy .. m_zy
inline constexpr int kGnssErrorDim = 3;                           // N, E, D
inline constexpr int kStateDimMax = kStateDimScale + kAccelMisalignmentDim + kGnssErrorDim;  // 30

struct EkfOptions {
  // --- process noise ---
  double gyro_arw_deg_sqrt_h = 0.2;          // gyro angle random walk [deg/sqrt(h)]. Default 0.2 (ADIS16465: 0.15).
  double accel_vrw_mps_sqrt_h = 0.1;         // accel velocity random walk [m/s/sqrt(h)]. Default 0.1.
  double gyro_bias_sigma_deg_h = 10.0;       // gyro bias Gauss-Markov steady-state sigma [deg/h]. Default 10.
  double gyro_bias_tau_s = 3600.0;           // its correlation time [s]; <= 0: random walk. Default 3600.
  double accel_bias_sigma_mg = 0.5;          // accel bias Gauss-Markov sigma [mg]. Default 0.5.
  double accel_bias_tau_s = 3600.0;          // its correlation time [s]; <= 0: random walk. Default 3600.
  bool estimate_scale_factors = false;       // add s_g, s_a (21 states). Default false (15 states).
  double gyro_scale_sigma_ppm = 1000.0;      // scale-factor GM sigma and initial sigma [ppm]. Default 1000.
  double accel_scale_sigma_ppm = 1000.0;     // [ppm]. Default 1000.
  double scale_tau_s = 3600.0;               // scale-factor (and misalignment) correlation time [s]. Default 3600.
  // Accelerometer cross-axis misalignment (6 states after s_a; needs estimate_scale_factors). An
  // accelerometer triad rotated against the body by m about down makes every horizontal
  // acceleration look rotated by m, so a GNSS/INS yaw learnt from accelerations is off by m: without
  // the states the filter's yaw sigma shrinks below that floor (estimator/docs/math.md, "Heading
  // consistency at speed").
  bool estimate_accel_misalignment = false;  // add m_a (27 states + GNSS error). Default false.
  double accel_misalignment_sigma_mrad = 1.0;  // its GM sigma and initial sigma [mrad]. Default 1.

  // --- GNSS position error (augmented state; estimator/docs/math.md "GNSS position-error state") ---
  // RTK residuals (multipath, atmosphere) stay correlated for tens of seconds; treating them as
  // white lets the filter average them down and become optimistic about its position.
  bool estimate_gnss_error = true;   // add 3 Gauss-Markov GNSS-error states (N, E, D). Default true (18 states).
  double gnss_error_tau_s = 60.0;         // their correlation time [s], > 0. Default 60 (RTK multipath/atmosphere: 10 s - minutes).
  double gnss_error_fraction = 0.5;       // correlated share of each epoch's reported variance [-], in (0, 1). Default 0.5.

  // --- initial uncertainty (1 sigma) ---
  double init_position_sigma_m = 0.0;        // 0 = take the first GNSS sample's reported sigma [m]. Default 0.
  double init_velocity_sigma_mps = 0.05;     // [m/s]. Default 0.05 (static start).
  double init_roll_pitch_sigma_deg = 0.5;    // levelling from the accelerometer mean [deg]. Default 0.5.
  // The initial yaw sigma is the caller's InitialHeading::sigma_rad (not an EKF option).
  double init_gyro_bias_sigma_deg_h = 50.0;  // turn-on gyro bias sigma [deg/h]. Default 50.
  double init_accel_bias_sigma_mg = 5.0;     // turn-on accel bias sigma [mg]. Default 5.

  // --- numerical safeguards ---
  double min_eigenvalue_rel = 1e-12;         // eigenvalue floor of the correlation-normalised P [-]. Default 1e-12.
  double divergence_position_sigma_m = 1e4;  // a position sigma above this marks the filter diverged [m]. Default 1e4.

  // Names every out-of-range field (empty = valid).
  std::vector<std::string> validate() const;
  // offset of the GNSS-error block (valid when estimate_gnss_error)
  int gnss_error_index() const {
    if (!estimate_scale_factors) return kStateDimBasic;
    return kStateDimScale + (estimate_accel_misalignment ? kAccelMisalignmentDim : 0);
  }
  int state_dim() const { return gnss_error_index() + (estimate_gnss_error ? kGnssErrorDim : 0); }
};

}  // namespace winta::est

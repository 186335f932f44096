#pragma once
// IMU error-model options and the named sensor presets (adis16465, hg4930, bmi088, navigation).
//
// Error model per axis (gyro shown; accelerometer identical with f instead of omega):
//   omega_meas = (I + S + M) omega_true + b_on + b_gm(t) + b_rrw(t) + w(t), then saturation and
//   quantization of the delivered increment. S = diag scale-factor errors, M = off-diagonal axis
//   misalignment, b_on = turn-on bias (constant per run), b_gm = first-order Gauss-Markov bias
//   instability, b_rrw = rate random walk, w = white noise (ARW / VRW).
//
// Bias instability convention (IEEE Std 952 / 1293): a datasheet's "in-run bias stability" B is
// read as the flicker coefficient, i.e. the Allan-deviation floor (minimum) is 0.664 B. We realise
// it with ONE first-order Gauss-Markov process (the issue asks for GM + correlation time), tuned
// so that the Allan curve of white noise (density N) + GM has its minimum at exactly 0.664 B:
//   T = 20 (N / sigma_GM)^2 (correlation time 0 = this automatic choice), for which the minimum of
//   the white + GM curve is 0.92198 * 0.6171 sigma_GM (0.6171 sigma is the ADEV peak of a GM
//   alone; numbers from the closed form, see theoretical_adev_white_gm()), hence
//   sigma_GM = 0.664 B / (0.6171 * 0.92198) = 1.1671 B.
// The curve dips to 0.664 B at tau ~ 0.36 T, rises to a GM hump 12 % higher at ~ 1.7 T and then
// falls: allan_readout() therefore reads the FIRST local minimum. A scenario can set T
// explicitly; sigma_GM keeps the formula above but the minimum then is no longer 0.664 B.
// Estimators that model the bias as GM should use sigma_GM and T from resolve_*().
#include <string>
#include <string_view>
#include <vector>

#include "sim/imu/vibration_options.h"

namespace winta::sim {

enum class ImuOutput { Increments, Rates };  // "increments" (default) or "rates" (interval mean)

struct ImuOptions {
  std::string preset = "adis16465";  // name of the preset these values came from (informational)
  double rate_hz = 100.0;            // output rate [Hz]; 100 default, 200 option
  ImuOutput output = ImuOutput::Increments;  // Rates: ImuSample fields hold increment/dt_s

  // gyroscope
  double gyro_arw_deg_sqrt_h = 0.15;             // angle random walk N [deg/sqrt(h)]
  double gyro_turn_on_bias_deg_h = 0.0;          // turn-on bias 1-sigma per axis [deg/h]
  double gyro_bias_instability_deg_h = 2.0;      // datasheet in-run bias stability B [deg/h]
  double gyro_bias_corr_time_s = 0.0;            // GM correlation time [s]; 0 = auto (see top)
  double gyro_rrw_deg_h_sqrt_h = 0.0;            // rate random walk K [deg/h/sqrt(h)]; 0 = off
  double gyro_scale_factor_ppm = 0.0;            // scale-factor error 1-sigma [ppm]
  double gyro_misalignment_mrad = 0.0;           // off-diagonal axis misalignment 1-sigma [mrad]
  double gyro_quantization_rad = 0.0;            // angle-increment LSB [rad]; 0 = off
  double gyro_saturation_deg_s = 1e9;            // measurement range +-[deg/s]

  // accelerometer
  double accel_vrw_mps_sqrt_h = 0.012;           // velocity random walk [m/s/sqrt(h)]
  double accel_turn_on_bias_mg = 0.0;            // turn-on bias 1-sigma per axis [mg]
  double accel_bias_instability_mg = 0.0036;     // datasheet in-run bias stability B [mg]
  double accel_bias_corr_time_s = 0.0;           // GM correlation time [s]; 0 = auto
  double accel_rrw_mg_sqrt_h = 0.0;              // acceleration random walk [mg/sqrt(h)]; 0 = off
  double accel_scale_factor_ppm = 0.0;           // scale-factor error 1-sigma [ppm]
  double accel_misalignment_mrad = 0.0;          // off-diagonal axis misalignment 1-sigma [mrad]
  double accel_quantization_mps = 0.0;           // velocity-increment LSB [m/s]; 0 = off
  double accel_saturation_g = 1e9;               // measurement range +-[g]

  double noise_scale = 1.0;  // multiplies every random error sigma above (0 = ideal sensor) [-]

  // Engine and road vibration, point-sampled with aliasing (vibration.h); off by default and
  // independent of the preset above (a sensor preset says nothing about the vehicle).
  VibrationOptions vibration;

  // Names each bad field ("rate_hz must be > 0"); empty when valid.
  std::vector<std::string> validate() const;
};

// Preset by name: "adis16465", "hg4930", "bmi088", "navigation", or "ideal" (no errors).
// Throws std::runtime_error on an unknown name (message lists the known ones).
ImuOptions imu_preset(std::string_view name);
std::vector<std::string> imu_preset_names();

// The Gauss-Markov process that realises a bias instability, in SI units.
struct GaussMarkovProcess {
  double sigma = 0.0;     // steady-state 1-sigma [rad/s or m/s^2]
  double tau_s = 0.0;     // correlation time [s]
};
inline constexpr double kFlickerFloorFactor = 0.664;  // ADEV floor / B for flicker noise
inline constexpr double kGmAdevPeakFactor = 0.6171;   // max ADEV / sigma of a first-order GM
inline constexpr double kAutoTauFactor = 20.0;         // T = factor * (N / sigma_GM)^2
inline constexpr double kAutoTauDip = 0.92198;         // ADEV minimum / (0.6171 sigma_GM) at that T
// bias_instability and white_density in SI (rad/s and rad/s/sqrt(Hz), or m/s^2 and m/s^2/sqrt(Hz)).
GaussMarkovProcess resolve_bias_process(double bias_instability, double white_density,
                                        double corr_time_s);
GaussMarkovProcess resolve_gyro_bias_process(const ImuOptions& o);   // rad/s
GaussMarkovProcess resolve_accel_bias_process(const ImuOptions& o);  // m/s^2

// Unit helpers (SI from datasheet units).
inline constexpr double kStandardGravity = 9.80665;  // [m/s^2] per g
double arw_to_rad_per_sqrt_s(double deg_sqrt_h);
double vrw_to_mps2_per_sqrt_hz(double mps_sqrt_h);
double deg_h_to_rad_s(double deg_h);
double mg_to_mps2(double mg);

}  // namespace winta::sim

#pragma once
// IMU vibration options (`imu.vibration.*`) and the named vibration presets ("off", "car",
// "robot"). The model itself is in vibration.h; the fit of the "car" preset to the real car log
// in results/realism/vibration_fit.py and results/realism/README.md.
//
// Per sensor (gyro, accel) and body axis i the vibration added to the true rate is
//   y_i(t) = sqrt(2) a_i sin(phi(t) + psi_i)                         engine harmonic
//          + sum_j e_ji u_ji(t)                                       engine floor, 2 modes
//          + g(v(t)) sum_m r_mi u_mi(t)                              road roughness, 3 modes
// a_i is the harmonic's RMS, phi' = 2 pi engine_order rpm(v)/60, rpm(v) = min(max_rpm,
// idle_rpm + rpm_per_mps v) (constant idle at standstill), psi_i a per-run random phase.
// u_ji, u_mi are unit-variance resonances (a damped oscillator's velocity driven by white noise,
// centre road<m>_hz, damping ratio road<m>_damping), independent per mode, sensor and axis;
// e_ji an engine-floor mode's RMS (the same at every speed: what the idling engine shakes
// besides its main harmonic, e.g. half orders folded onto the whole band, the body rocking on
// its suspension), r_mi a road mode's RMS at the
// reference speed; g(v) = (v / road_ref_speed_mps)^road_speed_exponent,
// exactly 0 below kStandstillSpeedMps. Exponent 0.5 is ISO 8608 (road displacement PSD ~ n^-2,
// i.e. a white road-velocity input whose level grows with v); the car fit gives its own.
#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace winta::sim {

inline constexpr double kStandstillSpeedMps = 0.05;  // road modes off below this speed [m/s]
inline constexpr int kRoadModes = 3;
inline constexpr int kEngineFloorModes = 2;

struct ResonanceMode {
  double hz = 10.0;                                        // resonance centre [Hz]
  double damping = 0.3;                                    // damping ratio, (0, 1) [-]
  Eigen::Vector3d gyro_rms_deg_s = Eigen::Vector3d::Zero();  // RMS per body axis at ref speed [deg/s]
  Eigen::Vector3d accel_rms_mps2 = Eigen::Vector3d::Zero();  // RMS per body axis at ref speed [m/s^2]
};

struct VibrationOptions {
  std::string preset = "off";  // name of the preset these values came from (informational)
  double scale = 1.0;          // multiplies every amplitude below [-]

  double engine_idle_rpm = 800.0;    // engine speed at standstill [rpm]
  double engine_rpm_per_mps = 0.0;   // rpm gained per m/s of ground speed [rpm/(m/s)]
  double engine_max_rpm = 6000.0;    // rpm cap [rpm]
  double engine_order = 2.0;         // harmonic order (2 = firing frequency of a 4-cylinder) [-]
  Eigen::Vector3d engine_gyro_rms_deg_s = Eigen::Vector3d::Zero();  // RMS per body axis [deg/s]
  Eigen::Vector3d engine_accel_rms_mps2 = Eigen::Vector3d::Zero();  // RMS per body axis [m/s^2]
  ResonanceMode engine_floor[kEngineFloorModes];  // engine-driven resonances, not speed-scaled

  double road_ref_speed_mps = 10.0;   // speed at which the road RMS values hold [m/s]
  double road_speed_exponent = 0.5;   // RMS ~ (v / ref)^exponent [-]
  ResonanceMode road[kRoadModes];

  // True when any amplitude is non-zero: otherwise the generator draws nothing and adds nothing.
  bool enabled() const;
  // Names each bad field ("road2_damping must be in (0, 1)"); empty when valid.
  std::vector<std::string> validate() const;
};

// Preset by name: "off" (no vibration), "car" (fitted to drive_0708), "robot" (see the .cpp).
// Throws std::runtime_error on an unknown name (the message lists the known ones).
VibrationOptions vibration_preset(std::string_view name);
std::vector<std::string> vibration_preset_names();

}  // namespace winta::sim

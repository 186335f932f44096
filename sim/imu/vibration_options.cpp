#include "sim/imu/vibration_options.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace winta::sim {

bool VibrationOptions::enabled() const {
  if (!(scale > 0.0)) return false;
  bool any = !engine_gyro_rms_deg_s.isZero(0.0) || !engine_accel_rms_mps2.isZero(0.0);
  for (const ResonanceMode& m : engine_floor) any = any || !m.gyro_rms_deg_s.isZero(0.0) || !m.accel_rms_mps2.isZero(0.0);
  for (const ResonanceMode& m : road) any = any || !m.gyro_rms_deg_s.isZero(0.0) || !m.accel_rms_mps2.isZero(0.0);
  return any;
}

namespace {
std::string num(double v) {  // shortest readable form: 1000, 0.01, -1
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

std::vector<std::string> VibrationOptions::validate() const {
  std::vector<std::string> e;
  auto in = [&e](double v, double lo, double hi, const std::string& name, bool open_lo) {
    const bool ok = std::isfinite(v) && (open_lo ? v > lo : v >= lo) && v <= hi;
    if (!ok) e.push_back(name + " must be in " + (open_lo ? "(" : "[") + num(lo) + ", " + num(hi) + "]");
  };
  auto amplitudes = [&e](const Eigen::Vector3d& v, double hi, const std::string& name) {
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(v[i]) || v[i] < 0.0 || v[i] > hi)
        e.push_back(name + " must hold 3 values in [0, " + num(hi) + "], element " + std::to_string(i) + " is " +
                    num(v[i]));
  };
  in(scale, 0.0, 100.0, "scale", false);
  in(engine_idle_rpm, 0.0, 20000.0, "engine_idle_rpm", false);
  in(engine_rpm_per_mps, 0.0, 1000.0, "engine_rpm_per_mps", false);
  in(engine_max_rpm, 0.0, 30000.0, "engine_max_rpm", true);
  in(engine_order, 0.0, 50.0, "engine_order", true);
  amplitudes(engine_gyro_rms_deg_s, 1000.0, "engine_gyro_rms_deg_s");
  amplitudes(engine_accel_rms_mps2, 1000.0, "engine_accel_rms_mps2");
  auto mode = [&](const ResonanceMode& m, const std::string& p) {
    in(m.hz, 0.0, 5000.0, p + "hz", true);
    in(m.damping, 0.01, 0.95, p + "damping", false);
    amplitudes(m.gyro_rms_deg_s, 1000.0, p + "gyro_rms_deg_s");
    amplitudes(m.accel_rms_mps2, 1000.0, p + "accel_rms_mps2");
  };
  for (int j = 0; j < kEngineFloorModes; ++j) mode(engine_floor[j], "engine_floor" + std::to_string(j + 1) + "_");
  in(road_ref_speed_mps, 0.0, 100.0, "road_ref_speed_mps", true);
  in(road_speed_exponent, 0.0, 4.0, "road_speed_exponent", false);
  for (int m = 0; m < kRoadModes; ++m) mode(road[m], "road" + std::to_string(m + 1) + "_");
  return e;
}

namespace {

// Fitted to the real car log drive_0708 (rtklibexplorer/GNSS_IMU, a roof-mounted low-cost MEMS
// IMU polled at 100 Hz without an anti-alias filter) by results/realism/vibration_fit.py: Welch
// PSDs of the parked (engine idling), 4-7 m/s and 8-12 m/s segments, per axis, least squares in
// log band power. The engine harmonic is the idle line (31 Hz on gyro y); engine_rpm_per_mps is
// 0 because no line in the log moves with the speed (the moving power stays at 26-31 Hz at every
// speed: a mount resonance, road2 here). Sensor axes are kept as body FRD axes: the repository's
// IMU->body rotation (180, -6.79, 185.35) deg is a signed axis permutation up to 7 deg, and PSDs
// do not see signs. Table and figure: results/realism/README.md, results/realism/vibration_fit.png.
VibrationOptions car() {
  VibrationOptions o;
  o.preset = "car";
  // FIT-BEGIN (written by results/realism/vibration_fit.py --write-preset)
  o.engine_idle_rpm = 925.8;
  o.engine_rpm_per_mps = 0;
  o.engine_max_rpm = 3000;
  o.engine_order = 2;
  o.engine_gyro_rms_deg_s = Eigen::Vector3d{0.4734, 1.823, 0.04147};
  o.engine_accel_rms_mps2 = Eigen::Vector3d{0.03021, 0.03616, 0.1009};
  o.road_ref_speed_mps = 10.0;
  o.road_speed_exponent = 0.3328;
  o.engine_floor[0].hz = 18.45;
  o.engine_floor[0].damping = 0.5178;
  o.engine_floor[0].gyro_rms_deg_s = Eigen::Vector3d{0.1458, 0.5707, 0.03897};
  o.engine_floor[0].accel_rms_mps2 = Eigen::Vector3d{0.04223, 0.01748, 0.03495};
  o.engine_floor[1].hz = 2.616;
  o.engine_floor[1].damping = 0.1334;
  o.engine_floor[1].gyro_rms_deg_s = Eigen::Vector3d{0.1519, 0.1455, 0.03852};
  o.engine_floor[1].accel_rms_mps2 = Eigen::Vector3d{0.0236, 0.05914, 0.03738};
  o.road[0].hz = 2.675;
  o.road[0].damping = 0.7007;
  o.road[0].gyro_rms_deg_s = Eigen::Vector3d{1.361, 0.5961, 0.507};
  o.road[0].accel_rms_mps2 = Eigen::Vector3d{0.0008785, 0.5521, 0.4275};
  o.road[1].hz = 27.06;
  o.road[1].damping = 0.05992;
  o.road[1].gyro_rms_deg_s = Eigen::Vector3d{1.049, 5.113, 0.0927};
  o.road[1].accel_rms_mps2 = Eigen::Vector3d{0.2583, 0.004619, 0.2708};
  o.road[2].hz = 150.6;
  o.road[2].damping = 0.08897;
  o.road[2].gyro_rms_deg_s = Eigen::Vector3d{0.7556, 0.7621, 0.2265};
  o.road[2].accel_rms_mps2 = Eigen::Vector3d{0.4687, 0.003867, 0.1948};
  // FIT-END
  return o;
}

// A small electric ground robot (the i2nav / wecmd robot presets, ~1.5 m/s): no combustion
// engine, so no harmonic and no engine floor; the car's road resonances at a quarter of their
// RMS. An assumption, not a fit (there is no robot log): with the speed law this gives at 1.5 m/s
// gyro RMS 0.25 / 0.69 / 0.08 deg/s and accel RMS 0.07 / 0.07 / 0.07 m/s^2 (x / y / z), an
// eighth of the car's road vibration at 10 m/s (a rigid deck without suspension on small wheels).
VibrationOptions robot() {
  VibrationOptions o = car();
  o.preset = "robot";
  o.engine_gyro_rms_deg_s.setZero();
  o.engine_accel_rms_mps2.setZero();
  for (ResonanceMode& m : o.engine_floor) {
    m.gyro_rms_deg_s.setZero();
    m.accel_rms_mps2.setZero();
  }
  for (ResonanceMode& m : o.road) {
    m.gyro_rms_deg_s *= 0.25;
    m.accel_rms_mps2 *= 0.25;
  }
  return o;
}

}  // namespace

std::vector<std::string> vibration_preset_names() { return {"off", "car", "robot"}; }

VibrationOptions vibration_preset(std::string_view name) {
  if (name == "off") return VibrationOptions{};
  if (name == "car") return car();
  if (name == "robot") return robot();
  std::string known;
  for (const auto& n : vibration_preset_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::runtime_error("unknown vibration preset '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace winta::sim

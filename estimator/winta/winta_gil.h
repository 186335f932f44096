#pragma once
// WinTA-GIL: windowed trajectory alignment of GNSS and LIO for heading refinement
// (paper Section III). Feed it the IMU, LIO and GNSS streams in time order; add_gnss returns an
// absolute body-yaw pseudo-observation for the EKF when a window triggered, solved and passed
// the reliability check. All decisions are logged as winta::Event (kinds "trigger", "align",
// "heading_obs", "reject").
//
// References:
//  [1] WinTA-GIL, Section III: Eq. 1-5 trigger, Eq. 6-7 matched pairs, Eq. 8-11 alignment,
//      Eq. 12 heading update. Deviations are listed in estimator/docs/math.md.
#include <Eigen/Core>
#include <deque>
#include <map>
#include <optional>
#include <string>

#include "core/event.h"
#include "core/gnss_sample.h"
#include "core/imu_sample.h"
#include "core/mounting.h"
#include "core/odometry_sample.h"
#include "estimator/winta/sensor_buffers.h"
#include "estimator/winta/winta_decisions.h"
#include "estimator/winta/winta_options.h"

namespace winta::est {

// What the filter tells WinTA-GIL about its current state (Eq. 6 needs the gyro bias).
struct FilterFeedback {
  Eigen::Vector3d gyro_bias_b_rad_s = Eigen::Vector3d::Zero();  // estimated gyro bias, body FRD [rad/s]
  double yaw_sigma_rad = 0.0;  // the filter's current yaw 1-sigma [rad]; <= 0 = unknown (no gate, no discount)
};

// Absolute yaw of the body (IMU, FRD) frame in n (NED) at t_s, to inject into the EKF.
struct HeadingObservation {
  double t_s = 0.0;        // time of the observation (the newest GNSS epoch of the window) [s]
  double yaw_rad = 0.0;    // ZYX yaw of R_n_b, wrapped to (-pi, pi] [rad]
  double sigma_rad = 0.0;  // 1-sigma to use in the update, injection weight already applied [rad]
};

// Trigger state machine (Section III-B). The numeric value is logged as Event value "state".
enum class TriggerState { Startup = 0, Steady = 1, Outage = 2, Recovery = 3 };
const char* to_string(TriggerState s);

class WintaGil {
 public:
  // Throws std::runtime_error listing every bad field if options.validate() is not empty.
  WintaGil(const WintaOptions& options, const Mounting& mounting);

  void add_imu(const ImuSample& imu);
  void add_lio(const OdometrySample& lio);
  // Call for every GNSS sample in time order, after all IMU/LIO up to its time were added.
  std::optional<HeadingObservation> add_gnss(const GnssSample& gnss, const FilterFeedback& feedback,
                                             EventLog* log);

  TriggerState state() const { return state_; }
  const WintaOptions& options() const { return options_; }
  const WintaDecisions& decisions() const { return decisions_; }

 private:
  std::optional<HeadingObservation> evaluate_window(const FilterFeedback& feedback, EventLog* log);
  void set_state(TriggerState s, double t_s, EventLog* log);
  void log_event(EventLog* log, double t_s, const std::string& kind, std::map<std::string, double> values,
                 const std::string& note) const;
  void prune_buffers(double t_now_s);
  void count_rejection(const std::string& reason) { ++decisions_.rejections[reason]; }

  WintaOptions options_;
  Mounting mounting_;
  ImuBuffer imu_;
  LioBuffer lio_;
  std::deque<GnssSample> window_;       // usable GNSS epochs, oldest first, at most N
  TriggerState state_ = TriggerState::Startup;
  double last_usable_t_s_ = -1e300;     // time of the newest usable epoch
  bool has_usable_ = false;
  double last_injection_t_s_ = -1e300;  // time of the last injected observation
  WintaDecisions decisions_;
};

}  // namespace winta::est

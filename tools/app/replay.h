#pragma once
// `winta replay`: the estimators on real (or exported) sensor files named by a replay
// description (app/replay_description.h). No truth is needed: the reference is the receiver's
// own RTK-fixed solution, with scenario-style simulated outages (epochs withheld from every
// estimator and kept as the held-back reference).
//
// Metrics per method (metrics.json, methods.<name>.*):
//   outage_max_drift_m / outage_rms_drift_m   3-D distance between the method's antenna position
//       (p_n_b + R_n_b l_b, interpolated to the epoch) and the held-back Q=1 fixes inside the
//       outage windows; *_horizontal_m the same in N/E only; outage_<i>_max_drift_m per window.
//       gnss_only has no output inside an outage, so its figure is the linear interpolation
//       across the gap (what "hold the RTK track" gives).
//   heading_vs_course_rms_deg / _median_deg / _median_abs_deg / _count: body yaw minus the
//       course over ground from the reference positions (central difference over
//       course_window_s), wrapped, at Q=1 epochs faster than heading_min_speed_mps. Includes
//       sideslip (a car's true yaw differs from its course by ~1 deg in turns).
//   gnss_residual_rms_m: antenna residual at the GNSS epochs the estimators did see.
//   truth_position_rms_m / truth_yaw_rms_deg: only when a .nav truth is given.
// Methods that need a LIO are reported with applicable = 0 when no odometry source is given.
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/replay_description.h"
#include "core/gnss_sample.h"
#include "core/imu_sample.h"
#include "core/odometry_sample.h"
#include "core/truth.h"
#include "estimator/methods/estimator_input.h"

namespace winta::app {

struct ReplayData {
  std::vector<ImuSample> imu;
  std::vector<GnssSample> gnss;        // every epoch of the log (before outages)
  std::vector<OdometrySample> lio;     // external LIO, or winta's LIO on source.pcd_dir (may be empty)
  bool lio_from_pcd = false;           // lio was computed here from PCD scans (written as lio.tum)
  TruthTrajectory truth;               // only with a .nav truth
  bool has_truth = false;
  Geodetic origin;                     // origin of n
  double file_time_of_t0_s = 0.0;      // time of t_s = 0 in the files' own time base
  nlohmann::json info = nlohmann::json::object();  // decoding facts (rows dropped, time map, ...)
};

// Reads the files of `d` (and runs winta's LIO over source.pcd_dir). Throws io::InputError /
// ScenarioError on bad files.
ReplayData load_replay_data(const ReplayDescription& d);

// winta's LIO over PCD scans (io/pcd_directory.h) with the IMU, exactly as `winta run` feeds it
// (every IMU sample up to a scan's end before the scan). Scans are read one at a time.
// pcd_t0_s: time of replay t = 0 on the scans' clock.
std::vector<OdometrySample> run_lio_on_pcd(const ReplayDescription& d, const std::vector<ImuSample>& imu,
                                           double pcd_t0_s);

struct ReplayMethod {
  std::string name;
  bool applicable = true;
  std::string note;            // why not applicable
  est::MethodResult result;
  nlohmann::json metrics = nlohmann::json::object();
};

struct ReplayResult {
  ReplayData data;
  std::vector<GnssSample> gnss_used;        // what the estimators saw
  std::vector<GnssSample> reference;        // held-back Q=1 epochs inside the outages
  std::vector<std::pair<double, double>> outages_s;  // [begin, end) in t_s
  est::InitialHeading heading;
  std::string heading_note;
  std::vector<ReplayMethod> methods;
};

ReplayResult execute_replay(const ReplayDescription& d);
// Same with already loaded data (tests).
ReplayResult execute_replay(const ReplayDescription& d, ReplayData data);

void write_replay_outputs(const std::string& dir, const ReplayDescription& d, const ReplayResult& r);
void print_replay_table(std::ostream& os, const ReplayResult& r);

}  // namespace winta::app

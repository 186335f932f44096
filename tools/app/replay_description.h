#pragma once
// A replay description: real sensor files to run the estimators on (`winta replay`). Loaded with
// the scenario machinery (app::load_scenario_document: extends, --set, provenance) and bound with
// app::Binder, so unknown keys, wrong types and out-of-range values give the same ScenarioError
// messages as scenarios. Paths are relative to the description file that sets them.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "app/binder.h"
#include "app/scenario.h"
#include "app/scenario_document.h"
#include "core/mounting.h"
#include "core/time_window.h"

namespace winta::app {

struct ReplaySource {
  // "rtklibexplorer": raw IMU CSV + .tag + receiver .pos (io/rtklibexplorer_log.h);
  // "kfgins": KF-GINS imu.txt + gnss.txt (or an RTKLIB .pos via gnss_pos) (+ optional truth .nav).
  std::string format = "rtklibexplorer";
  std::string imu;        // rtklibexplorer: raw IMU CSV; kfgins: imu.txt. Required.
  std::string imu_tag;    // rtklibexplorer: the IMU CSV's .tag file. Required for that format.
  std::string gnss;       // kfgins: gnss.txt (KF-GINS GNSS). Either this or gnss_pos.
  std::string gnss_pos;   // RTKLIB .pos (rtklibexplorer: required; kfgins: alternative to gnss)
  std::string truth_nav;  // optional KF-GINS .nav truth (kfgins only): enables heading "truth" and truth metrics
  std::string odometry_tum;  // optional TUM trajectory of an external LIO (FLU world/body, e.g. FAST-LIO)
  // Optional directory of PCD scans (one file per sweep, io/pcd_directory.h for the naming and
  // time conventions): winta's LIO (estimator.lio options, mounting p_b_lidar_m / rpy_lidar_deg)
  // runs on them with the IMU file, writes lio.tum and enables the LiDAR methods. Excludes odometry_tum.
  std::string pcd_dir;
  std::string pcd_times;     // optional times file of the PCD scans (`<file> <t_start> [<t_end>]`)
  // Time of replay t = 0 on the PCD scans' clock [s]; null = file_time_of_t0_s (the scans are
  // stamped on the IMU file's clock, the usual case; winta export writes them so).
  std::optional<double> pcd_t0_s;
  // kfgins: file time [s] of replay time 0 (KF-GINS files use GPS seconds of week); null = first GNSS epoch.
  std::optional<double> file_time_of_t0_s;
  int gps_week = 0;        // kfgins: GPS week of the files (for the .nav truth, GPS seconds since 1980); default 0
};

struct RealLogSection {
  std::string time_mapping = "tag_envelope";  // "tag_envelope" | "repository_linear"; default tag_envelope
  double imu_time_offset_s = -0.24;           // added to mapped IMU times [s]; default -0.24 (README cross-correlation)
  Eigen::Vector3d imu_to_body_rpy_deg{180.0, -6.79, 185.35};  // IMU -> body roll, pitch, yaw [deg]; car default
  double accel_unit_mps2 = 9.80665;           // value of the IMU's "g" [m/s^2]; default standard gravity
  // Multiplier on every velocity increment [-] (applied after decoding, any format): a static
  // calibration of the accelerometer scale. The car log reads 1.0128 g at rest where normal
  // gravity is 0.9990 g, so 0.9990/1.0128 = 0.9864 removes the common 1.36 % scale error; the
  // 21-state EKF (estimator.ekf.estimate_scale_factors) then estimates what remains. Default 1.
  double accel_scale_correction = 1.0;
  bool drop_repeated_rows = true;             // drop rows equal to their predecessor; default true
  double geoid_separation_m = -21.387;        // h_ell = h_MSL + N [m]; default -21.387 (walk .ubx)
  bool height_is_msl = true;                  // .pos heights are MSL (u-blox hMSL); default true
  double gnss_round_time_to_s = 0.25;         // epoch grid of the receiver stamps [s]; 0 = off; default 0.25
};

struct ReplayHeading {
  // "course": yaw = GNSS course over ground at the first epoch faster than course_min_speed_mps
  //   (the body is assumed to move forward; the EKF then starts at that epoch's predecessor
  //   heading only through this prior, so sigma_deg should cover the sideslip/crab angle);
  // "prior": yaw_deg given here; "truth": from the .nav truth at the first GNSS epoch (exported runs).
  std::string source = "course";
  double yaw_deg = 0.0;              // prior yaw of the body in n [deg] (source "prior")
  double sigma_deg = 5.0;            // 1-sigma of the initial yaw [deg]; default 5
  double course_min_speed_mps = 2.0; // course is used above this horizontal speed [m/s]; default 2
};

struct ReplayEvaluation {
  double heading_min_speed_mps = 5.0;  // heading agreement with the GNSS course above this speed [m/s]; default 5
  double course_window_s = 0.5;        // course from GNSS positions +- half this window [s]; default 0.5
};

struct ReplayDescription {
  std::string file;  // the description file
  std::string name = "replay";
  std::string description;
  ReplaySource source;
  RealLogSection real_log;
  std::optional<double> origin_lat_deg, origin_lon_deg, origin_h_m;  // origin of n; null = first GNSS epoch
  Mounting mounting;                 // lever arms in b (FRD) [m]; q_b_lidar from lidar_rpy_deg
  // LiDAR (FLU) rotation on top of an upright forward mounting, in the LiDAR's own frame [deg]
  // (mounting.rpy_lidar_deg; as a scenario's vehicle.rpy_v_lidar_deg with an unrotated IMU):
  // q_b_lidar = diag(1, -1, -1) * R(roll, pitch, yaw). Default 0 (x forward, z up).
  Eigen::Vector3d lidar_rpy_deg = Eigen::Vector3d::Zero();
  ReplayHeading initial_heading;
  std::vector<ScheduledOutage> outages;  // simulated GNSS outages, from the first GNSS epoch (epochs withheld, used as reference)
  EstimatorSection estimator;        // same keys as a scenario's `estimator`
  ReplayEvaluation evaluation;
};

void bind_replay(Binder& b, ReplayDescription& d);
// Parses a loaded document (types, ranges, unknown keys, option validate()s) and resolves the
// paths against the directory of the file that set them. Throws ScenarioError.
ReplayDescription parse_replay_description(const ScenarioDocument& doc);
ReplayDescription load_replay_description(const std::string& path, const std::vector<SetOverride>& overrides = {});
nlohmann::json replay_to_json(const ReplayDescription& d);

}  // namespace winta::app

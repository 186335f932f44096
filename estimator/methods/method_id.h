#pragma once
// The nine methods compared on every run (names are fixed: results and tables use them).
#include <optional>
#include <string>
#include <vector>

namespace winta::est {

enum class MethodId : int {
  GnssOnly = 1,         // gnss_only: the RTK solution itself (position only)
  LioOnly = 2,          // lio_only: LIO placed in n with the initial alignment only
  GnssIns = 3,          // gnss_ins: loosely coupled GNSS/INS EKF (KF-GINS class)
  Baseline = 4,         // baseline: GNSS/IMU/LiDAR loosely coupled EKF, no windowed refinement
  WintaGil = 5,         // winta_gil: baseline + WinTA-GIL heading pseudo-observations, as published
  NoImuComp = 6,        // no_imu_comp: ablation of winta_gil, nearest-time matching
  NoQualityFilter = 7,  // no_quality_filter: ablation of winta_gil, no GNSS quality filter
  HalfWeight = 8,       // half_weight: ablation of winta_gil, injection weight 0.5
  WintaGilConsistent = 9,  // winta_gil_consistent: winta_gil + the testbed's consistency additions
                           // (estimator.winta_consistent: reused-GNSS discount, informativeness
                           // gate, geometric sigma floor; estimator/docs/math.md)
};

// All method names, in table order (winta_gil_consistent next to winta_gil).
std::vector<std::string> method_names();
std::string to_string(MethodId id);
std::optional<MethodId> method_from_name(const std::string& name);
// True for the methods that run the WinTA-GIL pipeline (5-9).
bool uses_winta(MethodId id);

}  // namespace winta::est

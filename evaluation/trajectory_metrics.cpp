#include "evaluation/trajectory_metrics.h"

#include <cstdio>
#include <limits>

#include "evaluation/absolute_pose_error.h"

namespace winta::eval {
namespace {

struct NamedAlignment {
  Alignment alignment;
  const char* prefix;
};
constexpr NamedAlignment kAlignments[] = {{Alignment::None, "ape_none_"},
                                          {Alignment::SE3, "ape_se3_"},
                                          {Alignment::Sim3, "ape_sim3_"},
                                          {Alignment::PositionYaw, "ape_4dof_"}};

void put_ape(const std::vector<MatchedPose>& poses, std::map<std::string, double>& v) {
  for (const NamedAlignment& a : kAlignments) {
    const AbsolutePoseError ape = absolute_pose_error(poses, a.alignment);
    const std::string p = a.prefix;
    v[p + "rmse_m"] = ape.translation_m.rmse;
    v[p + "mean_m"] = ape.translation_m.mean;
    v[p + "median_m"] = ape.translation_m.median;
    v[p + "max_m"] = ape.translation_m.max;
    if (a.alignment == Alignment::Sim3)
      v["ape_sim3_scale"] = ape.alignment.valid ? ape.alignment.scale : std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace

std::vector<std::string> TrajectoryMetricsOptions::validate() const {
  std::vector<std::string> bad;
  for (const RpeDelta& d : rpe_deltas)
    if (!(d.value > 0.0)) bad.push_back("trajectory.rpe_deltas: every delta must be > 0");
  for (double len : segments.lengths_m)
    if (!(len > 0.0)) bad.push_back("trajectory.segments.lengths_m: every length must be > 0");
  if (!(segments.step_s > 0.0)) bad.push_back("trajectory.segments.step_s must be > 0");
  return bad;
}

std::string rpe_key_prefix(const RpeDelta& delta) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", delta.value);
  std::string value = buf;
  for (char& c : value)
    if (c == '.') c = 'p';
  return "rpe_" + value + (delta.unit == DeltaUnit::Meters ? "m_" : "s_");
}

void add_trajectory_metrics(const std::vector<MatchedPose>& poses, bool has_attitude,
                            const TrajectoryMetricsOptions& options, std::map<std::string, double>& v) {
  put_ape(poses, v);
  if (!has_attitude) return;  // RPE and KITTI drift need the estimate's attitude
  for (const RpeDelta& d : options.rpe_deltas) {
    const RelativePoseError rpe = relative_pose_error(poses, d);
    const std::string p = rpe_key_prefix(d);
    v[p + "trans_rmse_m"] = rpe.translation_m.rmse;
    v[p + "trans_mean_m"] = rpe.translation_m.mean;
    v[p + "rot_rmse_deg"] = rpe.rotation_deg.rmse;
    v[p + "rot_mean_deg"] = rpe.rotation_deg.mean;
  }
  const SegmentDrift kitti = segment_drift(poses, options.segments);
  v["kitti_drift_pct"] = kitti.translation_pct;
  v["kitti_rot_deg_per_100m"] = kitti.rotation_deg_per_100m;
}

}  // namespace winta::eval

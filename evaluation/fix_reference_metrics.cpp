#include "evaluation/fix_reference_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/rotation.h"
#include "evaluation/statistics.h"

namespace winta::eval {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Pose of a trajectory at t (linear position, slerp attitude); false outside its span.
bool pose_at(const Trajectory& tr, double t, Eigen::Vector3d& p, Eigen::Quaterniond& q) {
  const auto& s = tr.samples;
  if (s.empty() || t < s.front().t_s - 1e-9 || t > s.back().t_s + 1e-9) return false;
  auto it = std::lower_bound(s.begin(), s.end(), t, [](const PoseSample& x, double tt) { return x.t_s < tt; });
  if (it == s.end()) it = s.end() - 1;
  if (it == s.begin() || std::abs(it->t_s - t) < 1e-9) {
    p = it->p_n_m;
    q = it->q_n_b;
    return true;
  }
  const PoseSample& b = *it;
  const PoseSample& a = *(it - 1);
  const double u = (t - a.t_s) / (b.t_s - a.t_s);
  p = a.p_n_m + u * (b.p_n_m - a.p_n_m);
  q = a.q_n_b.slerp(u, b.q_n_b);
  return true;
}

bool antenna_at(const Trajectory& tr, const Eigen::Vector3d& lever, double t, Eigen::Vector3d& out) {
  Eigen::Vector3d p;
  Eigen::Quaterniond q;
  if (!pose_at(tr, t, p, q)) return false;
  out = p + q * lever;
  return true;
}

// Drift against the held-back fixes, overall and per window.
void add_outage_drift(const Trajectory& tr, const Eigen::Vector3d& lever, const FixReference& ref,
                      FixReferenceMetrics& m) {
  double max3 = 0, sum3 = 0, maxh = 0, sumh = 0;
  int n = 0, missing = 0;
  std::vector<double> per(ref.windows.size(), 0.0);
  for (const auto& g : ref.held_back) {
    Eigen::Vector3d a;
    if (!antenna_at(tr, lever, g.t_s, a)) {
      ++missing;
      continue;
    }
    const Eigen::Vector3d e = a - g.p_n_m;
    const double e3 = e.norm(), eh = e.head<2>().norm();
    max3 = std::max(max3, e3);
    maxh = std::max(maxh, eh);
    sum3 += e3 * e3;
    sumh += eh * eh;
    ++n;
    for (std::size_t k = 0; k < ref.windows.size(); ++k)
      if (g.t_s >= ref.windows[k].first && g.t_s < ref.windows[k].second) per[k] = std::max(per[k], e3);
  }
  m.outage_reference_epochs = n;
  m.outage_reference_missing = missing;
  m.outage_max_drift_m = n ? max3 : kNaN;
  m.outage_rms_drift_m = n ? std::sqrt(sum3 / n) : kNaN;
  m.outage_max_drift_horizontal_m = n ? maxh : kNaN;
  m.outage_rms_drift_horizontal_m = n ? std::sqrt(sumh / n) : kNaN;
  for (double& p : per) p = n ? p : kNaN;
  m.outage_max_drift_per_window_m = per;
}

// Antenna residual at the fixed epochs the estimators saw.
double gnss_residual_rms(const Trajectory& tr, const Eigen::Vector3d& lever, const std::vector<GnssSample>& seen) {
  double sr = 0;
  int nr = 0;
  for (const auto& g : seen) {
    Eigen::Vector3d a;
    if (g.status != GnssStatus::Fix || !antenna_at(tr, lever, g.t_s, a)) continue;
    sr += (a - g.p_n_m).squaredNorm();
    ++nr;
  }
  return nr ? std::sqrt(sr / nr) : kNaN;
}

// Heading against the course over ground (all Q=1 epochs of the log, withheld ones too).
void add_heading_vs_course(const Trajectory& tr, const std::vector<GnssSample>& g, const FixReferenceOptions& o,
                           FixReferenceMetrics& m) {
  std::vector<double> diffs;
  if (!tr.samples.empty() && tr.samples.front().has_attitude) {
    for (std::size_t i = 0; i < g.size(); ++i) {
      double course = 0, speed = 0;
      Eigen::Vector3d p;
      Eigen::Quaterniond q;
      if (g[i].status != GnssStatus::Fix) continue;
      if (!course_over_ground(g, i, o.course_window_s, course, speed) || speed < o.heading_min_speed_mps) continue;
      if (!pose_at(tr, g[i].t_s, p, q)) continue;
      diffs.push_back(wrap_pi(yaw_from_quat(q) - course) * kRadToDeg);
    }
  }
  m.heading_vs_course_count = diffs.size();
  if (diffs.empty()) {
    m.heading_vs_course_rms_deg = m.heading_vs_course_median_deg = m.heading_vs_course_median_abs_deg = kNaN;
    return;
  }
  double s2 = 0;
  std::vector<double> ab;
  for (double x : diffs) {
    s2 += x * x;
    ab.push_back(std::abs(x));
  }
  m.heading_vs_course_rms_deg = std::sqrt(s2 / diffs.size());
  m.heading_vs_course_median_deg = median(diffs);
  m.heading_vs_course_median_abs_deg = median(ab);
}

void add_truth(const Trajectory& tr, const TruthTrajectory& truth, FixReferenceMetrics& m) {
  double sp = 0, sy = 0;
  int nt = 0;
  for (const auto& s : tr.samples) {
    if (s.t_s < truth.t_begin() || s.t_s > truth.samples.back().t_s) continue;
    const TruthSample ts = truth.interpolate(s.t_s);
    sp += (s.p_n_m - ts.p_n_m).squaredNorm();
    const double dy = wrap_pi(yaw_from_quat(s.q_n_b) - yaw_from_quat(ts.q_n_b)) * kRadToDeg;
    sy += dy * dy;
    ++nt;
  }
  const bool has_att = !tr.samples.empty() && tr.samples.front().has_attitude;
  m.has_truth = true;
  m.truth_position_rms_m = nt ? std::sqrt(sp / nt) : kNaN;
  m.truth_yaw_rms_deg = nt && has_att ? std::sqrt(sy / nt) : kNaN;
}

}  // namespace

bool course_over_ground(const std::vector<GnssSample>& g, std::size_t i, double window_s, double& course_rad,
                        double& speed_mps) {
  std::size_t a = i, b = i;
  while (a > 0 && g[i].t_s - g[a - 1].t_s <= window_s / 2 + 1e-6) --a;
  while (b + 1 < g.size() && g[b + 1].t_s - g[i].t_s <= window_s / 2 + 1e-6) ++b;
  if (b == a || g[b].t_s <= g[a].t_s) return false;
  const Eigen::Vector3d v = (g[b].p_n_m - g[a].p_n_m) / (g[b].t_s - g[a].t_s);
  speed_mps = v.head<2>().norm();
  course_rad = std::atan2(v.y(), v.x());
  return true;
}

FixReferenceMetrics evaluate_against_fixes(const Trajectory& est, const Eigen::Vector3d& p_b_antenna_m,
                                           const FixReference& ref, const FixReferenceOptions& opts) {
  FixReferenceMetrics m;
  add_outage_drift(est, p_b_antenna_m, ref, m);
  m.gnss_residual_rms_m = gnss_residual_rms(est, p_b_antenna_m, ref.seen);
  add_heading_vs_course(est, ref.all_epochs, opts, m);
  if (ref.truth) add_truth(est, *ref.truth, m);
  return m;
}

}  // namespace winta::eval

// gnss_ins, baseline, winta_gil and its ablations: one event loop over the merged streams.
// Every IMU interval is integrated; a GNSS / LIO / ZUPT / output event inside an interval
// splits it so that the update happens at the measurement time (events within 1 us of an
// IMU epoch are applied at that epoch). Same initialization and ZUPTs for every method.
#include <algorithm>
#include <cmath>
#include <optional>

#include "core/rotation.h"
#include "estimator/ins/error_state_ekf.h"
#include "estimator/ins/nhc_update.h"
#include "estimator/methods/lio_pose_fusion.h"
#include "estimator/methods/lio_velocity_covariance.h"
#include "estimator/methods/methods_internal.h"
#include "estimator/winta/winta_gil.h"

namespace winta::est::detail {
namespace {

enum class EvType : int { Zupt = 0, Gnss = 1, Lio = 2, Output = 3, Nhc = 4 };  // order at equal times
struct Ev {
  double t_s;
  EvType type;
  std::size_t index;
};
constexpr double kEps = 1e-6;  // [s]

double status_scale(const EstimatorOptions& o, GnssStatus s) {
  switch (s) {
    case GnssStatus::Fix: return o.sigma_scale_fix;
    case GnssStatus::Float: return o.sigma_scale_float;
    case GnssStatus::Dgps: return o.sigma_scale_dgps;
    default: return o.sigma_scale_single;
  }
}

PoseSample pose_from(const ErrorStateEkf& ekf) {
  PoseSample p;
  const NavState& x = ekf.nav();
  p.t_s = x.t_s;
  p.p_n_m = x.p_n_m;
  p.v_n_mps = x.v_n_mps;
  p.q_n_b = x.q_n_b;
  p.has_attitude = true;
  p.has_covariance = true;
  p.cov_position_m2 = ekf.covariance().block<3, 3>(P_ID, P_ID);
  p.cov_attitude_rad2 = ekf.covariance().block<3, 3>(PHI_ID, PHI_ID);
  return p;
}

// The options of a WinTA-GIL method: the paper's (winta_gil), an ablation, or the consistent variant.
WintaOptions winta_options(MethodId id, const EstimatorOptions& o) {
  WintaOptions wo = o.winta;
  wo.method = to_string(id);
  if (id == MethodId::NoImuComp) wo.imu_compensation = false;
  if (id == MethodId::NoQualityFilter) wo.quality_filter = false;
  if (id == MethodId::HalfWeight) wo.injection_weight = 0.5;
  if (id == MethodId::WintaGilConsistent) {
    wo.discount_reused_gnss = o.winta_consistent.discount_reused_gnss;
    wo.informative_sigma_ratio = o.winta_consistent.informative_sigma_ratio;
    wo.geometric_sigma_floor = o.winta_consistent.geometric_sigma_floor;
  }
  return wo;
}

// The merged, time-ordered events of a run: ZUPTs over the static start, NHC pseudo-measurements,
// GNSS epochs, LIO outputs and the output grid (plus every GNSS epoch) from the filter start.
std::vector<Ev> fused_schedule(const EstimatorInput& in, const Initialization& init, const EstimatorOptions& o) {
  const double t0 = init.x0.t_s;
  const double t_first = in.imu.front().t_s - in.imu.front().dt_s;
  const double t_last = in.imu.back().t_s;
  std::vector<Ev> evs;
  if (o.zupt_static_start && init.static_start.found)
    for (double t = t0 + 1.0 / o.zupt_rate_hz; t <= init.static_start.t_end_s + kEps; t += 1.0 / o.zupt_rate_hz)
      evs.push_back({t, EvType::Zupt, 0});
  if (o.nhc_sigma_mps > 0.0) {
    const double t_nhc0 = init.static_start.found ? std::max(t0, init.static_start.t_end_s) : t0;
    for (double k = 1.0;; k += 1.0) {
      const double t = t_nhc0 + k / o.zupt_rate_hz;
      if (t > t_last + kEps) break;
      evs.push_back({t, EvType::Nhc, 0});
    }
  }
  std::vector<double> gnss_times;
  for (std::size_t i = 0; i < in.gnss.size(); ++i) {
    const double t = in.gnss[i].t_s;
    if (t < t_first || t > t_last) continue;
    evs.push_back({t, EvType::Gnss, i});
    if (t >= t0 - kEps) gnss_times.push_back(t);
  }
  for (std::size_t i = 0; i < in.lio.size(); ++i)
    if (in.lio[i].t_s >= t_first && in.lio[i].t_s <= t_last) evs.push_back({in.lio[i].t_s, EvType::Lio, i});
  {
    const double dt_out = 1.0 / o.output_rate_hz;
    for (double k = std::ceil((t0 - kEps) / dt_out);; k += 1.0) {
      const double t = k * dt_out;
      if (t > t_last + kEps) break;
      const bool at_gnss = std::any_of(gnss_times.begin(), gnss_times.end(),
                                       [&](double tg) { return std::abs(tg - t) < kEps; });
      if (!at_gnss) evs.push_back({t, EvType::Output, 0});
    }
    for (double tg : gnss_times) evs.push_back({tg, EvType::Output, 0});
  }
  // exact keys (a tolerance in the comparator would not be a strict weak ordering)
  std::stable_sort(evs.begin(), evs.end(), [](const Ev& a, const Ev& b) {
    if (a.t_s != b.t_s) return a.t_s < b.t_s;
    return static_cast<int>(a.type) < static_cast<int>(b.type);
  });

  return evs;
}

  // LIO velocity in l: as reported, or (replayed TUM trajectories carry none: all-zero
  // velocities) the central difference of the LIO positions
std::vector<Eigen::Vector3d> lio_velocities(const std::vector<OdometrySample>& lio) {
  std::vector<Eigen::Vector3d> v_lio(lio.size(), Eigen::Vector3d::Zero());
  const bool has_velocity =
      std::any_of(lio.begin(), lio.end(), [](const OdometrySample& l) { return l.v_l_mps.squaredNorm() > 0.0; });
  for (std::size_t j = 0; j < lio.size(); ++j) {
    if (has_velocity) { v_lio[j] = lio[j].v_l_mps; continue; }
    const std::size_t a = j > 0 ? j - 1 : j, b = j + 1 < lio.size() ? j + 1 : j;
    const double dt = lio[b].t_s - lio[a].t_s;
    if (dt > 0) v_lio[j] = (lio[b].p_l_m - lio[a].p_l_m) / dt;
  }
  return v_lio;
}


// What the event handlers share: the filter, the optional WinTA-GIL pipeline and LIO pose
// fusion, the result being built and the counters of the summary event.
struct FusedLoop {
  const EstimatorInput& in;
  const EstimatorOptions& o;
  const std::string& name;
  double t0;                      // filter start [s]
  bool use_lio;
  std::size_t first_gnss_index;   // the epoch the filter was initialized from
  const std::vector<Eigen::Vector3d>& v_lio;
  ErrorStateEkf& ekf;
  std::optional<WintaGil>& winta;
  std::optional<LioPoseFusion>& pose_fusion;
  MethodResult& r;
  bool reanchor = false;  // a WinTA-GIL heading was injected: fix the l->n transform anew
  double last_lio_update_t = -1e300;
  int n_gnss = 0, n_gnss_gated = 0, n_lio = 0, n_lio_gated = 0, n_lio_settling = 0, n_heading = 0;
};

// A LIO output: to WinTA-GIL, then a body-velocity update (or, with pose fusion, an anchor or a
// pose update) at most at lio_update_rate_hz.
void on_lio(FusedLoop& f, const Ev& ev) {
  const OdometrySample& l = f.in.lio[ev.index];
  // A settling LIO (after a start in motion) has not yet shown that its registrations agree with
  // its own prediction: its velocity and pose are no measurement for any method yet.
  if (f.o.lio_skip_settling && l.settling) {
    ++f.n_lio_settling;
    return;
  }
  if (f.winta) f.winta->add_lio(l);
  if (!f.use_lio || ev.t_s <= f.t0 + kEps) return;
  if (f.o.lio_skip_degenerate && l.degenerate) return;
  if (!f.v_lio[ev.index].allFinite() || !l.q_l_b.coeffs().allFinite()) return;
  if (ev.t_s - f.last_lio_update_t < 1.0 / f.o.lio_update_rate_hz - kEps) return;
  if (f.pose_fusion) {
    const double yaw_sigma = std::sqrt(f.ekf.covariance()(PHI_ID + 2, PHI_ID + 2));
    if (f.reanchor || (!f.pose_fusion->anchored() && yaw_sigma <= f.o.lio_pose.anchor_yaw_sigma_rad)) {
      f.pose_fusion->anchor(f.ekf.nav(), l);
      f.reanchor = false;
      f.r.events.push_back(make_event(ev.t_s, f.name, "lio_anchor", "l->n transform fixed from the filter pose"));
      f.last_lio_update_t = ev.t_s;
      return;
    }
    if (f.pose_fusion->anchored()) {
      if (f.pose_fusion->update(f.ekf, l).applied) ++f.n_lio;
      f.last_lio_update_t = ev.t_s;
      return;
    }
  }
  // body velocity from the LIO: v_b = R_l_b^T v_l does not depend on the yaw of l in n
  const Eigen::Vector3d v_b = l.q_l_b.conjugate() * f.v_lio[ev.index];
  // the LIO's velocity covariance rotated into b, floored at sigma^2 (lio_velocity_covariance.h)
  // after inflating it for the error's time correlation over the interval since the last update
  const double dt_upd = f.last_lio_update_t > -1e299 ? ev.t_s - f.last_lio_update_t : 1.0 / f.o.lio_update_rate_hz;
  const double infl = correlated_noise_inflation(dt_upd, f.o.lio_velocity_correlation_s);
  const Eigen::Matrix3d cov = f.o.lio_velocity_use_covariance
                                  ? lio_body_velocity_covariance(l, f.o.lio_velocity_sigma_mps, infl)
                                  : Eigen::Matrix3d::Identity() * std::pow(f.o.lio_velocity_sigma_mps, 2);
  const UpdateResult u = f.ekf.update_body_velocity(v_b, cov, f.o.lio_velocity_nis_gate);
  if (u.applied) {
    ++f.n_lio;
    f.last_lio_update_t = ev.t_s;
  } else {
    ++f.n_lio_gated;
  }
}

// A GNSS epoch: the position update (NIS-gated), then WinTA-GIL and its heading injection.
// Returns the filter's health problem after it, empty when healthy.
std::string on_gnss(FusedLoop& f, const Ev& ev, bool started) {
  const GnssSample& g = f.in.gnss[ev.index];
  const bool usable = static_cast<int>(g.status) >= static_cast<int>(f.o.min_update_status) &&
                      g.p_n_m.allFinite() && g.sigma_ned_m.allFinite();
  if (started && ev.index != f.first_gnss_index && usable) {
    GnssSample gu = g;
    gu.sigma_ned_m = (g.sigma_ned_m * status_scale(f.o, g.status)).cwiseMax(f.o.gnss_sigma_floor_m);
    const UpdateResult u = f.ekf.update_gnss_position(gu, f.in.mounting.p_b_antenna_m, 1.0, f.o.gnss_nis_gate);
    if (u.applied) {
      ++f.n_gnss;
    } else {
      ++f.n_gnss_gated;
      Event ge = make_event(g.t_s, f.name, "gnss_rejected", "NIS gate");
      ge.values["nis"] = u.nis;
      f.r.events.push_back(ge);
    }
  }
  if (f.winta) {
    FilterFeedback fb;
    fb.gyro_bias_b_rad_s = f.ekf.imu_errors().gyro_bias_b_rad_s;
    fb.yaw_sigma_rad = std::sqrt(f.ekf.covariance()(PHI_ID + 2, PHI_ID + 2));
    const std::optional<HeadingObservation> obs = f.winta->add_gnss(g, fb, &f.r.events);
    if (obs && started) {
      const double yaw_before = yaw_from_quat(f.ekf.nav().q_n_b);
      const double var_before = f.ekf.covariance()(PHI_ID + 2, PHI_ID + 2);
      const UpdateResult u = f.ekf.update_heading(obs->yaw_rad, obs->sigma_rad);
      Event he = make_event(g.t_s, f.name, "heading_update", u.applied ? "" : "not applied");
      he.values = {{"yaw_obs_deg", obs->yaw_rad * kRadToDeg},
                   {"yaw_before_deg", yaw_before * kRadToDeg},
                   {"innovation_deg", wrap_pi(obs->yaw_rad - yaw_before) * kRadToDeg},
                   {"sigma_obs_deg", obs->sigma_rad * kRadToDeg},
                   {"sigma_yaw_before_deg", std::sqrt(var_before) * kRadToDeg},
                   {"sigma_yaw_after_deg", std::sqrt(f.ekf.covariance()(PHI_ID + 2, PHI_ID + 2)) * kRadToDeg},
                   {"nis", u.nis}};
      f.r.events.push_back(he);
      if (u.applied) ++f.n_heading;
      if (u.applied && f.pose_fusion && f.pose_fusion->anchored()) f.reanchor = true;
    }
  }
  if (started) {
    const std::string h = f.ekf.health();
    if (!h.empty()) return h;
  }
  return "";
}

}  // namespace

MethodResult run_fused(MethodId id, const EstimatorInput& in, const EstimatorOptions& o) {
  const std::string name = to_string(id);
  MethodResult r;
  auto fail = [&](double t, const std::string& why) {
    r.failed = true;
    r.failure_reason = why + " (t = " + std::to_string(t) + " s)";
    return r;
  };
  if (in.imu.empty()) return fail(0.0, "no IMU data");
  const LocalNedFrame frame(in.origin);
  const Initialization init =
      initialize_navigation(frame, in.imu, in.gnss, in.mounting, in.heading_prior, o.init, o.ekf);
  if (!init.ok) return fail(0.0, "initialization: " + init.reason);
  ErrorStateEkf ekf(frame, o.ekf, init.x0, init.errors0, init.P0, in.gnss[init.first_gnss_index].status);
  {
    Event e = make_event(init.x0.t_s, name, "init", init.note);
    const Eigen::Vector3d rpy = euler_from_quat(init.x0.q_n_b) * kRadToDeg;
    e.values = {{"roll_deg", rpy.x()}, {"pitch_deg", rpy.y()}, {"yaw_deg", rpy.z()},
                {"yaw_sigma_deg", in.heading_prior.sigma_rad * kRadToDeg},
                {"static_s", init.static_start.t_end_s - init.static_start.t_begin_s},
                {"static_found", init.static_start.found ? 1.0 : 0.0}};
    r.events.push_back(e);
  }
  const bool use_lio = id != MethodId::GnssIns;
  std::optional<WintaGil> winta;
  if (uses_winta(id)) winta.emplace(winta_options(id, o), in.mounting);

  const double t0 = init.x0.t_s;
  const std::vector<Ev> evs = fused_schedule(in, init, o);

  const std::vector<Eigen::Vector3d> v_lio = lio_velocities(in.lio);

  // pose fusion (estimator.baseline.lio_fusion = pose): velocity updates until it is anchored
  std::optional<LioPoseFusion> pose_fusion;
  if (use_lio && o.lio_fusion == LioFusion::Pose) {
    LioPoseFusionOptions po = o.lio_pose;
    po.drift = {o.lio_drift_yaw_rad2_per_m, o.lio_drift_pos_h_m2_per_m, o.lio_drift_pos_v_m2_per_m,
                o.lio_drift_degenerate_factor, o.lio_drift_degenerate_scale_sigma};
    pose_fusion.emplace(po);
  }
  FusedLoop loop{in, o, name, t0, use_lio, init.first_gnss_index, v_lio, ekf, winta, pose_fusion, r};
  int n_zupt = 0, n_nhc = 0;
  std::size_t e = 0;
  for (const ImuSample& s : in.imu) {
    if (winta) winta->add_imu(s);
    ImuSample rem = s;  // the part of this interval not yet integrated
    const auto propagate_to = [&](double t_target) {
      const double t_now = ekf.nav().t_s;
      if (t_target <= t_now + kEps || rem.dt_s <= 0.0) return;
      if (rem.t_s - rem.dt_s < t_now - kEps) rem = split_imu(rem, t_now).second;  // before the filter start
      if (t_target >= rem.t_s - kEps) {
        ekf.propagate(rem);
        rem.dt_s = 0.0;
      } else {
        const auto [a, b] = split_imu(rem, t_target);
        ekf.propagate(a);
        rem = b;
      }
    };
    for (; e < evs.size() && evs[e].t_s <= s.t_s + kEps; ++e) {
      const Ev& ev = evs[e];
      const bool started = ev.t_s >= t0 - kEps;
      if (started) propagate_to(ev.t_s > s.t_s - kEps ? s.t_s : ev.t_s);
      switch (ev.type) {
        case EvType::Zupt:
          if (ekf.update_zero_velocity(o.zupt_sigma_mps).applied) ++n_zupt;
          break;
        case EvType::Nhc:
          if (started && update_nhc(ekf, o.nhc_sigma_mps).applied) ++n_nhc;
          break;
        case EvType::Lio:
          on_lio(loop, ev);
          break;
        case EvType::Gnss: {
          const std::string h = on_gnss(loop, ev, started);
          if (!h.empty()) return fail(ev.t_s, h);
          break;
        }
        case EvType::Output: {
          if (!started) break;
          const std::string h = ekf.health();
          if (!h.empty()) return fail(ev.t_s, h);
          const PoseSample p = pose_from(ekf);
          if (r.trajectory.samples.empty() || p.t_s > r.trajectory.samples.back().t_s + 0.5 * kEps)
            r.trajectory.samples.push_back(p);
          break;
        }
      }
    }
    if (s.t_s > t0 + kEps) propagate_to(s.t_s);
  }
  const std::string h = ekf.health();
  if (!h.empty()) return fail(ekf.nav().t_s, h);
  Event sum = make_event(ekf.nav().t_s, name, "summary");
  sum.values = {{"gnss_updates", loop.n_gnss}, {"gnss_rejected", loop.n_gnss_gated}, {"lio_updates", loop.n_lio},
                {"lio_rejected", loop.n_lio_gated}, {"lio_settling_skipped", loop.n_lio_settling},
                {"zupt_updates", n_zupt}, {"heading_updates", loop.n_heading},
                {"gyro_bias_x_deg_h", ekf.imu_errors().gyro_bias_b_rad_s.x() * kRadToDeg * 3600.0},
                {"gyro_bias_y_deg_h", ekf.imu_errors().gyro_bias_b_rad_s.y() * kRadToDeg * 3600.0},
                {"gyro_bias_z_deg_h", ekf.imu_errors().gyro_bias_b_rad_s.z() * kRadToDeg * 3600.0}};
  if (o.nhc_sigma_mps > 0.0) sum.values["nhc_updates"] = n_nhc;  // absent when off: outputs unchanged
  r.events.push_back(sum);
  if (winta) r.winta = winta->decisions();
  return r;
}

}  // namespace winta::est::detail

#include "estimator/ins/static_detector.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/rotation.h"

namespace winta::est {
namespace {

constexpr double kGravityNominal = 9.80;  // [m/s^2]; the |f| test tolerates static_accel_dev_max_mps2

struct Rates {
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
};
Rates rates_of(const ImuSample& s) {
  Rates r;
  if (s.dt_s > 0) { r.f = s.dvel_b_mps / s.dt_s; r.w = s.dtheta_b_rad / s.dt_s; }
  return r;
}

// Mean specific force and rate of the first `end` samples (the candidate standstill), and its length.
struct ImuMeans {
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
  double T = 0.0;
};
ImuMeans imu_means(const std::vector<ImuSample>& imu, std::size_t end) {
  ImuMeans m;
  for (std::size_t k = 0; k < end; ++k) { m.f += imu[k].dvel_b_mps; m.w += imu[k].dtheta_b_rad; m.T += imu[k].dt_s; }
  if (m.T > 0) { m.f /= m.T; m.w /= m.T; }
  return m;
}

// Running sums over a sliding window of IMU samples.
struct WindowSums {
  Eigen::Vector3d dtheta = Eigen::Vector3d::Zero(), dvel = Eigen::Vector3d::Zero();
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), f2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d w = Eigen::Vector3d::Zero(), w2 = Eigen::Vector3d::Zero();
  double fn = 0.0, fn2 = 0.0, dt = 0.0;
  double n = 0.0;
  void add(const ImuSample& s, double sign) {
    if (!(s.dt_s > 0)) return;
    const Rates r = rates_of(s);
    const double fnorm = r.f.norm();
    dtheta += sign * s.dtheta_b_rad; dvel += sign * s.dvel_b_mps; dt += sign * s.dt_s;
    f += sign * r.f; f2 += sign * r.f.cwiseAbs2(); w += sign * r.w; w2 += sign * r.w.cwiseAbs2();
    fn += sign * fnorm; fn2 += sign * fnorm * fnorm; n += sign;
  }
  static double std_of(double sum, double sum2, double n) { return std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n))); }
  double max_axis_std(const Eigen::Vector3d& s, const Eigen::Vector3d& s2) const {
    double m = 0.0;
    for (int i = 0; i < 3; ++i) m = std::max(m, std_of(s[i], s2[i], n));
    return m;
  }
};

// What the GNSS epochs inside the IMU's static span say (math.md, "Initialization" 1). An epoch
// disproves the standstill if the antenna moved beyond its tolerance; it confirms it only if it
// also rules out the one motion the IMU cannot tell from a standstill: a level vehicle
// accelerating from rest with the horizontal specific force a_alt, whose displacement from
// t_begin is a_alt t^2 / 2 (or if that motion would tilt the levelling by less than the
// ambiguity tolerance).
struct GnssVerdict {
  bool checked = false;       // at least one usable epoch in the span
  double t_moved_s = std::numeric_limits<double>::infinity();  // first epoch that disproved it
  double t_confirmed_s = -std::numeric_limits<double>::infinity();  // last epoch that confirmed it
};

GnssVerdict gnss_verdict(const std::vector<GnssSample>& gnss, double t_begin_s, double t_max_s, double a_alt_mps2,
                         const InitOptions& o) {
  GnssVerdict v;
  const GnssSample* ref = nullptr;
  const bool harmless = std::atan2(a_alt_mps2, kGravityNominal) < o.static_tilt_ambiguity_deg * kDegToRad;
  for (const auto& g : gnss) {
    if (g.status == GnssStatus::None || !g.p_n_m.allFinite() || !g.sigma_ned_m.allFinite()) continue;
    if (g.t_s > t_max_s) break;
    v.checked = true;
    if (!ref) { ref = &g; continue; }
    const double s_ref = std::max(ref->sigma_ned_m.x(), ref->sigma_ned_m.y());
    const double s_g = std::max(g.sigma_ned_m.x(), g.sigma_ned_m.y());
    const double tol = std::max(o.static_gnss_motion_floor_m, o.static_gnss_sigma_factor * std::hypot(s_ref, s_g));
    const double d = (g.p_n_m - ref->p_n_m).head<2>().norm();
    if (d > tol) { v.t_moved_s = g.t_s; return v; }
    const double t1 = g.t_s - t_begin_s, t0 = ref->t_s - t_begin_s;
    const double d_motion = 0.5 * a_alt_mps2 * (t1 * t1 - t0 * t0);
    if (harmless || std::abs(d - d_motion) > tol) v.t_confirmed_s = g.t_s;
  }
  return v;
}

}  // namespace

std::size_t refine_motion_onset(const std::vector<ImuSample>& imu, std::size_t from, std::size_t to,
                                const Eigen::Vector3d& f_ref, const Eigen::Vector3d& w_ref, double sigma_f,
                                double sigma_w, const InitOptions& o) {
  constexpr std::size_t kConfirm = 10;  // samples whose mean must confirm an outlier
  auto z = [&](const Rates& r) {
    return std::max((r.f - f_ref).norm() / sigma_f, (r.w - w_ref).norm() / sigma_w);
  };
  for (std::size_t m = from; m <= to && m < imu.size(); ++m) {
    if (!(imu[m].dt_s > 0) || z(rates_of(imu[m])) <= o.static_onset_sigma) continue;
    Rates mean;
    std::size_t n = 0;
    for (std::size_t j = m; j < imu.size() && n < kConfirm; ++j, ++n) {
      const Rates r = rates_of(imu[j]);
      mean.f += r.f; mean.w += r.w;
    }
    mean.f /= static_cast<double>(n); mean.w /= static_cast<double>(n);
    if (z(mean) * std::sqrt(static_cast<double>(n)) > o.static_onset_sigma) return m;
  }
  return to + 1;
}

StaticStart detect_static_start(const std::vector<ImuSample>& imu, const std::vector<GnssSample>& gnss,
                                const InitOptions& o, const ImuWhiteNoise& noise) {
  StaticStart st;
  if (imu.empty()) return st;
  st.t_begin_s = imu.front().t_s - imu.front().dt_s;
  const double dt_nom = imu.front().dt_s > 0 ? imu.front().dt_s : 0.01;
  const double sigma_f = std::max(noise.accel_vrw_mps_sqrt_s / std::sqrt(dt_nom), 1e-6);
  const double sigma_w = std::max(noise.gyro_arw_rad_sqrt_s / std::sqrt(dt_nom), 1e-9);
  const double f_std_max = std::max(o.static_noise_ratio * sigma_f, o.static_accel_noise_floor_mps2);
  const double w_std_max = std::max(o.static_noise_ratio * sigma_w, o.static_gyro_noise_floor_rad_s);

  // 1. IMU: slide a window; the first window that fails ends the static part at its start
  std::size_t end = imu.size(), fail_k = imu.size();
  st.end_reason = "end_of_data";
  std::size_t w0 = 0;
  WindowSums sums;
  Eigen::Vector3d f_ref = Eigen::Vector3d::Zero();
  bool have_ref = false;
  for (std::size_t k = 0; k < imu.size(); ++k) {
    sums.add(imu[k], +1.0);
    while (w0 < k && imu[k].t_s - imu[w0].t_s >= o.static_window_s) sums.add(imu[w0++], -1.0);
    if (imu[k].t_s - st.t_begin_s < o.static_window_s || sums.n < 2) continue;  // window not full yet
    const double mean_fn = sums.fn / sums.n;
    // a pure forward acceleration from rest barely changes |f| (9.80 -> 9.85 m/s^2 at 1 m/s^2):
    // also compare the window-mean specific-force vector with the first window's
    const Eigen::Vector3d mean_f = sums.dvel / sums.dt;
    if (!have_ref) { f_ref = mean_f; have_ref = true; }
    const bool still = (sums.dtheta / sums.dt).norm() < o.static_gyro_max_rad_s &&
                       (mean_f - f_ref).norm() < o.static_accel_change_max_mps2 &&
                       WindowSums::std_of(sums.fn, sums.fn2, sums.n) < o.static_accel_std_max_mps2 &&
                       std::abs(mean_fn - kGravityNominal) < o.static_accel_dev_max_mps2 &&
                       sums.max_axis_std(sums.f, sums.f2) < f_std_max &&
                       sums.max_axis_std(sums.w, sums.w2) < w_std_max;
    if (!still) { end = w0; fail_k = k; st.end_reason = "imu"; break; }
  }
  // 2. the onset inside the failing window, to the sample, against the static part's own mean
  if (st.end_reason == "imu" && end > 0) {
    const ImuMeans m = imu_means(imu, end);
    if (m.T > 0) end = refine_motion_onset(imu, end, fail_k, m.f, m.w, std::max(sigma_f, f_std_max / o.static_noise_ratio),
                                           std::max(sigma_w, w_std_max / o.static_noise_ratio), o);
  }
  // 3. GNSS must not contradict it and, where it can, must confirm it
  const double t_imu_end = end > 0 ? imu[end - 1].t_s : st.t_begin_s;
  const GnssVerdict gv = gnss_verdict(gnss, st.t_begin_s, t_imu_end, imu_means(imu, end).f.head<2>().norm(), o);
  st.gnss_checked = gv.checked;
  double limit = std::numeric_limits<double>::infinity();
  if (gv.t_moved_s <= t_imu_end) {  // the IMU missed motion the antenna shows
    limit = gv.t_confirmed_s;
    st.end_reason = std::isinf(limit) ? "gnss_unconfirmed" : "gnss";
  } else if (gv.checked && std::isinf(gv.t_confirmed_s)) {  // GNSS too coarse to tell
    limit = gv.t_confirmed_s;
    st.end_reason = "gnss_ambiguous";
  }
  if (limit < t_imu_end) {
    std::size_t k = 0;
    while (k < end && imu[k].t_s <= limit + 1e-9) ++k;
    end = k;
  }
  const ImuMeans m = imu_means(imu, end);
  st.num_samples = static_cast<int>(end);
  st.t_end_s = end > 0 ? imu[end - 1].t_s : st.t_begin_s;
  st.mean_omega_b_rad_s = m.w;
  st.mean_f_b_mps2 = m.f;
  st.found = m.T > 0 && (st.t_end_s - st.t_begin_s) >= o.min_static_s;
  return st;
}

}  // namespace winta::est

#include "sim/gnss/gnss_generator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "core/random.h"
#include "core/rotation.h"
#include "sim/gnss/false_fix.h"
#include "sim/gnss/gnss_state_chain.h"

namespace winta::sim {
namespace {

Eigen::Vector3d normal3(Rng& rng) {
  const double x = rng.normal(), y = rng.normal(), z = rng.normal();
  return {x, y, z};
}

// Index of the error process of a (non-None) state: Single 0, Dgps 1, Float 2, Fix 3.
int process_index(GnssStatus s) { return std::max(0, static_cast<int>(s) - 1); }

constexpr std::array<GnssStatus, 4> kStates = {GnssStatus::Single, GnssStatus::Dgps, GnssStatus::Float, GnssStatus::Fix};

struct Scale {
  double h = 1.0, v = 1.0;  // multipliers of the nominal horizontal / vertical sigma
};

// DOP and baseline-length (ppm) scaling of a state's nominal sigma.
Scale sigma_scale(const GnssStateError& e, double dop_scale, double baseline_m) {
  Scale s;
  s.h = dop_scale * (1.0 + e.ppm * 1e-6 * baseline_m / e.total_h_m());
  s.v = dop_scale * (1.0 + e.ppm * 1e-6 * baseline_m / e.total_v_m());
  return s;
}

}  // namespace

GnssResult generate_gnss(const TruthTrajectory& truth, const Mounting& mounting, const LocalNedFrame& frame,
                         const GnssOptions& o, const RayOccludedFn& occluded, std::uint64_t run_seed) {
  const auto errors = o.validate();
  if (!errors.empty()) {
    std::string msg = "GnssOptions invalid:";
    for (const auto& e : errors) msg += " " + e + ";";
    throw std::runtime_error(msg);
  }
  if (truth.empty()) throw std::runtime_error("generate_gnss: empty truth");

  Rng rng(run_seed, RandomStream::Gnss);
  ConstellationParams cp;
  cp.num_satellites = o.num_satellites;
  cp.num_planes = o.num_orbit_planes;
  cp.inclination_deg = o.orbit_inclination_deg;
  cp.period_s = o.sat_period_s;
  const SyntheticConstellation sky(cp, frame.origin(), run_seed);
  SolutionStateChain chain(o);
  FalseFixProcess false_fix(o, run_seed);
  const double dt = 1.0 / o.rate_hz;
  const double mask_rad = o.elevation_mask_deg * kDegToRad;

  // Unit-variance Gauss-Markov states, one per solution state and axis, started stationary
  // and run every epoch so each state's error is continuous while it lasts.
  std::array<Eigen::Vector3d, 4> z;
  for (auto& v : z) v = normal3(rng);
  std::array<double, 4> phi;
  for (int i = 0; i < 4; ++i) phi[i] = std::exp(-dt / o.error_of(kStates[i]).gm_tau_s);

  double burst_end_s = -1e300;  // random multipath burst currently active until this time
  Eigen::Vector3d burst_bias = Eigen::Vector3d::Zero();

  GnssResult out;
  const long long k0 = static_cast<long long>(std::ceil(truth.t_begin() * o.rate_hz - 1e-9));
  const long long k1 = static_cast<long long>(std::floor(truth.t_end() * o.rate_hz + 1e-9));
  for (long long k = k0; k <= k1; ++k) {
    const double t = static_cast<double>(k) / o.rate_hz;
    const TruthSample s = truth.interpolate(t);
    const Eigen::Vector3d p_ant_n = s.p_n_m + s.q_n_b * mounting.p_b_antenna_m;
    const SkyView view = sky_view(sky, t, enu_from_ned(p_ant_n), mask_rad, occluded);

    GnssEpochTrace tr;
    tr.t_s = t;
    tr.visible_sats = view.visible;
    tr.above_mask_sats = view.above_mask;
    tr.pdop = view.pdop;
    for (const auto& w : o.outages)
      if (t >= w.start_s - 1e-9 && t < w.start_s + w.duration_s - 1e-9) tr.outage = true;

    // every epoch draws the same numbers, whatever happens, so the stream stays aligned
    const double jitter_u = rng.uniform();
    const Eigen::Vector3d n_white = normal3(rng);
    for (int i = 0; i < 4; ++i) z[i] = phi[i] * z[i] + std::sqrt(1.0 - phi[i] * phi[i]) * normal3(rng);
    const double u_burst = rng.uniform(), u_dur = rng.uniform(), u_dir = rng.uniform(), u_mag = rng.uniform();
    const double n_bias_v = rng.normal();

    const GnssStatus cap = environment_cap(o, view.visible, view.pdop);
    const GnssStatus state = chain.update(t, cap, tr.outage, jitter_u);
    tr.chain_status = state;
    tr.status = state;
    const FalseFixEpoch ff = false_fix.step(t, dt, state == GnssStatus::Fix);

    // multipath: a Poisson burst process, more frequent the more of the sky is blocked
    const double blocked = view.above_mask > 0 ? static_cast<double>(view.above_mask - view.visible) / view.above_mask : 0.0;
    const double rate_per_s = o.multipath_rate_per_min / 60.0 * (1.0 + o.multipath_occlusion_gain * blocked);
    if (t >= burst_end_s && state != GnssStatus::None && u_burst < 1.0 - std::exp(-rate_per_s * dt)) {
      burst_end_s = t + o.multipath_duration_min_s + u_dur * (o.multipath_duration_max_s - o.multipath_duration_min_s);
      const double mag = o.multipath_bias_h_m * (0.5 + u_mag), az = 2.0 * kPi * u_dir;
      burst_bias = Eigen::Vector3d(mag * std::cos(az), mag * std::sin(az), o.multipath_bias_v_m * n_bias_v);
    }
    Eigen::Vector3d bias = Eigen::Vector3d::Zero();
    bool multipath = false;
    if (t < burst_end_s) {
      multipath = true;
      bias += burst_bias;
    }
    for (const auto& b : o.multipath_scheduled) {
      if (t >= b.start_s - 1e-9 && t < b.start_s + b.duration_s - 1e-9) {
        multipath = true;
        bias += b.bias_ned_m;
      }
    }
    if (state == GnssStatus::None) {
      out.trace.push_back(tr);
      continue;
    }

    // state-specific error: GM + white, scaled by DOP and baseline length
    const GnssStateError& e = o.error_of(state);
    const double dop_scale = std::max(1.0, view.pdop / o.pdop_nominal);
    const double baseline_m = (p_ant_n - o.base_n_m).norm();
    const Scale sc = sigma_scale(e, dop_scale, baseline_m);
    const Eigen::Vector3d& zi = z[process_index(state)];
    Eigen::Vector3d err(sc.h * (e.gm_h_m * zi.x() + e.white_h_m * n_white.x()),
                        sc.h * (e.gm_h_m * zi.y() + e.white_h_m * n_white.y()),
                        sc.v * (e.gm_v_m * zi.z() + e.white_v_m * n_white.z()));
    tr.true_sigma_ned_m = Eigen::Vector3d(sc.h * e.total_h_m(), sc.h * e.total_h_m(), sc.v * e.total_v_m());
    Eigen::Vector3d sigma_reported = tr.true_sigma_ned_m;  // honest
    if (multipath) {
      // a wrong fix: flagged FIX, reporting FIX-sized (optionally optimistic) sigma
      err += bias;
      tr.status = GnssStatus::Fix;
      const Scale sf = sigma_scale(o.fix, dop_scale, baseline_m);
      sigma_reported = o.sigma_optimism *
                       Eigen::Vector3d(sf.h * o.fix.total_h_m(), sf.h * o.fix.total_h_m(), sf.v * o.fix.total_v_m());
    }
    if (ff.active) err += ff.error_ned_m;  // flagged FIX with the FIX sigma: the chain is at FIX
    tr.multipath = multipath;
    tr.false_fix = ff.active;
    tr.error_ned_m = err;
    tr.has_sample = true;

    GnssSample g;
    g.t_s = t;
    g.p_n_m = p_ant_n + err;
    const Geodetic geo = frame.to_geodetic(g.p_n_m);
    g.lat_rad = geo.lat_rad;
    g.lon_rad = geo.lon_rad;
    g.h_m = geo.h_m;
    g.sigma_ned_m = sigma_reported;
    g.status = tr.status;
    g.num_sats = view.visible;
    out.samples.push_back(g);
    out.trace.push_back(tr);
  }
  return out;
}

}  // namespace winta::sim

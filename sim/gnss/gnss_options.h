#pragma once
// RTK GNSS receiver simulation options: solution-state chain, per-state error processes,
// reported sigma, multipath bursts, scheduled outages and the synthetic constellation.
//
// Per-state error (per axis, N and E each use the horizontal figures, D the vertical):
//   e = white(sigma_white) + GM(sigma_gm, tau) [+ baseline ppm, scaled into both],
//   all scaled by dop_scale = max(1, PDOP / pdop_nominal).
// NovAtel OEM7 (RTK 1 cm + 1 ppm horizontal RMS, DGPS 0.4 m, single 1.2 m) quotes horizontal
// RMS; we use the figure per horizontal axis, which is conservative by sqrt(2).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/gnss_sample.h"
#include "core/time_window.h"

namespace winta::sim {

// Receiver time the outage starts and its length [s]; no solution (NONE) inside
// [start, start + duration).
using GnssOutage = ScheduledOutage;

// Error process of one solution state.
struct GnssStateError {
  double white_h_m = 0.0;   // white noise 1-sigma per horizontal axis [m]
  double white_v_m = 0.0;   // white noise 1-sigma, vertical [m]
  double gm_h_m = 0.0;      // Gauss-Markov 1-sigma per horizontal axis [m]
  double gm_v_m = 0.0;      // Gauss-Markov 1-sigma, vertical [m]
  double gm_tau_s = 60.0;   // GM correlation time [s]
  double ppm = 0.0;         // baseline-dependent part [1e-6 of the distance to the base]
  double total_h_m() const;  // sqrt(white^2 + gm^2), horizontal, without ppm / DOP
  double total_v_m() const;
};

// Environment requirements of one state: it is available when at least min_sats satellites
// are visible and PDOP <= max_pdop.
struct GnssStateRequirement {
  int min_sats = 4;        // [-]
  double max_pdop = 99.0;  // [-]
};

struct GnssMultipathBurst {
  double start_s = 0.0;                                 // [s]
  double duration_s = 0.0;                              // [s]
  Eigen::Vector3d bias_ned_m = Eigen::Vector3d::Zero();  // position bias during the burst [m]
};

struct GnssOptions {
  double rate_hz = 1.0;  // solution rate [Hz]: 1 default; 5 or 10
  std::vector<GnssOutage> outages;  // scheduled outages (force NONE)

  // per-state error processes, index by GnssStatus (Single, Dgps, Float, Fix)
  GnssStateError fix{0.007, 0.014, 0.007, 0.014, 60.0, 1.0};     // ~1 cm + 1 ppm h, ~2 cm v
  GnssStateError flt{0.08, 0.12, 0.20, 0.30, 120.0, 1.0};        // decimetres
  GnssStateError dgps{0.15, 0.25, 0.37, 0.60, 60.0, 0.0};        // ~0.4 m h
  GnssStateError single{0.35, 0.60, 1.15, 2.0, 300.0, 0.0};      // ~1.2 m h
  Eigen::Vector3d base_n_m = Eigen::Vector3d::Zero();  // RTK/DGPS base station in n (ppm) [m]
  double pdop_nominal = 2.0;  // PDOP at which the sigmas above hold; worse PDOP scales up [-]

  // solution-state chain
  GnssStateRequirement req_fix{6, 4.0};     // to hold a fixed solution
  GnssStateRequirement req_float{5, 6.0};   // float
  GnssStateRequirement req_dgps{4, 10.0};   // DGPS
  GnssStateRequirement req_single{4, 99.0};  // single point; fewer sats -> NONE
  bool dgps_available = true;   // whether the chain climbs through DGPS (else Single -> Float)
  bool start_converged = true;  // receiver was running before t_begin: first epoch already at
                                // the environment's best state (false: climbs from NONE)
  double dwell_single_s = 2.0;  // time in SINGLE before climbing [s]
  double dwell_dgps_s = 3.0;    // time in DGPS before climbing [s]
  double dwell_float_s = 10.0;  // time in FLOAT before the ambiguities fix (time to fix) [s]
  double dwell_jitter = 0.3;    // each dwell is scaled by U(1 - j, 1 + j) per occurrence [-]

  // reported sigma
  double sigma_optimism = 1.0;  // reported / nominal sigma during multipath (< 1: optimistic)

  // multipath bursts (biased epochs flagged FIX with small reported sigma)
  double multipath_rate_per_min = 0.0;     // Poisson rate of random bursts in open sky [1/min]
  double multipath_occlusion_gain = 3.0;   // rate *= 1 + gain * (fraction of sats blocked) [-]
  double multipath_duration_min_s = 2.0;   // random burst duration U(min, max) [s]
  double multipath_duration_max_s = 8.0;
  double multipath_bias_h_m = 0.5;         // random burst horizontal bias magnitude [m]
  double multipath_bias_v_m = 0.8;         // random burst vertical bias 1-sigma [m]
  std::vector<GnssMultipathBurst> multipath_scheduled;  // explicit bursts (in addition)

  // RTK false fixes (wrong integer ambiguities, sim/gnss/false_fix.h): while the receiver holds
  // a correct FIX, one starts with this hazard rate and then, flagged FIX with the FIX sigma,
  // carries a constant error of the given magnitude for the given time (or until FIX is lost).
  double false_fix_rate_per_hour = 0.0;  // onsets per hour of correct FIX; 0 = off [1/h]
  double false_fix_error_m = 0.5;        // magnitude of the position error [m]
  double false_fix_duration_s = 30.0;    // how long a false fix lasts [s]

  // synthetic constellation
  int num_satellites = 48;          // satellites in the sky model (multi-GNSS-like shell) [-]
  int num_orbit_planes = 8;          // evenly spaced orbital planes (GPS 6, Galileo 3) [-]
  double orbit_inclination_deg = 55.0;  // plane inclination (GPS 55, Galileo 56) [deg]
  double elevation_mask_deg = 10.0;  // below this a satellite is not used [deg]
  double sat_period_s = 43082.0;     // orbital period (GPS: half a sidereal day) [s]

  std::vector<std::string> validate() const;
  const GnssStateError& error_of(GnssStatus s) const;  // Single/Dgps/Float/Fix (None -> single)
};

}  // namespace winta::sim

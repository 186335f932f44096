#pragma once
// RTK GNSS receiver simulation: truth + lever arm -> solution epochs with a state chain driven
// by sky occlusion and outages, state-specific Gauss-Markov + white errors, reported sigma and
// multipath bursts and RTK false fixes. Randomness: Rng(run_seed, RandomStream::Gnss) for errors /
// chain / bursts, Rng(run_seed, RandomStream::GnssConstellation) for the satellite geometry,
// Rng(run_seed, RandomStream::GnssFalseFix) for the false fixes.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/geodesy.h"
#include "core/gnss_sample.h"
#include "core/mounting.h"
#include "core/truth.h"
#include "sim/gnss/constellation.h"
#include "sim/gnss/gnss_options.h"

namespace winta::sim {

// Diagnostics of one epoch (every epoch, also those without a solution).
struct GnssEpochTrace {
  double t_s = 0.0;
  GnssStatus status = GnssStatus::None;        // reported state (Fix during a multipath burst)
  GnssStatus chain_status = GnssStatus::None;  // state of the chain (what the sky allows)
  int visible_sats = 0;                        // above the mask and not occluded
  int above_mask_sats = 0;
  double pdop = 99.0;
  Eigen::Vector3d error_ned_m = Eigen::Vector3d::Zero();  // reported minus true antenna position
  Eigen::Vector3d true_sigma_ned_m = Eigen::Vector3d::Zero();  // sigma of the non-burst error
  bool multipath = false;  // inside a multipath burst (biased, flagged Fix)
  bool false_fix = false;  // carries an RTK false fix (false_fix.h): flagged Fix, biased
  bool outage = false;     // inside a scheduled outage
  bool has_sample = false;  // a GnssSample was emitted
};

struct GnssResult {
  std::vector<GnssSample> samples;     // epochs with a solution (NONE epochs omitted)
  std::vector<GnssEpochTrace> trace;   // every epoch
};

// Antenna position = p_n + C_n_b p_b_antenna (truth interpolated at each epoch). Epochs at
// t = k / rate_hz within [truth.t_begin(), truth.t_end()]. Throws std::runtime_error on invalid
// options or an empty truth.
GnssResult generate_gnss(const TruthTrajectory& truth, const Mounting& mounting, const LocalNedFrame& frame,
                         const GnssOptions& options, const RayOccludedFn& occluded, std::uint64_t run_seed);

}  // namespace winta::sim

#pragma once
// RTK false fixes: the ambiguity search of the receiver settles on a wrong integer set, the
// solution is flagged FIX and reports the FIX-sized (cm) sigma, but the position is off by a
// nearly constant decimetre-to-metre vector until the ambiguities are reset.
//
// Model (GnssOptions::false_fix_*):
//   - onsets: a Poisson process with rate false_fix_rate_per_hour per hour of *correct* FIX
//     time. At each epoch that holds a correct FIX one starts with probability
//     1 - exp(-rate * dt), so the count over a run is Poisson with mean rate * (correct FIX time);
//   - error: false_fix_error_m in a random direction, azimuth U(0, 2 pi), elevation U(-30, 30)
//     deg (horizontal-dominant: the horizontal part is at least cos 30 = 87 % of it), constant
//     while it lasts;
//   - end: false_fix_duration_s after the onset, or earlier when the receiver loses FIX (a new
//     FIX is a new ambiguity resolution).
// Randomness: Rng(run_seed, RandomStream::GnssFalseFix), its own stream, so the other GNSS
// errors are the same numbers with false fixes on or off; with the rate 0 nothing is drawn.
#include <Eigen/Core>
#include <cstdint>

#include "core/random.h"
#include "sim/gnss/gnss_options.h"

namespace winta::sim {

// The error vector (NED) of a false fix of magnitude `magnitude_m`, from two uniforms in [0, 1):
// azimuth 2 pi u_az from north, elevation (2 u_el - 1) * 30 deg (positive up, i.e. -D).
Eigen::Vector3d false_fix_error_ned(double magnitude_m, double u_az, double u_el);

struct FalseFixEpoch {
  bool active = false;                                   // this epoch carries a false fix
  bool onset = false;                                    // ... which started at this epoch
  Eigen::Vector3d error_ned_m = Eigen::Vector3d::Zero();  // its position error [m]
};

class FalseFixProcess {
 public:
  FalseFixProcess(const GnssOptions& options, std::uint64_t run_seed);

  // One epoch at t_s (epoch spacing dt_s); fix_held: the solution-state chain is at FIX.
  FalseFixEpoch step(double t_s, double dt_s, bool fix_held);

  int onsets() const { return onsets_; }
  double correct_fix_time_s() const { return correct_fix_s_; }  // exposure of the onset process [s]

 private:
  double rate_per_s_, magnitude_m_, duration_s_;
  Rng rng_;
  bool active_ = false;
  double end_s_ = 0.0;
  Eigen::Vector3d error_ = Eigen::Vector3d::Zero();
  int onsets_ = 0;
  double correct_fix_s_ = 0.0;
};

}  // namespace winta::sim

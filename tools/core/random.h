#pragma once
// Reproducible randomness. Every random stream of a run (IMU noise, GNSS errors, LiDAR noise,
// world layout, initial heading, Monte-Carlo draws, ...) gets its own PCG64 generator whose
// seed derives from (master seed, run index, stream) by derive_seed(). Changing how many
// numbers one stream draws never changes another stream. The samplers are our own, so the
// numbers are identical across standard libraries (std::normal_distribution is not).
#include <cmath>
#include <cstdint>
#include <pcg_random.hpp>

namespace winta {

// Stable stream identifiers. Never renumber: seeds of stored results depend on them.
enum class RandomStream : std::uint64_t {
  World = 1,
  Imu = 2,
  Gnss = 3,
  Lidar = 4,
  InitialHeading = 5,
  MonteCarlo = 6,
  Vehicle = 7,
  GnssConstellation = 8,
  Estimator = 9,
  ImuClock = 10,      // IMU stamp jitter (sim/timing)
  GnssFalseFix = 11,  // RTK wrong-ambiguity fixes (sim/gnss/false_fix.h)
  ImuVibration = 12,    // engine phases and road-resonance noise (sim/imu/vibration.h)
  DynamicObjects = 13,  // generated crowd of moving objects (sim/world/dynamic_crowd.h)
};

// SplitMix64 finaliser: a bijective 64-bit mixer.
std::uint64_t mix64(std::uint64_t x);

// Seed of run `run_index` in a batch with master seed `master`: mix(mix(master) ^ mix(index)).
std::uint64_t derive_run_seed(std::uint64_t master, std::uint64_t run_index);
// Seed of one stream of a run (optionally a sub-index, e.g. the scan number for LiDAR noise).
std::uint64_t derive_stream_seed(std::uint64_t run_seed, RandomStream stream, std::uint64_t sub = 0);

class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  Rng(std::uint64_t run_seed, RandomStream stream, std::uint64_t sub = 0)
      : Rng(derive_stream_seed(run_seed, stream, sub)) {}

  // uniform() and normal() are defined here so that they inline: the LiDAR simulator draws
  // three of them per ray (12 M per default run), and the call overhead showed in profiles.
  std::uint64_t next_u64() { return engine_(); }
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1), 53 random bits
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }  // [lo, hi)
  int uniform_int(int lo, int hi);               // inclusive range, unbiased
  double normal();                               // N(0,1), Marsaglia polar method (see below)
  // Advances the stream exactly as normal() would, without computing the value (a caller that
  // must keep its draws aligned but does not need this one: the LiDAR's missed rays). The spare
  // of a fresh pair is left pending and computed only if a later normal() asks for it.
  double normal(double mean, double sigma) { return mean + sigma * normal(); }
  bool bernoulli(double p) { return uniform() < p; }
  void skip_normal();

 private:
  // The polar method's rejection step: a uniform point (u, v) in the unit disc, s = u^2 + v^2 > 0.
  void draw_disc_point(double* u, double* v, double* s) {
    do {
      *u = 2.0 * uniform() - 1.0;
      *v = 2.0 * uniform() - 1.0;
      *s = *u * *u + *v * *v;
    } while (*s >= 1.0 || *s == 0.0);
  }
  pcg64 engine_;
  bool has_spare_ = false;
  bool spare_pending_ = false;  // spare_ not yet computed: it is v * f(s) of the stored pair
  double spare_ = 0.0;
  double pending_v_ = 0.0, pending_s_ = 0.0;
};

// Marsaglia's polar method: pairs of N(0,1) from uniform points in the unit disc; the second of a
// pair is kept for the next call.
inline double Rng::normal() {
  if (has_spare_) {
    has_spare_ = false;
    if (spare_pending_) {
      spare_pending_ = false;
      return pending_v_ * std::sqrt(-2.0 * std::log(pending_s_) / pending_s_);
    }
    return spare_;
  }
  double u, v, s;
  draw_disc_point(&u, &v, &s);
  const double f = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * f;
  has_spare_ = true;
  return u * f;
}

inline void Rng::skip_normal() {
  if (has_spare_) {
    has_spare_ = false;
    spare_pending_ = false;
    return;
  }
  double u, v, s;
  draw_disc_point(&u, &v, &s);
  pending_v_ = v;
  pending_s_ = s;
  spare_pending_ = true;
  has_spare_ = true;
}

}  // namespace winta

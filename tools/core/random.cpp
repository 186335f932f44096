#include "core/random.h"

#include <cmath>

namespace winta {

std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t derive_run_seed(std::uint64_t master, std::uint64_t run_index) {
  return mix64(mix64(master) ^ mix64(run_index + 0x51ed270b27e1f5a3ULL));
}

std::uint64_t derive_stream_seed(std::uint64_t run_seed, RandomStream stream, std::uint64_t sub) {
  return mix64(mix64(run_seed ^ mix64(static_cast<std::uint64_t>(stream))) ^ mix64(sub + 0x2545f4914f6cdd1dULL));
}

Rng::Rng(std::uint64_t seed) : engine_(mix64(seed), mix64(seed ^ 0xda3e39cb94b95bdbULL)) {}

int Rng::uniform_int(int lo, int hi) {
  const std::uint64_t span = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo) + 1;
  // Rejection sampling removes the modulo bias.
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % span;
  std::uint64_t r;
  do {
    r = engine_();
  } while (r >= limit);
  return static_cast<int>(lo + static_cast<std::int64_t>(r % span));
}

}  // namespace winta

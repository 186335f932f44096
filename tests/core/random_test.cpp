#include "core/random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace winta {
namespace {

TEST(Random, SameSeedSameSequence) {
  Rng a(42), b(42);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next_u64(), b.next_u64());
}

TEST(Random, StreamsAreIndependentOfEachOther) {
  const std::uint64_t run = derive_run_seed(7, 3);
  Rng imu(run, RandomStream::Imu), gnss(run, RandomStream::Gnss);
  EXPECT_NE(imu.next_u64(), gnss.next_u64());
  // Drawing more from one stream leaves another untouched.
  Rng gnss2(run, RandomStream::Gnss);
  Rng imu2(run, RandomStream::Imu);
  for (int i = 0; i < 100; ++i) imu2.normal();
  Rng gnss_ref(run, RandomStream::Gnss);
  EXPECT_EQ(gnss2.next_u64(), gnss_ref.next_u64());
}

TEST(Random, RunSeedsDifferAcrossIndices) {
  std::set<std::uint64_t> seeds;
  for (std::uint64_t i = 0; i < 10000; ++i) seeds.insert(derive_run_seed(1, i));
  EXPECT_EQ(seeds.size(), 10000u);
}

TEST(Random, NormalHasUnitMomentsAndStableValues) {
  Rng r(123);
  const int n = 200000;
  double s = 0, s2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    s += x;
    s2 += x * x;
  }
  const double mean = s / n, var = s2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(var, 1.0, 0.02);
}

// skip_normal() must leave the stream exactly where normal() would: any interleaving of skips and
// draws gives the same values, bit for bit, as drawing everything (the LiDAR relies on it).
TEST(Random, SkipNormalAdvancesExactlyLikeNormal) {
  Rng drawn(77), skipped(77);
  for (int i = 0; i < 5000; ++i) {
    const double a = drawn.normal();
    const bool skip = (i % 3 == 1) || (i % 7 == 0);
    if (skip) {
      skipped.skip_normal();
    } else {
      EXPECT_EQ(a, skipped.normal()) << "draw " << i;
    }
    if (i % 5 == 0) {
      EXPECT_EQ(drawn.uniform(), skipped.uniform()) << "uniform after draw " << i;
    }
  }
}

TEST(Random, UniformIntCoversRangeWithoutBias) {
  Rng r(9);
  int counts[6] = {0};
  for (int i = 0; i < 60000; ++i) counts[r.uniform_int(0, 5)]++;
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);
}

}  // namespace
}  // namespace winta

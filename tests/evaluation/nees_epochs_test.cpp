// Per-epoch NEES over runs against its chi-square interval: a consistent filter's mean lies inside
// the 95 % interval at ~95 % of the epochs, an optimistic one (covariance half the error's) almost
// never; the interval is chi2(M dof) / M of the runs present at that epoch.
#include "evaluation/nees_epochs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/random.h"
#include "evaluation/chi_square.h"

namespace winta::eval {
namespace {

// M runs of E epochs; each NEES = scale * a chi2(dof) draw (the true error's covariance is scale x
// what the filter reports).
std::vector<NeesEpochSeries> draw_runs(int M, int E, int dof, double scale, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<NeesEpochSeries> runs(static_cast<std::size_t>(M));
  for (auto& r : runs)
    for (int k = 0; k < E; ++k) {
      double x = 0.0;
      for (int d = 0; d < dof; ++d) x += std::pow(rng.normal(), 2);
      r.epoch.push_back(k);
      r.nees.push_back(scale * x);
    }
  return runs;
}

TEST(NeesEpochs, ConsistentFilterIsInsideAtTheLevelsFraction) {
  const int M = 20, E = 400;
  for (int dof : {1, 3}) {
    const NeesEpochSummary s = aggregate_nees_epochs(draw_runs(M, E, dof, 1.0, 7 + dof), dof, 0.1, 0.95);
    ASSERT_EQ(s.epochs, E);
    // binomial: 0.95 +- 4 sqrt(0.95 0.05 / 400) = 0.95 +- 0.044
    EXPECT_NEAR(s.fraction_inside, 0.95, 4.0 * std::sqrt(0.95 * 0.05 / E)) << "dof " << dof;
    EXPECT_NEAR(s.mean_over_epochs, dof, 4.0 * std::sqrt(2.0 * dof / (M * E))) << "dof " << dof;
    const auto b = nees_bounds(dof, M, 0.95);
    EXPECT_DOUBLE_EQ(s.lo.front(), b.first);
    EXPECT_DOUBLE_EQ(s.hi.back(), b.second);
    EXPECT_NEAR(s.t_s[10], 1.0, 1e-12);
  }
}

TEST(NeesEpochs, OptimisticAndPessimisticFiltersLeaveTheInterval) {
  const int M = 20, E = 200;
  const NeesEpochSummary opt = aggregate_nees_epochs(draw_runs(M, E, 3, 2.0, 11), 3, 0.1);
  EXPECT_LT(opt.fraction_inside, 0.05);
  EXPECT_GT(opt.fraction_above, 0.95);
  const NeesEpochSummary pes = aggregate_nees_epochs(draw_runs(M, E, 3, 0.5, 12), 3, 0.1);
  EXPECT_LT(pes.fraction_inside, 0.05);
  EXPECT_EQ(pes.fraction_above, 0.0);
}

TEST(NeesEpochs, TheIntervalFollowsTheRunsPresentAtEachEpoch) {
  std::vector<NeesEpochSeries> runs = draw_runs(10, 3, 1, 1.0, 3);
  runs[0].epoch.pop_back();  // epoch 2: 9 runs
  runs[0].nees.pop_back();
  NeesEpochSeries lone;      // epoch 7: one run only, below min_runs = 2
  lone.epoch = {7};
  lone.nees = {1.0};
  runs.push_back(lone);
  const NeesEpochSummary s = aggregate_nees_epochs(runs, 1, 1.0, 0.99);
  ASSERT_EQ(s.epochs, 3);
  EXPECT_EQ(s.runs[0], 10);
  EXPECT_EQ(s.runs[2], 9);
  EXPECT_DOUBLE_EQ(s.hi[2], nees_bounds(1, 9, 0.99).second);
  EXPECT_GT(s.hi[2], s.hi[0]);  // fewer runs, wider interval
  EXPECT_THROW(aggregate_nees_epochs(runs, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(aggregate_nees_epochs(runs, 1.0, 1.0, 1.0), std::invalid_argument);
}

TEST(NeesEpochs, SamplesOnlyGridEpochsWithAFiniteNees) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<ErrorSample> e(6);
  const double t[] = {0.0, 0.05, 0.1, 0.1, 0.2 + 1e-9, 0.3};
  const double h[] = {1.0, 2.0, 3.0, 4.0, 5.0, nan};
  for (int i = 0; i < 6; ++i) {
    e[static_cast<std::size_t>(i)].t_s = t[i];
    e[static_cast<std::size_t>(i)].nees_heading = h[i];
    e[static_cast<std::size_t>(i)].nees_position = 10.0 * h[i];
  }
  const NeesEpochSeries s = sample_nees_epochs(e, NeesQuantity::Heading, 0.1);
  ASSERT_EQ(s.epoch.size(), 3u);
  EXPECT_EQ(s.epoch[1], 1);
  EXPECT_EQ(s.nees[1], 3.0);  // the first sample of a repeated time
  EXPECT_EQ(s.epoch[2], 2);
  EXPECT_EQ(sample_nees_epochs(e, NeesQuantity::Position, 0.1).nees[2], 50.0);
}

}  // namespace
}  // namespace winta::eval

// evo's error statistics: RMSE, mean, numpy median, max.
#include "evaluation/error_statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace winta::eval {
namespace {

TEST(ErrorStatistics, OddAndEvenCounts) {
  const ErrorStatistics odd = error_statistics({3.0, 1.0, 2.0});
  EXPECT_EQ(odd.n, 3u);
  EXPECT_DOUBLE_EQ(odd.mean, 2.0);
  EXPECT_DOUBLE_EQ(odd.median, 2.0);
  EXPECT_DOUBLE_EQ(odd.max, 3.0);
  EXPECT_DOUBLE_EQ(odd.rmse, std::sqrt(14.0 / 3.0));
  const ErrorStatistics even = error_statistics({4.0, 1.0, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(even.median, 2.5);  // numpy: mean of the two middle values
  EXPECT_DOUBLE_EQ(even.rmse, std::sqrt(30.0 / 4.0));
}

TEST(ErrorStatistics, EmptyIsNaN) {
  const ErrorStatistics s = error_statistics({});
  EXPECT_EQ(s.n, 0u);
  EXPECT_TRUE(std::isnan(s.rmse) && std::isnan(s.mean) && std::isnan(s.median) && std::isnan(s.max));
}

}  // namespace
}  // namespace winta::eval

#pragma once
// Summary of a set of non-negative error magnitudes the way evo reports them
// (evo.core.metrics.PE.get_statistic): RMSE, mean, median (numpy's: the mean of the two middle
// values for an even count) and max. All NaN when there are no values.
#include <cstddef>
#include <vector>

namespace winta::eval {

struct ErrorStatistics {
  double rmse = 0.0, mean = 0.0, median = 0.0, max = 0.0;  // same unit as the values
  std::size_t n = 0;                                       // number of values
};

ErrorStatistics error_statistics(std::vector<double> values);

}  // namespace winta::eval

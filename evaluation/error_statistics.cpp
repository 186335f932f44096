#include "evaluation/error_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace winta::eval {

ErrorStatistics error_statistics(std::vector<double> values) {
  ErrorStatistics s;
  s.n = values.size();
  if (values.empty()) {
    s.rmse = s.mean = s.median = s.max = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  double sum = 0.0, sum_sq = 0.0;
  for (double x : values) {
    sum += x;
    sum_sq += x * x;
  }
  const double n = static_cast<double>(values.size());
  s.rmse = std::sqrt(sum_sq / n);
  s.mean = sum / n;
  std::sort(values.begin(), values.end());
  const std::size_t mid = values.size() / 2;
  s.median = values.size() % 2 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
  s.max = values.back();
  return s;
}

}  // namespace winta::eval

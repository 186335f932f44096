#pragma once
// Sweep designs for `winta sweep`: grid points from value lists ("v1,v2,..." or
// "start:stop:step") and sampled points (LHS or Sobol) laid out as a Saltelli design, so that
// make_sweep_json() can compute Sobol indices from them. A list value is a JSON literal when it
// parses as one (numbers, true/false, null, quoted strings), else the text as a string, exactly
// like --set; so "adis16465,hg4930" and "true,false" sweep strings and booleans.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evaluation/sobol_indices.h"
#include "evaluation/sweep.h"

namespace winta::eval {

struct ParamValues {
  std::string name;                     // scenario key, e.g. "gnss.outages.0.duration_s"
  std::vector<nlohmann::json> values;   // grid values in order (JSON scalars)
};

struct ParamRange {
  std::string name;
  double lo = 0.0, hi = 1.0;            // sampled uniformly in [lo, hi] (levels empty)
  bool integer = false;                 // draw integers lo..hi, each with equal probability
  std::vector<nlohmann::json> levels;   // categorical: one level drawn with equal probability
};

// "1,2.5,4" -> {1, 2.5, 4}; "0:1:0.25" -> {0, 0.25, 0.5, 0.75, 1} (stop included when hit
// within 1e-9 of a step); "hg4930,bmi088" -> {"hg4930", "bmi088"}; "true,false" -> booleans.
// The values of one list must be of one kind (numbers, booleans or strings; null mixes with
// any), so a typo such as "1,x" is refused. Throws std::runtime_error naming the bad text.
std::vector<nlohmann::json> parse_param_values(const std::string& text);
// "lo:hi" -> numeric ParamRange; "v1,v2,..." (two or more values) -> categorical levels
// (for sampled sweeps).
ParamRange parse_param_range(const std::string& name, const std::string& text);

// The value of a sampled parameter at unit-cube coordinate u in [0, 1]: lo + u (hi - lo); for
// integer ranges floor-binned into lo..hi; for levels the floor(u k)-th of the k levels.
nlohmann::json value_at_unit(const ParamRange& p, double u);

// Cartesian product; the first parameter varies slowest.
std::vector<ParamPoint> grid_points(const std::vector<ParamValues>& params);

struct SampledDesign {
  std::vector<ParamPoint> points;  // N * (d + 2) points in Saltelli order
  SaltelliLayout layout;           // pass to make_sweep_json
};
// N = max(2, budget / (d + 2)) base rows; the design uses N * (d + 2) points (<= budget unless
// the budget is below 2 (d + 2)).
SampledDesign sampled_points(const std::vector<ParamRange>& params, std::size_t budget, DesignKind kind,
                             std::uint64_t seed);

}  // namespace winta::eval

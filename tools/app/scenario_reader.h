#pragma once
// Typed, range-checked access to a resolved scenario document. Every accessor takes the JSON
// pointer of the key, so each refusal names the file that set the value, the key, what was
// expected and what was found. This is the only place scenario JSON becomes C++ values.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "app/scenario_document.h"

namespace winta::app {

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;  // true: value must be > min
  bool max_exclusive = false;  // true: value must be < max
};
inline Range at_least(double v) { return {v, std::numeric_limits<double>::infinity(), false}; }
inline Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
inline Range between(double lo, double hi) { return {lo, hi, false}; }
inline Range above(double v) { return {v, std::numeric_limits<double>::infinity(), true}; }
inline Range between_above(double lo, double hi) { return {lo, hi, true}; }        // (lo, hi]
inline Range between_below(double lo, double hi) { return {lo, hi, false, true}; }  // [lo, hi)

class ScenarioReader {
 public:
  explicit ScenarioReader(const ScenarioDocument& doc) : doc_(doc) {}

  const ScenarioDocument& document() const { return doc_; }
  bool has(const std::string& pointer) const;
  bool is_null(const std::string& pointer) const;
  const nlohmann::json& at(const std::string& pointer) const;

  double number(const std::string& pointer, Range range = {}) const;
  std::optional<double> optional_number(const std::string& pointer, Range range = {}) const;  // null -> nullopt
  int integer(const std::string& pointer, Range range = {}) const;
  std::uint64_t seed(const std::string& pointer) const;
  bool boolean(const std::string& pointer) const;
  std::string string(const std::string& pointer, const std::vector<std::string>& allowed = {}) const;
  Eigen::Vector3d vec3(const std::string& pointer) const;
  Eigen::Vector2d vec2(const std::string& pointer) const;
  std::size_t array_size(const std::string& pointer, std::size_t min_size = 0) const;

  // Refuses a value that breaks a cross-field rule (e.g. an outage past the end of the run).
  [[noreturn]] void fail(const std::string& pointer, const std::string& expected, const std::string& found) const;

 private:
  const ScenarioDocument& doc_;
};

}  // namespace winta::app

#include "app/scenario_reader.h"

#include <cmath>
#include <sstream>

#include "app/scenario_error.h"

namespace winta::app {
using nlohmann::json;

namespace {
std::string fmt(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}
std::string range_text(const Range& r) {
  const bool has_min = std::isfinite(r.min), has_max = std::isfinite(r.max);
  if (has_min && has_max)
    return std::string("a number in ") + (r.min_exclusive ? "(" : "[") + fmt(r.min) + ", " + fmt(r.max) +
           (r.max_exclusive ? ")" : "]");
  if (has_min) return std::string("a number ") + (r.min_exclusive ? "> " : ">= ") + fmt(r.min);
  if (has_max) return "a number <= " + fmt(r.max);
  return "a number";
}
std::string shown(const json& v) {
  std::string s = v.dump();
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}
}  // namespace

bool ScenarioReader::has(const std::string& pointer) const {
  return doc_.resolved.contains(json::json_pointer(pointer));
}

bool ScenarioReader::is_null(const std::string& pointer) const { return !has(pointer) || at(pointer).is_null(); }

const json& ScenarioReader::at(const std::string& pointer) const {
  const json::json_pointer p(pointer);
  if (!doc_.resolved.contains(p)) fail(pointer, "this required key to be present", "it is missing");
  return doc_.resolved.at(p);
}

void ScenarioReader::fail(const std::string& pointer, const std::string& expected, const std::string& found) const {
  throw ScenarioError(doc_.source_of(pointer), pointer, expected, found);
}

double ScenarioReader::number(const std::string& pointer, Range r) const {
  const json& v = at(pointer);
  if (!v.is_number()) fail(pointer, range_text(r), shown(v));
  const double x = v.get<double>();
  const bool low = r.min_exclusive ? !(x > r.min) : !(x >= r.min);
  const bool high = r.max_exclusive ? !(x < r.max) : !(x <= r.max);
  if (!std::isfinite(x) || low || high) fail(pointer, range_text(r), fmt(x));
  return x;
}

std::optional<double> ScenarioReader::optional_number(const std::string& pointer, Range r) const {
  if (is_null(pointer)) return std::nullopt;
  return number(pointer, r);
}

int ScenarioReader::integer(const std::string& pointer, Range r) const {
  const json& v = at(pointer);
  const double x = number(pointer, r);
  if (!v.is_number_integer() && x != std::floor(x)) fail(pointer, "an integer", shown(v));
  if (std::fabs(x) > 2e9) fail(pointer, "an integer of reasonable size", shown(v));
  return static_cast<int>(x);
}

std::uint64_t ScenarioReader::seed(const std::string& pointer) const {
  const json& v = at(pointer);
  if (v.is_number_unsigned()) return v.get<std::uint64_t>();
  if (v.is_number_integer() && v.get<std::int64_t>() >= 0) return static_cast<std::uint64_t>(v.get<std::int64_t>());
  fail(pointer, "a non-negative integer seed", shown(v));
}

bool ScenarioReader::boolean(const std::string& pointer) const {
  const json& v = at(pointer);
  if (!v.is_boolean()) fail(pointer, "true or false", shown(v));
  return v.get<bool>();
}

std::string ScenarioReader::string(const std::string& pointer, const std::vector<std::string>& allowed) const {
  const json& v = at(pointer);
  std::string choices;
  for (const auto& a : allowed) choices += (choices.empty() ? "" : ", ") + ("\"" + a + "\"");
  const std::string expected = allowed.empty() ? "a string" : "one of " + choices;
  if (!v.is_string()) fail(pointer, expected, shown(v));
  const std::string s = v.get<std::string>();
  if (!allowed.empty()) {
    bool ok = false;
    for (const auto& a : allowed) ok = ok || (a == s);
    if (!ok) fail(pointer, expected, "\"" + s + "\"");
  }
  return s;
}

Eigen::Vector3d ScenarioReader::vec3(const std::string& pointer) const {
  const json& v = at(pointer);
  if (!v.is_array() || v.size() != 3) fail(pointer, "an array of 3 numbers", shown(v));
  return {number(pointer + "/0"), number(pointer + "/1"), number(pointer + "/2")};
}

Eigen::Vector2d ScenarioReader::vec2(const std::string& pointer) const {
  const json& v = at(pointer);
  if (!v.is_array() || v.size() != 2) fail(pointer, "an array of 2 numbers [x_east, y_north]", shown(v));
  return {number(pointer + "/0"), number(pointer + "/1")};
}

std::size_t ScenarioReader::array_size(const std::string& pointer, std::size_t min_size) const {
  const json& v = at(pointer);
  if (!v.is_array()) fail(pointer, "an array", shown(v));
  if (v.size() < min_size)
    fail(pointer, "an array of at least " + std::to_string(min_size) + " elements", std::to_string(v.size()) + " elements");
  return v.size();
}

}  // namespace winta::app

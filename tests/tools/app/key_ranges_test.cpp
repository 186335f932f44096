// One source of truth per option: every numeric key that `winta validate --keys` documents with
// a closed range [lo, hi] or a lower bound must accept exactly what it documents once the option
// structs' validate() lists have run too. A documented bound that validate() contradicts (a
// value inside the documented range rejected) fails here; so does a value outside it accepted.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <optional>
#include <set>
#include <string>

#include "app/scenario.h"
#include "app/scenario_error.h"

namespace winta::app {
namespace {

struct Bounds {
  std::optional<double> lo, hi;
  bool lo_open = false, hi_open = false;
};

// "[a, b]", "(a, b]", "[a, b)", "> a", ">= a"; anything else (choices, free values) has no
// numeric bounds here.
std::optional<Bounds> parse_constraint(const std::string& c) {
  Bounds b;
  double x = 0, y = 0;
  char open = 0, close = 0;
  if (std::sscanf(c.c_str(), "%c%lf, %lf%c", &open, &x, &y, &close) == 4 && (open == '[' || open == '(') &&
      (close == ']' || close == ')')) {
    b.lo = x;
    b.hi = y;
    b.lo_open = open == '(';
    b.hi_open = close == ')';
    return b;
  }
  if (std::sscanf(c.c_str(), ">= %lf", &x) == 1) {
    b.lo = x;
    return b;
  }
  if (std::sscanf(c.c_str(), "> %lf", &x) == 1) {
    b.lo = x;
    b.lo_open = true;
    return b;
  }
  return std::nullopt;
}

std::string empty_scenario() {
  const auto dir = std::filesystem::temp_directory_path() / "winta_key_ranges_test";
  std::filesystem::create_directories(dir);
  const auto p = dir / "empty.json";
  std::ofstream(p) << "{\"name\": \"key_ranges\", \"duration_s\": 60.0}";
  return p.string();
}

// Accepted = loads, binds and passes every validate() (the route-in-world check builds the
// MuJoCo world and is about geometry, not ranges: left out).
std::optional<std::string> rejection(const std::string& file, const std::string& pointer, double value, bool integer) {
  const nlohmann::json v = integer ? nlohmann::json(static_cast<long long>(std::llround(value))) : nlohmann::json(value);
  try {
    SetOverride o;
    o.pointer = pointer;
    o.value = v;
    o.text = pointer + "=" + v.dump();
    parse_scenario(load_scenario_document(file, {o}), false);
    return std::nullopt;
  } catch (const ScenarioError& e) {
    return std::string(e.what());
  }
}

// Keys whose documented range holds on its own but that a cross-field rule narrows for the
// defaults of the other keys (the rule and its message name both keys).
const std::set<std::string> kCrossField = {
    "/duration_s",                                                   // >= the route's static start and every outage end
    "/world/building_height_min_m", "/world/building_height_max_m",  // min <= max
    "/world/canyon_height_min_m", "/world/canyon_height_max_m",      // min <= max
    "/world/street_length_m", "/world/tunnel_length_m",              // tunnel_length_m <= street_length_m - 40
    "/gnss/multipath_duration_max_s",                                // >= multipath_duration_min_s
    "/gnss/num_satellites", "/gnss/num_orbit_planes",                // planes <= satellites
    "/timing/imu_jitter_s",                                          // <= 0.1 of the IMU sample period
    "/estimator/lio/init_static_duration_s",                         // >= init_min_duration_s, 2 init_trend_window_s
    "/estimator/lio/max_range_m",                                    // > min_range_m
    "/world/dynamic_objects_random/vehicle_speed_min_mps",           // min <= max
    "/world/dynamic_objects_random/vehicle_speed_max_mps",
    "/world/dynamic_objects_random/pedestrian_speed_min_mps",        // min <= max
    "/world/dynamic_objects_random/pedestrian_speed_max_mps",
};

TEST(KeyRanges, EveryDocumentedNumericRangeIsWhatValidateEnforces) {
  const std::string file = empty_scenario();
  int checked = 0;
  std::vector<std::string> problems;
  for (const KeyDoc& k : scenario_key_reference()) {
    if (k.type != "number" && k.type != "integer") continue;
    if (k.pointer.find("/N/") != std::string::npos) continue;  // array elements: no element in an empty scenario
    const auto b = parse_constraint(k.constraint);
    if (!b) continue;
    const bool integer = k.type == "integer";
    const double eps = integer ? 1.0 : 1e-6 * std::max(1.0, std::abs(b->lo.value_or(0.0)));
    ++checked;
    auto expect_accepted = [&](double v) {
      if (kCrossField.count(k.pointer)) return;
      if (const auto r = rejection(file, k.pointer, v, integer))
        problems.push_back(k.pointer + " = " + std::to_string(v) + " is inside the documented " + k.constraint +
                           " but rejected: " + *r);
    };
    auto expect_rejected = [&](double v) {
      const auto r = rejection(file, k.pointer, v, integer);
      if (!r) problems.push_back(k.pointer + " = " + std::to_string(v) + " is outside the documented " + k.constraint +
                                 " but accepted");
      else if (r->find(k.pointer) == std::string::npos)
        problems.push_back(k.pointer + " = " + std::to_string(v) + ": the error does not name the key: " + *r);
    };
    if (b->lo) {
      if (b->lo_open) {
        expect_rejected(*b->lo);
        expect_accepted(*b->lo + (integer ? 1.0 : std::max(eps, 1e-3)));
      } else {
        expect_accepted(*b->lo);
        expect_rejected(*b->lo - eps);
      }
    }
    if (b->hi) {
      const double step = integer ? 1.0 : 1e-6 * std::max(1.0, std::abs(*b->hi));
      if (b->hi_open) {
        expect_rejected(*b->hi);
        expect_accepted(*b->hi - step);
      } else {
        expect_accepted(*b->hi);
        expect_rejected(*b->hi + step);
      }
    }
  }
  EXPECT_GT(checked, 150) << "the key reference lost its numeric ranges";
  for (const auto& p : problems) ADD_FAILURE() << p;
}

}  // namespace
}  // namespace winta::app

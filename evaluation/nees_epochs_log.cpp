#include "evaluation/nees_epochs_log.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace winta::eval {
namespace {
using nlohmann::json;

// A NEES beyond float range (a filter lost far beyond its sigma) is stored as the largest float:
// it is above every bound either way.
float to_float(double v) {
  constexpr double kMax = std::numeric_limits<float>::max();
  return static_cast<float>(std::clamp(v, -kMax, kMax));
}

void append_float(std::string& out, float v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, res.ptr);
}

void append_series(std::string& out, const NeesEpochSeries& s) {
  out += "{\"epochs\":[";
  for (std::size_t i = 0; i < s.epoch.size();) {
    std::size_t j = i + 1;
    while (j < s.epoch.size() && s.epoch[j] == s.epoch[j - 1] + 1) ++j;
    if (i) out += ',';
    out += '[' + std::to_string(s.epoch[i]) + ',' + std::to_string(j - i) + ']';
    i = j;
  }
  out += "],\"nees\":[";
  for (std::size_t i = 0; i < s.nees.size(); ++i) {
    if (i) out += ',';
    append_float(out, to_float(s.nees[i]));
  }
  out += "]}";
}

NeesEpochSeries series_from_json(const json& j, const std::string& where) {
  if (!j.is_object() || !j.contains("epochs") || !j.contains("nees") || !j["epochs"].is_array() ||
      !j["nees"].is_array())
    throw std::runtime_error(where + ": expected {\"epochs\": [[k, n], ...], \"nees\": [...]}");
  NeesEpochSeries s;
  for (const json& span : j["epochs"]) {
    if (!span.is_array() || span.size() != 2 || !span[0].is_number_integer() || !span[1].is_number_unsigned())
      throw std::runtime_error(where + ".epochs: expected spans [first epoch, count]");
    const long long k0 = span[0].get<long long>();
    const auto n = span[1].get<std::uint64_t>();
    if (!s.epoch.empty() && k0 <= s.epoch.back())
      throw std::runtime_error(where + ".epochs: expected increasing epochs, found " + std::to_string(k0) +
                               " after " + std::to_string(s.epoch.back()));
    for (std::uint64_t i = 0; i < n; ++i) s.epoch.push_back(k0 + static_cast<long long>(i));
  }
  if (j["nees"].size() != s.epoch.size())
    throw std::runtime_error(where + ": " + std::to_string(j["nees"].size()) + " nees values for " +
                             std::to_string(s.epoch.size()) + " epochs");
  s.nees.reserve(s.epoch.size());
  for (const json& v : j["nees"]) {
    if (!v.is_number()) throw std::runtime_error(where + ".nees: expected numbers");
    s.nees.push_back(static_cast<double>(static_cast<float>(v.get<double>())));
  }
  return s;
}

bool same_series(const NeesEpochSeries& a, const NeesEpochSeries& b) {
  return a.epoch == b.epoch && a.nees.size() == b.nees.size() &&
         std::equal(a.nees.begin(), a.nees.end(), b.nees.begin(),
                    [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; });
}

}  // namespace

bool RunNeesEpochs::operator==(const RunNeesEpochs& o) const {
  if (run != o.run || seed != o.seed || std::memcmp(&period_s, &o.period_s, sizeof period_s) != 0 ||
      methods.size() != o.methods.size())
    return false;
  for (auto a = methods.begin(), b = o.methods.begin(); a != methods.end(); ++a, ++b)
    if (a->first != b->first || !same_series(a->second.heading, b->second.heading) ||
        !same_series(a->second.position, b->second.position))
      return false;
  return true;
}

NeesEpochSeries at_float_precision(NeesEpochSeries s) {
  for (double& v : s.nees) v = static_cast<double>(to_float(v));
  return s;
}

std::string to_nees_line(const RunNeesEpochs& r) {
  std::string out = "{\"run\":" + std::to_string(r.run) + ",\"seed\":" + std::to_string(r.seed) + ",\"period_s\":";
  out += json(r.period_s).dump();
  out += ",\"methods\":{";
  bool first = true;
  for (const auto& [name, m] : r.methods) {
    if (m.heading.epoch.empty() && m.position.epoch.empty()) continue;
    if (!first) out += ',';
    first = false;
    out += json(name).dump() + ":{";
    if (!m.heading.epoch.empty()) {
      out += "\"heading\":";
      append_series(out, m.heading);
    }
    if (!m.position.epoch.empty()) {
      if (!m.heading.epoch.empty()) out += ',';
      out += "\"position\":";
      append_series(out, m.position);
    }
    out += '}';
  }
  out += "}}";
  return out;
}

RunNeesEpochs parse_nees_line(const std::string& line) {
  const json j = json::parse(line);
  if (!j.is_object()) throw std::runtime_error("nees record is not a JSON object");
  for (const char* key : {"run", "seed", "period_s", "methods"})
    if (!j.contains(key)) throw std::runtime_error(std::string("nees record: missing field '") + key + "'");
  if (!j["run"].is_number_unsigned() || !j["seed"].is_number_unsigned())
    throw std::runtime_error("nees record: 'run' and 'seed' must be unsigned integers");
  if (!j["period_s"].is_number() || !(j["period_s"].get<double>() > 0.0))
    throw std::runtime_error("nees record: 'period_s' must be a number > 0");
  if (!j["methods"].is_object()) throw std::runtime_error("nees record: 'methods' is not an object");
  RunNeesEpochs r;
  r.run = j["run"].get<std::uint64_t>();
  r.seed = j["seed"].get<std::uint64_t>();
  r.period_s = j["period_s"].get<double>();
  for (const auto& [name, m] : j["methods"].items()) {
    if (!m.is_object()) throw std::runtime_error("nees record: methods." + name + " is not an object");
    MethodNeesEpochs& out = r.methods[name];
    if (m.contains("heading")) out.heading = series_from_json(m["heading"], "methods." + name + ".heading");
    if (m.contains("position")) out.position = series_from_json(m["position"], "methods." + name + ".position");
  }
  return r;
}

std::uint64_t nees_line_run(const std::string& line) {
  unsigned long long run = 0;
  char next = 0;
  if (std::sscanf(line.c_str(), "{\"run\":%llu%c", &run, &next) == 2 && next == ',') return run;
  const json j = json::parse(line);
  if (!j.is_object() || !j.contains("run") || !j["run"].is_number_unsigned())
    throw std::runtime_error("nees record without an unsigned 'run'");
  return j["run"].get<std::uint64_t>();
}

std::vector<std::string> merge_nees_lines(const std::vector<std::vector<std::string>>& parts) {
  std::vector<std::pair<std::uint64_t, const std::string*>> all;
  for (const auto& p : parts)
    for (const auto& l : p) all.emplace_back(nees_line_run(l), &l);
  std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (i && all[i].first == all[i - 1].first) {
      if (*all[i].second != *all[i - 1].second)
        throw std::runtime_error("merge_nees_lines: two different nees records for run " + std::to_string(all[i].first));
      continue;
    }
    out.push_back(*all[i].second);
  }
  return out;
}

}  // namespace winta::eval

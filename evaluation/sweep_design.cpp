#include "evaluation/sweep_design.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace winta::eval {
namespace {

double to_double(const std::string& s, const std::string& whole) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size() || !std::isfinite(v)) {
    throw std::runtime_error("bad number '" + s + "' in '" + whole + "'");
  }
  return v;
}

// Whether s is one number (a:b:step parts); anything else makes the text a list of strings.
bool looks_numeric(const std::string& s) {
  std::size_t used = 0;
  try {
    (void)std::stod(s, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == s.size();
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string part; std::getline(ss, part, sep);) out.push_back(part);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

}  // namespace

std::vector<nlohmann::json> parse_param_values(const std::string& text) {
  const auto colon = split(text, ':');
  const bool numeric_range = text.find(':') != std::string::npos && text.find(',') == std::string::npos &&
                             std::all_of(colon.begin(), colon.end(), [](const std::string& c) { return looks_numeric(c); });
  if (numeric_range) {
    if (colon.size() != 3) throw std::runtime_error("range '" + text + "' is not start:stop:step");
    const double a = to_double(colon[0], text), b = to_double(colon[1], text), step = to_double(colon[2], text);
    if (!(step > 0.0) || b < a) throw std::runtime_error("range '" + text + "' needs step > 0 and stop >= start");
    const double count = std::floor((b - a) / step + 1e-9);
    if (count > 1e6) throw std::runtime_error("range '" + text + "' has more than 1e6 values");
    std::vector<nlohmann::json> v;
    for (int k = 0; k <= static_cast<int>(count); ++k) v.emplace_back(a + k * step);
    return v;
  }
  std::vector<nlohmann::json> v;
  std::string kind;
  for (const std::string& s : split(text, ',')) {
    if (s.empty()) throw std::runtime_error("empty value in '" + text + "'");
    nlohmann::json value = nlohmann::json::parse(s, nullptr, /*allow_exceptions=*/false);
    if (value.is_discarded() || value.is_object() || value.is_array()) value = s;  // plain text, as --set takes it
    if (value.is_number() && !std::isfinite(value.get<double>()))
      throw std::runtime_error("bad number '" + s + "' in '" + text + "'");
    const std::string k = value.is_null() ? "" : value.is_number() ? "number" : value.is_boolean() ? "boolean" : "string";
    if (!k.empty() && !kind.empty() && k != kind)
      throw std::runtime_error("'" + s + "' in '" + text + "' is a " + k + " among " + kind +
                               "s (expected values of one kind)");
    if (!k.empty()) kind = k;
    v.push_back(std::move(value));
  }
  if (v.empty()) throw std::runtime_error("no values in '" + text + "'");
  return v;
}

ParamRange parse_param_range(const std::string& name, const std::string& text) {
  if (text.find(',') != std::string::npos) {
    ParamRange r;
    r.name = name;
    r.levels = parse_param_values(text);
    if (r.levels.size() < 2) throw std::runtime_error("levels of " + name + " '" + text + "' need two or more values");
    return r;
  }
  const auto p = split(text, ':');
  if (p.size() != 2) throw std::runtime_error("range of " + name + " '" + text + "' is not lo:hi or v1,v2,...");
  ParamRange r{name, to_double(p[0], text), to_double(p[1], text), false, {}};
  if (!(r.hi > r.lo)) throw std::runtime_error("range of " + name + " '" + text + "' needs hi > lo");
  return r;
}

nlohmann::json value_at_unit(const ParamRange& p, double u) {
  u = std::clamp(u, 0.0, 1.0);
  if (!p.levels.empty()) {
    const auto k = std::min(p.levels.size() - 1, static_cast<std::size_t>(u * static_cast<double>(p.levels.size())));
    return p.levels[k];
  }
  if (p.integer) {
    const double lo = std::ceil(p.lo), hi = std::floor(p.hi);
    const double v = std::min(hi, lo + std::floor(u * (hi - lo + 1.0)));
    return static_cast<std::int64_t>(v);
  }
  return scale_unit(u, p.lo, p.hi);
}

std::vector<ParamPoint> grid_points(const std::vector<ParamValues>& params) {
  std::vector<ParamPoint> out = {ParamPoint{}};
  for (const ParamValues& p : params) {
    if (p.values.empty()) throw std::runtime_error("grid_points: parameter " + p.name + " has no values");
    std::vector<ParamPoint> next;
    for (const ParamPoint& base : out) {
      for (const nlohmann::json& v : p.values) {
        ParamPoint q = base;
        q[p.name] = v;
        next.push_back(std::move(q));
      }
    }
    out = std::move(next);
  }
  return out;
}

SampledDesign sampled_points(const std::vector<ParamRange>& params, std::size_t budget, DesignKind kind,
                             std::uint64_t seed) {
  if (params.empty()) throw std::runtime_error("sampled_points: no parameters");
  const std::size_t d = params.size();
  const std::size_t n = std::max<std::size_t>(2, budget / (d + 2));
  const SaltelliDesign design = make_saltelli_design(n, d, kind, seed);
  SampledDesign out;
  out.layout.n_base = n;
  for (const ParamRange& p : params) out.layout.param_names.push_back(p.name);
  for (const auto& u : design.points) {
    ParamPoint q;
    for (std::size_t j = 0; j < d; ++j) q[params[j].name] = value_at_unit(params[j], u[j]);
    out.points.push_back(std::move(q));
  }
  return out;
}

}  // namespace winta::eval

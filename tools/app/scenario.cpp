#include "app/scenario.h"

#include <cmath>

#include "app/scenario_error.h"
#include "core/rotation.h"

namespace winta::app {
using nlohmann::json;

namespace {

// The options structs' own validate() lists. Their messages start with the field name
// ("waypoints needs ...", "route.waypoints needs ..."); when that names a key of the section,
// the error points at the key, else at the section.
void check_struct(const ScenarioDocument& doc, const std::string& pointer, const std::vector<std::string>& problems,
                  const json& section_defaults) {
  if (problems.empty()) return;
  std::string all;
  for (const auto& p : problems) all += (all.empty() ? "" : "; ") + p;
  std::string key = problems.front().substr(0, problems.front().find_first_of(" :=<>[("));
  if (key.find('.') != std::string::npos) key = key.substr(key.rfind('.') + 1);
  const std::string where = section_defaults.is_object() && section_defaults.contains(key) ? pointer + "/" + key : pointer;
  throw ScenarioError(doc.source_of(where), where, "consistent options", all);
}

void check_outages(const ScenarioDocument& doc, const Scenario& s) {
  for (std::size_t i = 0; i < s.gnss.outages.size(); ++i) {
    const auto& o = s.gnss.outages[i];
    const std::string base = "/gnss/outages/" + std::to_string(i);
    if (o.start_s >= s.duration_s)
      throw ScenarioError(doc.source_of(base + "/start_s"), base + "/start_s",
                          "an outage start before the end of the run (duration_s = " + std::to_string(s.duration_s) + ")",
                          std::to_string(o.start_s));
    if (o.start_s + o.duration_s > s.duration_s + 1e-9)
      throw ScenarioError(doc.source_of(base + "/duration_s"), base + "/duration_s",
                          "an outage that ends by the end of the run (start_s + duration_s <= " +
                              std::to_string(s.duration_s) + ")",
                          std::to_string(o.duration_s));
  }
}

void check_route_shape(const ScenarioDocument& doc, const Scenario& s) {
  if (s.route.type == "waypoints" && s.route.waypoints.size() < 2)
    throw ScenarioError(doc.source_of("/route/waypoints"), "/route/waypoints",
                        "at least 2 waypoints for route.type \"waypoints\"", std::to_string(s.route.waypoints.size()));
  if (s.world.building_height_min_m > s.world.building_height_max_m)
    throw ScenarioError(doc.source_of("/world/building_height_min_m"), "/world/building_height_min_m",
                        "building_height_min_m <= building_height_max_m", std::to_string(s.world.building_height_min_m));
  if (s.route.static_start_s >= s.duration_s && s.route.type != "static")
    throw ScenarioError(doc.source_of("/route/static_start_s"), "/route/static_start_s",
                        "a static start shorter than duration_s", std::to_string(s.route.static_start_s));
}

std::string pointer_of_key(const std::string& key) {
  if (!key.empty() && key.front() == '/') return key;
  std::string p = "/";
  for (char c : key) p += (c == '.') ? '/' : c;
  return p;
}

void parse_vary(const ScenarioDocument& doc, Scenario& s) {
  const json& vary = s.monte_carlo.vary;
  const std::string base = "/monte_carlo/vary";
  if (!vary.is_object()) throw ScenarioError(doc.source_of(base), base, "an object of key -> distribution", vary.dump());
  const json resolved = scenario_to_json(s);
  s.monte_carlo.parsed_vary.clear();
  for (auto it = vary.begin(); it != vary.end(); ++it) {
    const std::string where = base + "/" + it.key();
    VarySpec v;
    v.key = it.key();
    v.pointer = pointer_of_key(it.key());
    json::json_pointer jp;
    try {
      jp = json::json_pointer(v.pointer);
    } catch (const json::exception&) {
      throw ScenarioError(doc.source_of(where), where, "a scenario key path", it.key());
    }
    if (!resolved.contains(jp) && v.pointer.rfind("/estimator/initial_heading", 0) != 0) {
      // Array elements (e.g. gnss.outages.0.start_s) must exist in the scenario itself.
      throw ScenarioError(doc.source_of(where), where, "a key that exists in the scenario", "\"" + it.key() + "\" does not");
    }
    const json& d = it.value();
    if (!d.is_object() || d.size() != 1)
      throw ScenarioError(doc.source_of(where), where, "one of {\"uniform\": [lo, hi]}, {\"normal\": [mean, sigma]}, "
                                                       "{\"integer\": [lo, hi]}, {\"choice\": [values...]}", d.dump());
    v.kind = d.begin().key();
    v.args = d.begin().value();
    const std::string arg_ptr = where + "/" + v.kind;
    if (v.kind == "uniform" || v.kind == "normal" || v.kind == "integer") {
      if (!v.args.is_array() || v.args.size() != 2 || !v.args[0].is_number() || !v.args[1].is_number())
        throw ScenarioError(doc.source_of(arg_ptr), arg_ptr, "an array of two numbers", v.args.dump());
      const double a = v.args[0].get<double>(), b = v.args[1].get<double>();
      if (v.kind == "normal" ? b < 0 : a > b)
        throw ScenarioError(doc.source_of(arg_ptr), arg_ptr,
                            v.kind == "normal" ? "[mean, sigma] with sigma >= 0" : "[lo, hi] with lo <= hi", v.args.dump());
    } else if (v.kind == "choice") {
      if (!v.args.is_array() || v.args.empty())
        throw ScenarioError(doc.source_of(arg_ptr), arg_ptr, "a non-empty array of values", v.args.dump());
    } else {
      throw ScenarioError(doc.source_of(where), where, "a distribution uniform | normal | integer | choice", "\"" + v.kind + "\"");
    }
    s.monte_carlo.parsed_vary.push_back(std::move(v));
  }
  // Every extreme value must itself be a valid scenario (so a batch never fails on a draw).
  for (const auto& v : s.monte_carlo.parsed_vary) {
    std::vector<json> probes;
    if (v.kind == "choice") probes.assign(v.args.begin(), v.args.end());
    else if (v.kind == "normal") probes = {v.args[0]};
    else probes = {v.args[0], v.args[1]};
    for (const auto& value : probes) {
      SetOverride o{v.pointer, value, v.key + "=" + value.dump()};
      try {
        const ScenarioDocument probe = apply_overrides(doc, {o});
        json copy = probe.resolved;
        copy.erase("monte_carlo");
        ScenarioDocument d2 = probe;
        d2.resolved = copy;
        parse_scenario(d2, /*check_route_in_world=*/false);
      } catch (const ScenarioError& e) {
        throw ScenarioError(doc.source_of(base + "/" + v.key), base + "/" + v.key,
                            "a range whose every value is a valid scenario", std::string("value ") + value.dump() + " gives: " + e.what());
      }
    }
  }
}

}  // namespace

Geodetic OriginOptions::geodetic() const { return {lat_deg * kDegToRad, lon_deg * kDegToRad, h_m}; }

Scenario parse_scenario(const ScenarioDocument& doc_in, bool check_route_in_world) {
  ScenarioDocument doc = doc_in;  // the binder may add empty objects for absent sections
  Scenario s;
  s.file = doc.file;
  Binder b(Binder::Mode::Read, doc.resolved, "", &doc);
  if (!doc.resolved.is_object()) throw ScenarioError(doc.file, "", "a JSON object", doc.resolved.dump().substr(0, 40));
  b.require("name");
  b.require("duration_s");
  bind_scenario(b, s);
  b.finish();

  check_outages(doc, s);
  check_route_shape(doc, s);
  const json keys = scenario_to_json(s);
  check_struct(doc, "/physics", s.physics.validate(), keys["physics"]);
  check_struct(doc, "/world", s.world.validate(), keys["world"]);
  check_struct(doc, "/vehicle", s.vehicle.validate(), keys["vehicle"]);
  check_struct(doc, "/route", s.route.validate(), keys["route"]);
  check_struct(doc, "/imu", s.imu.validate(), keys["imu"]);
  check_struct(doc, "/imu/vibration", s.imu.vibration.validate(), keys["imu"]["vibration"]);
  check_struct(doc, "/gnss", s.gnss.validate(), keys["gnss"]);
  check_struct(doc, "/lidar", s.lidar.validate(), keys["lidar"]);
  check_struct(doc, "/timing", s.timing.validate(s.imu.rate_hz), keys["timing"]);
  check_struct(doc, "/calibration_error", s.calibration_error.validate(), keys["calibration_error"]);
  check_struct(doc, "/estimator", s.estimator.options.validate(), keys["estimator"]);
  check_struct(doc, "/estimator/lio", s.estimator.lio.validate(), keys["estimator"]["lio"]);
  check_struct(doc, "/evaluation", s.evaluation.metrics.validate(), keys["evaluation"]);
  // the outage derivation runs at the receiver's rate (app/simulate_streams.cpp: truth_reference)
  eval::GnssOutageOptions outages = s.evaluation.outages;
  outages.rate_hz = s.gnss.rate_hz;
  check_struct(doc, "/evaluation", outages.validate(), keys["evaluation"]);
  if (doc.resolved.contains("monte_carlo")) parse_vary(doc, s);
  if (check_route_in_world) {
    const sim::SimModel model(s.world, s.vehicle, s.physics);
    const auto problems = model.check_route(s.route);
    if (!problems.empty()) {
      std::string all;
      for (const auto& p : problems) all += (all.empty() ? "" : "; ") + p;
      throw ScenarioError(doc.source_of("/route"), "/route", "a route that stays on the streets inside the world", all);
    }
  }
  return s;
}

Scenario load_scenario(const std::string& path, const std::vector<SetOverride>& overrides) {
  return parse_scenario(load_scenario_document(path, overrides));
}

json scenario_to_json(const Scenario& s) { return bound_json(s, bind_scenario); }

std::vector<KeyDoc> scenario_key_reference() {
  Scenario s;
  json out = json::object();
  std::vector<KeyDoc> docs;
  Binder b(Binder::Mode::Write, out, "", nullptr, &docs);
  bind_scenario(b, s);
  return docs;
}

}  // namespace winta::app

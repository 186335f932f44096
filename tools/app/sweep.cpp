#include "app/sweep.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "app/batch.h"
#include "app/batch_summary.h"
#include "app/binder.h"
#include "app/monte_carlo.h"
#include "app/run_pipeline.h"
#include "app/scenario_error.h"
#include "app/world_assets.h"
#include "evaluation/run_evaluation.h"
#include "evaluation/run_record.h"
#include "io/atomic_file.h"

namespace winta::app {
using nlohmann::json;

namespace {

// "key=text" -> (key, text).
std::pair<std::string, std::string> split_param(const std::string& arg) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size())
    throw std::invalid_argument("--param: expected key=v1,v2,... or key=start:stop:step (key=lo:hi with --sample), found \"" +
                                arg + "\"");
  return {arg.substr(0, eq), arg.substr(eq + 1)};
}

std::string point_label(const eval::ParamPoint& p) {
  std::string s;
  for (const auto& [k, v] : p) s += (s.empty() ? "" : ", ") + k + "=" + format_param_value(v);
  return s;
}

// Key reference pointer of a --param key: array indices become "N" (/gnss/outages/N/duration_s).
std::string reference_pointer(const std::string& pointer) {
  std::string out;
  std::size_t i = 0;
  while (i < pointer.size()) {
    const std::size_t j = pointer.find('/', i + 1);
    const std::string part = pointer.substr(i + 1, j == std::string::npos ? std::string::npos : j - i - 1);
    const bool index = !part.empty() && std::all_of(part.begin(), part.end(), [](unsigned char c) { return std::isdigit(c); });
    out += "/" + (index ? std::string("N") : part);
    if (j == std::string::npos) break;
    i = j;
  }
  return out;
}

bool is_integer_key(const std::string& key) {
  static const std::vector<KeyDoc> reference = scenario_key_reference();
  std::string pointer;
  try {
    pointer = reference_pointer(parse_set_override(key + "=0").pointer);
  } catch (const std::exception&) {
    return false;  // an unparsable key is reported when the points are validated
  }
  for (const auto& k : reference)
    if (k.pointer == pointer) return k.type == "integer";
  return false;
}

}  // namespace

std::vector<std::string> SweepSpec::validate() const {
  std::vector<std::string> bad;
  if (params.empty()) bad.push_back("params: expected at least one --param key=values, found none");
  if (!sample.empty() && sample != "lhs" && sample != "sobol")
    bad.push_back("sample: expected lhs or sobol, found \"" + sample + "\"");
  if (!sample.empty() && points == 0) bad.push_back("points: expected > 0 with --sample, found 0");
  return bad;
}

SweepPlan make_sweep_plan(const SweepSpec& spec) {
  const auto bad = spec.validate();
  if (!bad.empty()) throw std::invalid_argument("sweep: " + bad.front());
  SweepPlan plan;
  std::vector<eval::ParamValues> grid;
  std::vector<eval::ParamRange> ranges;
  for (const auto& arg : spec.params) {
    const auto [key, text] = split_param(arg);
    for (const auto& n : plan.param_names)
      if (n == key) throw std::invalid_argument("--param: expected each key once, found \"" + key + "\" twice");
    plan.param_names.push_back(key);
    try {
      if (spec.sample.empty()) grid.push_back({key, eval::parse_param_values(text)});
      else {
        ranges.push_back(eval::parse_param_range(key, text));
        ranges.back().integer = ranges.back().levels.empty() && is_integer_key(key);
      }
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument("--param " + arg + ": " + e.what());
    }
  }
  if (spec.sample.empty()) {
    plan.kind = "grid";
    plan.points = eval::grid_points(grid);
  } else {
    plan.kind = "sampled";
    const auto kind = spec.sample == "sobol" ? eval::DesignKind::Sobol : eval::DesignKind::LatinHypercube;
    auto design = eval::sampled_points(ranges, spec.points, kind, spec.design_seed);
    plan.points = std::move(design.points);
    plan.saltelli = design.layout;
  }
  return plan;
}

std::string format_param_value(double value) {
  if (std::isfinite(value) && value == std::round(value) && std::fabs(value) < 9e15) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", value);
    return buf;
  }
  return json(value).dump();  // shortest round-trip
}

std::string format_param_value(const json& value) {
  if (value.is_number()) return format_param_value(value.get<double>());
  if (value.is_string()) {
    const std::string& s = value.get_ref<const std::string&>();
    const json as_literal = json::parse(s, nullptr, /*allow_exceptions=*/false);
    return as_literal.is_discarded() ? s : value.dump();
  }
  return value.dump();
}

std::vector<SetOverride> point_overrides(const eval::ParamPoint& point) {
  std::vector<SetOverride> out;
  for (const auto& [key, value] : point) out.push_back(parse_set_override(key + "=" + format_param_value(value)));
  return out;
}

std::vector<std::string> replaced_draw_keys(const std::vector<SweepPointScenario>& points) {
  std::vector<std::string> keys;
  for (const auto& p : points)
    for (const auto& k : p.replaced_draws)
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  return keys;
}

std::string replaced_draws_note(const std::vector<std::string>& keys) {
  std::string out;
  for (const auto& k : keys)
    out += "note: the sweep value of " + k + " replaces its monte_carlo.vary draw at every point (the other draws "
           "and the run seeds are the same at every point)\n";
  return out;
}

std::vector<SweepPointScenario> resolve_sweep_points(const ScenarioDocument& doc, const SweepPlan& plan) {
  std::vector<SweepPointScenario> out;
  out.reserve(plan.points.size());
  for (std::size_t k = 0; k < plan.points.size(); ++k) {
    try {
      const auto overrides = point_overrides(plan.points[k]);
      ScenarioDocument d = apply_overrides(doc, overrides);
      Scenario s = parse_scenario(d);
      // A swept key that monte_carlo.vary draws keeps the sweep's value in every run
      // (scenario_for_run); without that the draw would overwrite it and the sweep would
      // silently measure nothing.
      std::vector<std::string> replaced;
      for (const auto& v : s.monte_carlo.parsed_vary)
        for (const auto& o : overrides)
          if (replaces_draw(o.pointer, v.pointer) && std::find(replaced.begin(), replaced.end(), v.key) == replaced.end())
            replaced.push_back(v.key);
      out.push_back({std::move(d), std::move(s), overrides, std::move(replaced)});
    } catch (const ScenarioError& e) {
      throw std::invalid_argument("sweep point " + std::to_string(k) + " (" + point_label(plan.points[k]) +
                                  "): " + e.what());
    }
  }
  return out;
}

json sweep_definition(const std::string& scenario_name, const SweepSpec& spec, const SweepPlan& plan,
                      const SweepRunOptions& opt, const Scenario& base) {
  json pts = json::array();
  for (const auto& p : plan.points) pts.push_back(p);
  return {{"scenario", scenario_name}, {"kind", plan.kind}, {"params", spec.params}, {"sample", spec.sample},
          {"budget", spec.points},     {"design_seed", spec.design_seed}, {"runs", opt.runs},
          {"master_seed", opt.master_seed}, {"points", pts}, {"resolved", scenario_to_json(base)}};
}

json run_sweep(const std::string& out_dir, const std::string& scenario_name, const SweepPlan& plan,
               const std::vector<SweepPointScenario>& points, const SweepRunOptions& opt) {
  if (points.size() != plan.points.size()) throw std::invalid_argument("run_sweep: points do not match the plan");
  WorldCache worlds;  // shared over points: a point that does not change the world reuses it
  std::vector<eval::SweepPoint> results;
  results.reserve(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    const std::string dir = out_dir + "/points/" + std::to_string(k);
    std::filesystem::create_directories(dir);
    const auto& doc = points[k].doc;
    const auto& base = points[k].base;
    // Same batch definition as `winta mc` writes, so a point directory is a plain batch directory
    // (winta merge / report / mc --resume accept it).
    const json batch = {{"scenario", base.name}, {"runs", opt.runs}, {"master_seed", opt.master_seed},
                        {"shard", {0, 1}}, {"resolved", scenario_to_json(base)}};
    io::write_file_atomic(dir + "/batch.json", batch.dump(2) + "\n");
    const json point = {{"index", k}, {"params", plan.points[k]}, {"replaced_draws", points[k].replaced_draws}};
    io::write_file_atomic(dir + "/point.json", point.dump(2) + "\n");

    BatchOptions bo;
    bo.runs = opt.runs;
    bo.master_seed = opt.master_seed;
    bo.threads = std::max(1, opt.threads);
    bo.progress = opt.progress;
    bo.runs_path = dir + "/runs.jsonl";
    bo.nees_path = dir + "/nees_epochs.jsonl";
    const auto report = run_batch(bo, [&](std::uint64_t index, std::uint64_t seed) {
      Scenario s;
      try {
        s = scenario_for_run(doc, base, seed, points[k].fixed);
      } catch (const ScenarioError& e) {
        return RunOutput{eval::to_json(eval::failed_run(index, seed, std::string("scenario draw: ") + e.what())), ""};
      }
      const auto world = worlds.get(s);
      return batch_run_output(execute_run(s, *world, seed), index, s);
    });
    auto records = eval::read_runs_jsonl_file(bo.runs_path, /*tolerate_truncated_tail=*/true);
    write_batch_summary(dir, base.name, records);
    std::cerr << "sweep point " << k + 1 << "/" << points.size() << " (" << point_label(plan.points[k])
              << "): " << report.already_done << " done before, " << report.executed << " run now ("
              << report.failed << " failed)\n";
    results.push_back({plan.points[k], std::move(records)});
  }

  eval::SweepOptions so;
  so.bootstrap.resamples = opt.bootstrap_resamples;
  json sweep = eval::make_sweep_json(results, so, plan.saltelli);
  const auto replaced = replaced_draw_keys(points);
  sweep["replaced_draws"] = replaced;
  sweep["scenario"] = scenario_name;
  sweep["runs_per_point"] = opt.runs;
  sweep["master_seed"] = opt.master_seed;
  io::write_file_atomic(out_dir + "/sweep.json", sweep.dump(2) + "\n");
  std::string head = "# Sweep: " + scenario_name + "\n\n" + std::to_string(plan.points.size()) + " points x " +
                     std::to_string(opt.runs) + " runs, master seed " + std::to_string(opt.master_seed) +
                     " (the same run seeds at every point).\n\n";
  for (const auto& k : replaced)
    head += "- " + k + ": the sweep value replaces the monte_carlo.vary draw (the other draws are unchanged).\n";
  if (!replaced.empty()) head += "\n";
  io::write_file_atomic(out_dir + "/sweep.md", head + eval::sweep_markdown(sweep));
  return sweep;
}

}  // namespace winta::app

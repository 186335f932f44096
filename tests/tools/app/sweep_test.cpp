// Sweep planning: --param parsing into grid / Saltelli points, --set literals of point values,
// validation of every point before anything runs.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "app/monte_carlo.h"
#include "app/scenario.h"
#include "app/scenario_document.h"
#include "app/sweep.h"

namespace winta::app {
namespace {

const std::string kScenario = std::string(WINTA_SOURCE_DIR) + "/tests/tools/cli/data/sweep_short.json";

TEST(SweepPlan, GridIsCartesianProductFirstParamSlowest) {
  SweepSpec spec;
  spec.params = {"gnss.outages.0.duration_s=2,4", "estimator.initial_heading_error_deg=0:10:5"};
  const SweepPlan plan = make_sweep_plan(spec);
  EXPECT_EQ(plan.kind, "grid");
  ASSERT_EQ(plan.points.size(), 6u);
  EXPECT_FALSE(plan.saltelli.has_value());
  EXPECT_EQ(plan.param_names, (std::vector<std::string>{"gnss.outages.0.duration_s", "estimator.initial_heading_error_deg"}));
  auto at = [&](std::size_t i, const char* k) { return plan.points[i].at(k).get<double>(); };
  EXPECT_DOUBLE_EQ(at(0, "gnss.outages.0.duration_s"), 2.0);
  EXPECT_DOUBLE_EQ(at(0, "estimator.initial_heading_error_deg"), 0.0);
  EXPECT_DOUBLE_EQ(at(2, "estimator.initial_heading_error_deg"), 10.0);
  EXPECT_DOUBLE_EQ(at(3, "gnss.outages.0.duration_s"), 4.0);
  EXPECT_DOUBLE_EQ(at(3, "estimator.initial_heading_error_deg"), 0.0);
}

TEST(SweepPlan, SampledIsSaltelliDesignWithinRanges) {
  SweepSpec spec;
  spec.params = {"a=1:2", "b=10:20"};
  spec.sample = "sobol";
  spec.points = 40;  // d = 2 -> N = 10 base rows, 10 * (2 + 2) = 40 points
  const SweepPlan plan = make_sweep_plan(spec);
  EXPECT_EQ(plan.kind, "sampled");
  ASSERT_TRUE(plan.saltelli.has_value());
  EXPECT_EQ(plan.saltelli->n_base, 10u);
  ASSERT_EQ(plan.points.size(), 40u);
  for (const auto& p : plan.points) {
    EXPECT_GE(p.at("a").get<double>(), 1.0);
    EXPECT_LE(p.at("a").get<double>(), 2.0);
    EXPECT_GE(p.at("b").get<double>(), 10.0);
    EXPECT_LE(p.at("b").get<double>(), 20.0);
  }
}

TEST(SweepPlan, SampledIntegerKeysDrawIntegersAndListsDrawLevels) {
  SweepSpec spec;
  spec.params = {"estimator.winta.window_size=3:20", "imu.preset=adis16465,hg4930,bmi088", "imu.noise_scale=0.5:2"};
  spec.sample = "sobol";
  spec.points = 50;  // d = 3 -> N = 10
  const SweepPlan plan = make_sweep_plan(spec);
  std::set<std::string> presets;
  for (const auto& p : plan.points) {
    const auto& n = p.at("estimator.winta.window_size");
    EXPECT_TRUE(n.is_number_integer()) << n;
    EXPECT_GE(n.get<int>(), 3);
    EXPECT_LE(n.get<int>(), 20);
    presets.insert(p.at("imu.preset").get<std::string>());
    EXPECT_TRUE(p.at("imu.noise_scale").is_number_float());
  }
  EXPECT_EQ(presets.size(), 3u);
}

TEST(SweepPlan, BadParamsNameTheText) {
  SweepSpec spec;
  EXPECT_THROW(make_sweep_plan(spec), std::invalid_argument);  // no --param
  spec.params = {"novalue"};
  EXPECT_THROW(make_sweep_plan(spec), std::invalid_argument);
  spec.params = {"a=1,x"};
  try {
    make_sweep_plan(spec);
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("a=1,x"), std::string::npos) << e.what();
  }
  spec.params = {"a=1,2", "a=3"};
  EXPECT_THROW(make_sweep_plan(spec), std::invalid_argument);  // key twice
  spec.params = {"a=1:2"};
  spec.sample = "lhs";
  spec.points = 0;
  EXPECT_THROW(make_sweep_plan(spec), std::invalid_argument);  // no budget
}

TEST(SweepPlan, ValuesFormatLikeTheCommandLine) {
  EXPECT_EQ(format_param_value(30.0), "30");
  EXPECT_EQ(format_param_value(-2.0), "-2");
  EXPECT_EQ(format_param_value(0.25), "0.25");
  EXPECT_EQ(format_param_value(0.1), "0.1");
  EXPECT_EQ(format_param_value(nlohmann::json("hg4930")), "hg4930");
  EXPECT_EQ(format_param_value(nlohmann::json("true")), "\"true\"");  // the string, not the boolean
  EXPECT_EQ(format_param_value(nlohmann::json(false)), "false");
  const auto o = point_overrides({{"gnss.outages.0.duration_s", 4.0}, {"imu.preset", "hg4930"},
                                  {"estimator.winta_consistent.discount_reused_gnss", false}});
  ASSERT_EQ(o.size(), 3u);
  EXPECT_EQ(o[0].pointer, "/estimator/winta_consistent/discount_reused_gnss");
  EXPECT_EQ(o[0].value, nlohmann::json(false));
  EXPECT_EQ(o[1].pointer, "/gnss/outages/0/duration_s");
  EXPECT_EQ(o[1].value, nlohmann::json(4));
  EXPECT_EQ(o[2].value, nlohmann::json("hg4930"));
}

TEST(SweepPoints, StringsAndBooleansAreValidatedLikeSet) {
  const ScenarioDocument doc = load_scenario_document(kScenario);
  SweepSpec spec;
  spec.params = {"imu.preset=hg4930,bmi088", "estimator.winta_consistent.discount_reused_gnss=true,false"};
  const auto ok = resolve_sweep_points(doc, make_sweep_plan(spec));
  ASSERT_EQ(ok.size(), 4u);
  EXPECT_EQ(ok[3].base.imu.preset, "bmi088");
  EXPECT_FALSE(ok[3].base.estimator.options.winta.discount_reused_gnss);
  // a bad value exits 2 naming the point and the key, like --set
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"imu.preset=hg4930,no_such_imu", "sweep point 1"},
      {"estimator.winta_consistent.discount_reused_gnss=yes,no", "/estimator/winta_consistent/discount_reused_gnss"}};
  for (const auto& [text, expected] : bad) {
    spec.params = {text};
    try {
      resolve_sweep_points(doc, make_sweep_plan(spec));
      FAIL() << "expected a throw for " << text;
    } catch (const std::invalid_argument& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(expected), std::string::npos) << m;
      EXPECT_NE(m.find(text.substr(0, text.find('=')) == "imu.preset" ? "/imu/preset" : "sweep point 0"),
                std::string::npos) << m;
    }
  }
  // mixed kinds are refused when the plan is made (a typo, not a value to validate)
  spec.params = {"estimator.winta_consistent.discount_reused_gnss=true,maybe"};
  EXPECT_THROW(make_sweep_plan(spec), std::invalid_argument);
}

TEST(SweepPoints, EveryPointIsValidatedBeforeRunning) {
  const ScenarioDocument doc = load_scenario_document(kScenario);
  SweepSpec spec;
  spec.params = {"gnss.outages.0.duration_s=2,4"};
  const auto ok = resolve_sweep_points(doc, make_sweep_plan(spec));
  ASSERT_EQ(ok.size(), 2u);
  EXPECT_DOUBLE_EQ(ok[1].doc.resolved["gnss"]["outages"][0]["duration_s"].get<double>(), 4.0);

  // 20 s outage from 6 s does not end by the end of a 12 s run: point 1 is bad.
  spec.params = {"gnss.outages.0.duration_s=2,20"};
  try {
    resolve_sweep_points(doc, make_sweep_plan(spec));
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("sweep point 1"), std::string::npos) << m;
    EXPECT_NE(m.find("/gnss/outages/0/duration_s"), std::string::npos) << m;
  }
}

TEST(SweepPoints, SweepValueReplacesTheVaryDrawAndKeepsTheOtherDraws) {
  const ScenarioDocument doc = load_scenario_document(kScenario);
  SweepSpec spec;
  spec.params = {"imu.noise_scale=1,2"};  // also in monte_carlo.vary of the scenario
  const auto pts = resolve_sweep_points(doc, make_sweep_plan(spec));
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[1].replaced_draws, (std::vector<std::string>{"imu.noise_scale"}));
  EXPECT_EQ(replaced_draw_keys(pts), (std::vector<std::string>{"imu.noise_scale"}));
  EXPECT_NE(replaced_draws_note(replaced_draw_keys(pts)).find("imu.noise_scale replaces its monte_carlo.vary draw"),
            std::string::npos);
  const Scenario plain = parse_scenario(doc);
  for (std::uint64_t seed : {3u, 17u, 123456u}) {
    const Scenario drawn = scenario_for_run(doc, plain, seed);
    for (std::size_t k = 0; k < 2; ++k) {
      const Scenario s = scenario_for_run(pts[k].doc, pts[k].base, seed, pts[k].fixed);
      EXPECT_DOUBLE_EQ(s.imu.noise_scale, k == 0 ? 1.0 : 2.0);
      // common random numbers: the other key's draw is the one of the unswept batch
      EXPECT_DOUBLE_EQ(s.route.start_offset_m, drawn.route.start_offset_m);
    }
    EXPECT_NE(drawn.imu.noise_scale, 1.0);
  }
  // a fixed key inside a drawn object is put back over the draw
  EXPECT_TRUE(replaces_draw("/gnss/outages", "/gnss/outages/0/start_s"));
  EXPECT_FALSE(replaces_draw("/gnss/outages/0/start_s", "/gnss/outages"));
  EXPECT_FALSE(replaces_draw("/imu/noise", "/imu/noise_scale"));
}

}  // namespace
}  // namespace winta::app

#include "evaluation/sweep.h"

#include <gtest/gtest.h>

#include "evaluation/sobol_indices.h"

namespace winta::eval {
namespace {

std::vector<RunRecord> batch_at(double value, std::size_t runs) {
  std::vector<RunRecord> out;
  for (std::size_t i = 0; i < runs; ++i) {
    RunRecord r;
    r.run = i;
    r.seed = i;
    // common random numbers: the per-run offset is the same at every point
    r.methods["winta_gil"]["heading_rmse_deg"] = value + 0.01 * static_cast<double>(i);
    r.methods["winta_gil"]["failed"] = 0.0;
    out.push_back(r);
  }
  return out;
}

TEST(Sweep, GridTable) {
  std::vector<SweepPoint> pts;
  for (double v : {1.0, 2.0}) pts.push_back({{{"gnss.sigma_m", v}}, batch_at(v, 5)});
  // a second method 0.5 worse in every run, plus noise that cancels in the pairing
  for (auto& p : pts)
    for (auto& r : p.runs) r.methods["baseline"]["heading_rmse_deg"] = r.methods["winta_gil"]["heading_rmse_deg"] + 0.5;
  SweepOptions o;
  o.bootstrap.resamples = 200;
  const nlohmann::json j = make_sweep_json(pts, o);
  EXPECT_EQ(j["kind"], "grid");
  EXPECT_EQ(j["params"][0], "gnss.sigma_m");
  ASSERT_EQ(j["points"].size(), 2u);
  EXPECT_NEAR(j["points"][1]["methods"]["winta_gil"]["heading_rmse_deg"]["mean"].get<double>(), 2.02, 1e-12);
  const std::string md = sweep_table_markdown(j, "winta_gil", "heading_rmse_deg");
  EXPECT_NE(md.find("| gnss.sigma_m |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 | 2 | 2.02 |"), std::string::npos) << md;
  // paired differences run by run: exactly -0.5 in every run at every point
  const auto& d = j["points"][1]["paired"]["winta_gil_vs_baseline"]["heading_rmse_deg"];
  EXPECT_NEAR(d["mean_diff"].get<double>(), -0.5, 1e-12);
  EXPECT_NEAR(d["ci95"][0].get<double>(), -0.5, 1e-12);
  EXPECT_DOUBLE_EQ(d["win_rate"].get<double>(), 1.0);
  EXPECT_EQ(d["n"].get<std::size_t>(), 5u);
  EXPECT_LT(d["wilcoxon_p"].get<double>(), 0.1);  // exact: 2 / 2^5
  EXPECT_FALSE(j["points"][1]["paired"].contains("winta_gil_consistent_vs_baseline"));  // absent method: skipped
  EXPECT_NE(sweep_markdown(j).find("heading_rmse_deg: winta_gil_vs_baseline (paired"), std::string::npos);
}

// A point where the two methods agree in every run: "5 of 5" identical runs and no p-value.
TEST(Sweep, IdenticalRunsHaveNoPValue) {
  std::vector<SweepPoint> pts;
  for (double v : {1.0, 2.0}) pts.push_back({{{"gnss.sigma_m", v}}, batch_at(v, 5)});
  for (auto& p : pts)
    for (auto& r : p.runs)
      r.methods["baseline"]["heading_rmse_deg"] =
          r.methods["winta_gil"]["heading_rmse_deg"] + (p.params.at("gnss.sigma_m") == 2.0 ? 0.5 : 0.0);
  SweepOptions o;
  o.bootstrap.resamples = 50;
  const nlohmann::json j = make_sweep_json(pts, o);
  EXPECT_EQ(j["points"][0]["paired"]["winta_gil_vs_baseline"]["heading_rmse_deg"]["identical"], 5);
  EXPECT_EQ(j["points"][1]["paired"]["winta_gil_vs_baseline"]["heading_rmse_deg"]["identical"], 0);
  const std::string md = sweep_markdown(j);
  EXPECT_NE(md.find("| 0 | 1 | 0 | [0, 0] | 0 | -- | 0 | 5 | 5 of 5 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 | 2 | -0.5 | [-0.5, -0.5] | -0.5 | 0.0625 | 1 | 5 | 0 of 5 |"), std::string::npos) << md;
}

TEST(Sweep, StringAndBooleanParamsInTables) {
  std::vector<SweepPoint> pts;
  pts.push_back({{{"imu.preset", "hg4930"}, {"estimator.winta_consistent.discount_reused_gnss", true}}, batch_at(1.0, 3)});
  pts.push_back({{{"imu.preset", "bmi088"}, {"estimator.winta_consistent.discount_reused_gnss", false}}, batch_at(2.0, 3)});
  SweepOptions o;
  o.bootstrap.resamples = 50;
  const nlohmann::json j = make_sweep_json(pts, o);
  EXPECT_EQ(j["points"][1]["params"]["imu.preset"], "bmi088");
  const std::string md = sweep_table_markdown(j, "winta_gil", "heading_rmse_deg");
  EXPECT_NE(md.find("| 1 | false | bmi088 | 2.01 |"), std::string::npos) << md;
}

TEST(Sweep, SobolIndicesFromSaltelliDesign) {
  // metric = 2 u1 + u2 at each design point (additive: S1 = ST = 0.8, 0.2)
  const std::size_t n = 256;
  const SaltelliDesign d = make_saltelli_design(n, 2, DesignKind::Sobol, 3);
  std::vector<SweepPoint> pts;
  for (const auto& u : d.points) {
    pts.push_back({{{"a", u[0]}, {"b", u[1]}}, batch_at(2.0 * u[0] + u[1], 3)});
    for (auto& r : pts.back().runs) r.methods["baseline"]["heading_rmse_deg"] = 4.0 * u[1];  // diff = 2 u1 - 3 u2
  }
  SweepOptions o;
  o.bootstrap.resamples = 50;
  o.sobol.bootstrap_resamples = 100;
  const nlohmann::json j = make_sweep_json(pts, o, SaltelliLayout{n, {"a", "b"}});
  EXPECT_EQ(j["kind"], "sampled");
  const auto& s = j["sobol"]["heading_rmse_deg"]["winta_gil"];
  // wiring: identical to sobol_indices() on the per-point means
  std::vector<double> y;
  for (const auto& p : pts)
    y.push_back(p.runs.size() ? 2.0 * p.params.at("a").get<double>() + p.params.at("b").get<double>() + 0.01 : 0.0);
  const auto direct = sobol_indices(y, n, 2, o.sobol);
  EXPECT_NEAR(s["a"]["S1"].get<double>(), direct[0].s1, 1e-9);
  EXPECT_NEAR(s["b"]["ST"].get<double>(), direct[1].st, 1e-9);
  // and close to the analytic values (N = 256 base rows)
  EXPECT_NEAR(s["a"]["S1"].get<double>(), 0.8, 0.05);
  EXPECT_NEAR(s["b"]["ST"].get<double>(), 0.2, 0.05);
  EXPECT_EQ(s["a"]["S1_ci"].size(), 2u);
  EXPECT_LT(s["a"]["S1_ci"][0].get<double>(), s["a"]["S1"].get<double>());
  EXPECT_GT(s["a"]["S1_ci"][1].get<double>(), s["a"]["S1"].get<double>());
  // Sobol indices of the paired difference 2 u1 - 3 u2 (+ const): S = 4/13, 9/13
  const auto& sp = j["sobol_paired"]["heading_rmse_deg"]["winta_gil_vs_baseline"];
  EXPECT_NEAR(sp["a"]["S1"].get<double>(), 4.0 / 13.0, 0.05);
  EXPECT_NEAR(sp["b"]["ST"].get<double>(), 9.0 / 13.0, 0.05);
  EXPECT_THROW(make_sweep_json(pts, o, SaltelliLayout{n + 1, {"a", "b"}}), std::runtime_error);
  const std::string md = sweep_markdown(j);
  EXPECT_NE(md.find("### Sobol indices of heading_rmse_deg (winta_gil)"), std::string::npos) << md;
  EXPECT_NE(md.find("| a | 0.8"), std::string::npos) << md;
}

}  // namespace
}  // namespace winta::eval

#include "evaluation/sweep_design.h"

namespace winta::eval {
namespace {

TEST(SweepDesign, ParseValuesAndRanges) {
  using J = std::vector<nlohmann::json>;
  EXPECT_EQ(parse_param_values("1,2.5,4"), (J{1, 2.5, 4}));
  EXPECT_EQ(parse_param_values("0:1:0.25"), (J{0.0, 0.25, 0.5, 0.75, 1.0}));
  const auto v = parse_param_values("0:1:0.1");  // 1.0 kept despite rounding of 10 * 0.1
  ASSERT_EQ(v.size(), 11u);
  EXPECT_NEAR(v.back().get<double>(), 1.0, 1e-12);
  EXPECT_EQ(parse_param_values("adis16465,hg4930,bmi088"), (J{"adis16465", "hg4930", "bmi088"}));
  EXPECT_EQ(parse_param_values("true,false"), (J{true, false}));
  EXPECT_EQ(parse_param_values("os1-64"), (J{"os1-64"}));
  EXPECT_EQ(parse_param_values("\"true\",x"), (J{"true", "x"}));  // quoted: the string, not the boolean
  EXPECT_THROW(parse_param_values("1,x"), std::runtime_error);      // number among strings: a typo
  EXPECT_THROW(parse_param_values("true,hg4930"), std::runtime_error);
  EXPECT_THROW(parse_param_values("1,,2"), std::runtime_error);
  EXPECT_THROW(parse_param_values("1:0:0.1"), std::runtime_error);
  EXPECT_THROW(parse_param_values("0:1"), std::runtime_error);
  const ParamRange r = parse_param_range("imu.scale", "0.5:2");
  EXPECT_EQ(r.lo, 0.5);
  EXPECT_EQ(r.hi, 2.0);
  EXPECT_THROW(parse_param_range("x", "2:1"), std::runtime_error);
  const ParamRange lv = parse_param_range("imu.preset", "hg4930,bmi088,adis16465");
  EXPECT_EQ(lv.levels.size(), 3u);
  EXPECT_EQ(value_at_unit(lv, 0.0), "hg4930");
  EXPECT_EQ(value_at_unit(lv, 0.5), "bmi088");
  EXPECT_EQ(value_at_unit(lv, 1.0), "adis16465");
  ParamRange in = parse_param_range("n", "3:20");
  in.integer = true;
  EXPECT_EQ(value_at_unit(in, 0.0), 3);
  EXPECT_EQ(value_at_unit(in, 0.999), 20);
  EXPECT_EQ(value_at_unit(in, 1.0), 20);
  EXPECT_TRUE(value_at_unit(in, 0.5).is_number_integer());
}

TEST(SweepDesign, GridIsCartesianFirstSlowest) {
  const auto g = grid_points({{"a", {1, 2}}, {"b", {10, 20, 30}}});
  ASSERT_EQ(g.size(), 6u);
  EXPECT_EQ(g[0].at("a"), 1);
  EXPECT_EQ(g[0].at("b"), 10);
  EXPECT_EQ(g[2].at("b"), 30);
  EXPECT_EQ(g[3].at("a"), 2);
}

TEST(SweepDesign, SampledPointsFormASaltelliDesignInRange) {
  const SampledDesign s = sampled_points({{"a", 1.0, 3.0, false, {}}, {"b", -1.0, 0.0, false, {}}}, 100, DesignKind::LatinHypercube, 9);
  EXPECT_EQ(s.layout.n_base, 25u);  // 100 / (2 + 2)
  ASSERT_EQ(s.points.size(), 100u);
  for (const auto& p : s.points) {
    EXPECT_GE(p.at("a"), 1.0);
    EXPECT_LE(p.at("a"), 3.0);
    EXPECT_GE(p.at("b"), -1.0);
    EXPECT_LE(p.at("b"), 0.0);
  }
  // AB_1 row r = A row r with a taken from B row r
  EXPECT_EQ(s.points[50].at("a"), s.points[25].at("a"));  // (AB_1 row 0 = point 50, B row 0 = point 25)
  EXPECT_EQ(s.points[50].at("b"), s.points[0].at("b"));
}

}  // namespace
}  // namespace winta::eval

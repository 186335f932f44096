// End-to-end of the evaluation part: synthetic runs -> metrics -> runs.jsonl -> summary.json,
// summary.md/.tex, series files, sweep.json -> report.py (headless matplotlib) -> report.md and
// the self-contained report.html.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/random.h"
#include "core/rotation.h"
#include "evaluation/gnss_outages.h"
#include "evaluation/metrics.h"
#include "evaluation/report_series.h"
#include "evaluation/summary.h"
#include "evaluation/summary_tables.h"
#include "evaluation/sweep.h"

namespace winta::eval {
namespace {
namespace fs = std::filesystem;

// 60 s on a 40 m circle at 4 m/s, truth at 100 Hz.
TruthTrajectory circle_truth() {
  TruthTrajectory t;
  for (int i = 0; i <= 6000; ++i) {
    TruthSample s;
    s.t_s = i * 0.01;
    const double a = 0.1 * s.t_s;
    s.p_n_m = Eigen::Vector3d(40.0 * std::sin(a), 40.0 * (1.0 - std::cos(a)), 0.0);
    s.q_n_b = quat_from_euler(0.0, 0.0, a);
    t.samples.push_back(s);
  }
  return t;
}

// 10 Hz estimate with a heading error that decays from e0_deg with time constant tau_s and a
// random-walk position error; position-only methods carry no attitude.
Trajectory estimate(const TruthTrajectory& truth, const std::string& method, double e0_deg, double tau_s,
                    double pos_sigma_m, Rng& rng, bool attitude = true) {
  Trajectory e;
  e.method = method;
  Eigen::Vector3d drift = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < truth.samples.size(); i += 10) {
    const TruthSample& g = truth.samples[i];
    PoseSample s;
    s.t_s = g.t_s;
    drift += pos_sigma_m * Eigen::Vector3d(rng.normal(), rng.normal(), 0.1 * rng.normal());
    s.p_n_m = g.p_n_m + drift;
    const double err = e0_deg * std::exp(-g.t_s / tau_s) + 0.02 * rng.normal();
    s.q_n_b = quat_from_euler(0.0, 0.0, yaw_from_quat(g.q_n_b) + err * kDegToRad);
    s.has_attitude = attitude;
    e.samples.push_back(s);
  }
  return e;
}

std::vector<GnssSample> gnss_epochs(const TruthTrajectory& truth) {
  std::vector<GnssSample> out;
  for (int t = 0; t <= 60; ++t) {
    if (t >= 25 && t < 35) continue;  // outage
    GnssSample g;
    g.t_s = t;
    g.p_n_m = truth.interpolate(t).p_n_m;
    g.status = t >= 45 && t < 48 ? GnssStatus::Float : GnssStatus::Fix;
    out.push_back(g);
  }
  return out;
}

TEST(Report, EndToEndFromMetricsToFigures) {
  const fs::path dir = fs::path(WINTA_BINARY_DIR) / "test_output" / "eval_report";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const TruthTrajectory truth = circle_truth();
  const auto gnss = gnss_epochs(truth);
  EvaluationContext ctx;
  ctx.motion_onset_s = 0.0;
  ctx.gnss_outages_s = derive_gnss_outages(gnss, {});
  ASSERT_EQ(ctx.gnss_outages_s.size(), 2u);

  std::vector<RunRecord> records;
  {
    std::ofstream runs(dir / "runs.jsonl");
    for (std::uint64_t run = 0; run < 12; ++run) {
      Rng rng(derive_run_seed(1, run), RandomStream::Estimator);
      const std::vector<Trajectory> methods = {
          estimate(truth, "winta_gil", 2.0, 2.0, 0.002, rng), estimate(truth, "baseline", 2.0, 10.0, 0.003, rng),
          estimate(truth, "lio_only", 2.0, 1e9, 0.004, rng), estimate(truth, "gnss_only", 0.0, 1.0, 0.02, rng, false)};
      RunRecord r;
      r.run = run;
      r.seed = derive_run_seed(1, run);
      for (const Trajectory& t : methods) {
        const MethodMetrics m = evaluate_trajectory(t, truth, ctx);
        r.methods[t.method] = m.values;
      }
      runs << to_json_line(r) << '\n';
      records.push_back(r);
      if (run < 3) write_run_series((dir / "series" / std::to_string(run)).string(), truth, methods, gnss, ctx);
    }
  }
  const nlohmann::json summary = summarize_batch(records);
  std::ofstream(dir / "summary.json") << summary.dump(1) << '\n';
  {
    std::ofstream md(dir / "summary.md");
    write_summary_markdown(md, {{"circle", summary}});
    std::ofstream tex(dir / "summary.tex");
    write_summary_latex(tex, {{"circle", summary}});
  }
  // WinTA-GIL converges fastest by construction: the summary must say so
  EXPECT_LT(summary["methods"]["winta_gil"]["startup_heading_rmse_deg"]["mean"].get<double>(),
            summary["methods"]["baseline"]["startup_heading_rmse_deg"]["mean"].get<double>());
  EXPECT_DOUBLE_EQ(summary["paired"]["winta_gil_vs_lio_only"]["heading_rmse_deg"]["win_rate"].get<double>(), 1.0);
  EXPECT_FALSE(summary["methods"]["gnss_only"].contains("heading_rmse_deg"));
  EXPECT_TRUE(summary["methods"]["winta_gil"].contains("recovery_heading_rmse_deg"));

  std::vector<SweepPoint> pts;
  for (double a : {0.5, 1.0}) {
    for (double b : {1.0, 2.0, 3.0}) {
      SweepPoint p;
      p.params = {{"noise", a}, {"speed", b}};
      p.runs = records;
      for (auto& r : p.runs) r.methods["winta_gil"]["heading_rmse_deg"] *= a * b;
      pts.push_back(p);
    }
  }
  SweepOptions so;
  so.bootstrap.resamples = 100;
  so.metrics = {"heading_rmse_deg"};  // keeps the figure count (and test time) small
  std::ofstream(dir / "sweep.json") << make_sweep_json(pts, so).dump(1) << '\n';

  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  const std::string cmd = "/usr/bin/python3 " + std::string(WINTA_SOURCE_DIR) + "/evaluation/report/report.py " +
                          dir.string() + " > " + (dir / "report.log").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << (dir / "report.log");
  ASSERT_TRUE(fs::exists(dir / "report.md"));
  for (const char* f : {"heading_error_vs_time", "trajectory", "dist_heading_rmse_deg", "heatmap_heading_rmse_deg",
                        "tornado_heading_rmse_deg"}) {
    EXPECT_TRUE(fs::exists(dir / "figures" / (std::string(f) + ".png"))) << f;
    EXPECT_TRUE(fs::exists(dir / "figures" / (std::string(f) + ".svg"))) << f;
  }
  // winta's own names on the page, the published programs only as references
  std::ifstream md_in(dir / "report.md");
  const std::string md((std::istreambuf_iterator<char>(md_in)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("| LIO only (paper: Fast-LIO) |"), std::string::npos) << md;
  EXPECT_EQ(md.find("| Fast-LIO |"), std::string::npos) << md;
  EXPECT_NE(md.find("3 of the batch's 12 runs have saved time series"), std::string::npos) << md;
  // report.html: every figure embedded, nothing fetched
  std::ifstream html_in(dir / "report.html");
  const std::string html((std::istreambuf_iterator<char>(html_in)), std::istreambuf_iterator<char>());
  std::size_t embedded = 0, pngs = 0;
  for (std::size_t at = html.find("src=\"data:image/png;base64,"); at != std::string::npos;
       at = html.find("src=\"data:image/png;base64,", at + 1))
    ++embedded;
  for (const auto& e : fs::directory_iterator(dir / "figures")) pngs += e.path().extension() == ".png";
  EXPECT_EQ(embedded, pngs);
  EXPECT_GT(pngs, 5u);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  std::ifstream log(dir / "report.log");
  const std::string log_text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_EQ(log_text.find("failed"), std::string::npos) << log_text;
}

}  // namespace
}  // namespace winta::eval

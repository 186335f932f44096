#include "evaluation/summary.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "core/random.h"
#include "evaluation/summary_tables.h"

namespace winta::eval {
namespace {

std::vector<RunRecord> make_batch(std::size_t n) {
  std::vector<RunRecord> out;
  Rng rng(11);
  for (std::size_t i = 0; i < n; ++i) {
    RunRecord r;
    r.run = i;
    r.seed = derive_run_seed(7, i);
    const double base = rng.uniform(0.5, 2.0);
    r.methods["winta_gil"] = {{"heading_rmse_deg", 0.5 * base}, {"position_rmse_m", 0.06}, {"failed", 0.0}};
    r.methods["baseline"] = {{"heading_rmse_deg", base}, {"position_rmse_m", 0.10}, {"failed", 0.0}};
    r.methods["lio_only"] = {{"heading_rmse_deg", 2.0 * base}, {"position_rmse_m", 0.19}, {"failed", 0.0}};
    r.methods["gnss_only"] = {{"position_rmse_m", 1.26}, {"failed", 0.0}};
    if (i == 2) {  // one diverged KF-GINS run, the others fine
      r.methods["gnss_ins"] = {{"heading_rmse_deg", 500.0}, {"position_rmse_m", 2000.0}, {"failed", 1.0}};
    } else {
      r.methods["gnss_ins"] = {{"heading_rmse_deg", 1.5 * base}, {"position_rmse_m", 0.18}, {"failed", 0.0}};
    }
    out.push_back(r);
  }
  return out;
}

TEST(Summary, StatisticsFailuresAndPairedTests) {
  const auto batch = make_batch(5);
  const nlohmann::json s = summarize_batch(batch);
  EXPECT_EQ(s["runs"]["total"], 5);
  EXPECT_EQ(s["failures"]["gnss_ins"], 1);
  EXPECT_EQ(s["failures"]["winta_gil"], 0);
  // failed runs' values are left out
  EXPECT_EQ(s["methods"]["gnss_ins"]["heading_rmse_deg"]["n"], 4);
  EXPECT_DOUBLE_EQ(s["methods"]["winta_gil"]["position_rmse_m"]["mean"].get<double>(), 0.06);
  EXPECT_EQ(s["methods"]["winta_gil"]["position_rmse_m"]["ci95"].size(), 2u);
  EXPECT_FALSE(s["methods"]["winta_gil"].contains("failed"));
  // no attitude metric for the position-only method
  EXPECT_FALSE(s["methods"]["gnss_only"].contains("heading_rmse_deg"));
  // winta_gil better in all 5 runs: exact two-sided p = 2/32
  const auto& p = s["paired"]["winta_gil_vs_baseline"]["heading_rmse_deg"];
  EXPECT_DOUBLE_EQ(p["win_rate"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(p["wilcoxon_p"].get<double>(), 0.0625);
  EXPECT_LT(p["median_diff"].get<double>(), 0.0);
  // baseline is a reference too (ablation p-values against it)
  EXPECT_TRUE(s["paired"].contains("baseline_vs_lio_only"));
  EXPECT_FALSE(s["paired"]["winta_gil_vs_gnss_only"].contains("heading_rmse_deg"));
}

TEST(Summary, IndependentOfRecordOrderAndOfSharding) {
  auto batch = make_batch(40);
  const std::string ref = summarize_batch(batch).dump();
  Rng rng(5);
  for (int k = 0; k < 3; ++k) {
    for (std::size_t i = batch.size(); i > 1; --i) {
      std::swap(batch[i - 1], batch[static_cast<std::size_t>(rng.uniform_int(0, static_cast<int>(i - 1)))]);
    }
    EXPECT_EQ(summarize_batch(batch).dump(), ref);
  }
  // two shards (even/odd runs) merged give the same summary
  std::vector<RunRecord> even, odd;
  for (const auto& r : batch) (r.run % 2 ? odd : even).push_back(r);
  EXPECT_EQ(summarize_batch(merge_run_records({odd, even})).dump(), ref);
}

TEST(SummaryTables, MarkdownAndLatexLayout) {
  const nlohmann::json s = summarize_batch(make_batch(10));
  std::ostringstream md, tex;
  write_summary_markdown(md, {{"Seq_001", s}, {"Street02", s}});
  write_summary_latex(tex, {{"Seq_001", s}});
  const std::string m = md.str(), t = tex.str();
  // winta's own names, the published programs only as references
  EXPECT_NE(m.find("| Dataset | LIO only (paper: Fast-LIO) | GNSS/INS EKF (KF-GINS-style) | "
                   "Baseline (GNSS/IMU/LiDAR EKF) | WinTA-GIL | WinTA-GIL (consistent) |"),
            std::string::npos) << m;
  EXPECT_EQ(m.find("| Fast-LIO"), std::string::npos) << m;
  EXPECT_EQ(m.find("| KF-GINS"), std::string::npos) << m;
  EXPECT_NE(m.find("| Average |"), std::string::npos);
  EXPECT_NE(m.find("| Average | 2.24 | 1.75 | 1.12 | **0.56** | -- |"), std::string::npos) << m;
  EXPECT_NE(m.find("| Method | Position (m) | Yaw (deg) |"), std::string::npos) << m;
  // the RTK solution has no yaw: "--"; constant paired differences over 10 runs: exact p = 2 / 2^10
  EXPECT_NE(m.find("| RTK solution (paper: RTKLIB) | 1.26 (1.26) [1.26, 1.26], p=0.002 | -- |"), std::string::npos)
      << m;
  EXPECT_NE(m.find("| WinTA-GIL | **0.06** (0.06) [0.06, 0.06], p=0.002 |"), std::string::npos) << m;
  EXPECT_NE(t.find("\\toprule"), std::string::npos);
  EXPECT_NE(t.find("Seq\\_001"), std::string::npos);
  EXPECT_NE(t.find("\\textbf{"), std::string::npos);
  EXPECT_EQ(method_display_name("gnss_ins"), "GNSS/INS EKF (KF-GINS-style)");
  EXPECT_EQ(method_display_name("not_a_method"), "not_a_method");
}

// Every method of method_id.h has a label that is not a peer program's name alone.
TEST(MethodLabels, NineMethodsWithHonestNames) {
  const auto& labels = method_labels();
  ASSERT_EQ(labels.size(), 9u);
  for (const char* peer : {"Fast-LIO", "KF-GINS", "RTKLIB"}) {
    for (const auto& l : labels) {
      EXPECT_NE(l.label, peer) << l.id;
      const auto at = l.label.find(peer);
      if (at != std::string::npos) {  // only as a reference inside parentheses
        EXPECT_TRUE(l.label.find('(') < at && l.label.find(')') > at) << l.label;
      }
    }
  }
  int ablations = 0;
  for (const auto& l : labels) ablations += l.role == MethodRole::Ablation;
  EXPECT_EQ(ablations, 3);
  EXPECT_EQ(method_display_name("winta_gil_consistent"), "WinTA-GIL (consistent)");
}

// An ablation that changes nothing: "identical in 10 of 10 runs" and no p-value; one that
// changes 7 runs of 10: its p-value and "identical in 3 of 10 runs".
TEST(SummaryTables, IdenticalRunsAreSaidAndNotTested) {
  auto batch = make_batch(10);
  for (auto& r : batch) {
    r.methods["no_quality_filter"] = r.methods["baseline"];
    r.methods["half_weight"] = r.methods["baseline"];
    if (r.run >= 3) r.methods["half_weight"]["heading_rmse_deg"] *= 0.9;
  }
  const nlohmann::json s = summarize_batch(batch);
  EXPECT_EQ(s["paired"]["baseline_vs_no_quality_filter"]["heading_rmse_deg"]["identical"], 10);
  EXPECT_EQ(s["paired"]["baseline_vs_half_weight"]["heading_rmse_deg"]["identical"], 3);
  EXPECT_EQ(s["paired"]["winta_gil_vs_baseline"]["heading_rmse_deg"]["identical"], 0);
  std::ostringstream md;
  write_summary_markdown(md, {{"S", s}});
  const std::string m = md.str();
  const auto row = [&](const std::string& label) {
    const auto a = m.find("| " + label + " |", m.find("### Ablation"));
    return a == std::string::npos ? std::string() : m.substr(a, m.find('\n', a) - a);
  };
  const std::string nqf = row("Ablation: no GNSS quality filter"), hw = row("Ablation: half injection weight");
  ASSERT_FALSE(nqf.empty()) << m;
  ASSERT_FALSE(hw.empty()) << m;
  EXPECT_EQ(nqf.find("p="), std::string::npos) << nqf;
  EXPECT_NE(nqf.find("identical in 10 of 10 runs"), std::string::npos) << nqf;
  EXPECT_NE(hw.find("p=0.016, identical in 3 of 10 runs"), std::string::npos) << hw;
}

}  // namespace
}  // namespace winta::eval

// A batch's per-epoch NEES from its sidecar: the known answer (a consistent method inside at about
// the level's fraction of the epochs, an optimistic one almost never), the same bytes whatever order
// the lines are in, failed methods and runs without a line left out, a foreign sidecar refused.
#include "evaluation/nees_epochs_summary.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/random.h"
#include "evaluation/chi_square.h"
#include "evaluation/nees_epochs_log.h"

namespace winta::eval {
namespace {

// M runs of E epochs: method "consistent" draws chi2(dof) NEES, "optimistic" twice that.
struct Batch {
  std::vector<RunRecord> records;
  std::vector<std::string> lines;
};

Batch draw_batch(int M, int E, std::uint64_t seed) {
  Rng rng(seed);
  Batch b;
  const auto chi2 = [&](int dof) {
    double x = 0.0;
    for (int d = 0; d < dof; ++d) x += std::pow(rng.normal(), 2);
    return x;
  };
  for (int r = 0; r < M; ++r) {
    RunNeesEpochs n;
    n.run = static_cast<std::uint64_t>(r);
    n.seed = 1000 + n.run;
    n.period_s = 0.1;
    RunRecord rec;
    rec.run = n.run;
    rec.seed = n.seed;
    for (const char* m : {"consistent", "optimistic"}) {
      const double scale = std::string(m) == "optimistic" ? 2.0 : 1.0;
      NeesEpochSeries h, p;
      for (int k = 0; k < E; ++k) {
        h.epoch.push_back(k);
        h.nees.push_back(scale * chi2(1));
        p.epoch.push_back(k);
        p.nees.push_back(scale * chi2(3));
      }
      n.methods[m] = {at_float_precision(h), at_float_precision(p)};
      rec.methods[m] = {{"failed", 0.0}};
    }
    b.records.push_back(rec);
    b.lines.push_back(to_nees_line(n));
  }
  return b;
}

std::string write_lines(const std::string& name, const std::vector<std::string>& lines, const std::string& tail = "") {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream f(path, std::ios::binary);
  for (const auto& l : lines) f << l << "\n";
  f << tail;
  return path;
}

TEST(NeesEpochsSummary, AConsistentMethodIsInsideAtTheLevelAndAnOptimisticOneIsNot) {
  const int M = 20, E = 300;
  const Batch b = draw_batch(M, E, 41);
  const NeesBatchSummary s = summarize_nees_epochs(write_lines("nees_known.jsonl", b.lines), b.records);
  EXPECT_EQ(s.runs, static_cast<std::size_t>(M));
  EXPECT_EQ(s.period_s, 0.1);
  const MethodNeesSummary& c = s.methods.at("consistent");
  const MethodNeesSummary& o = s.methods.at("optimistic");
  ASSERT_EQ(c.heading.epochs, E);
  EXPECT_EQ(c.heading_runs, M);
  // M mean_k / scale ~ chi2(M dof): the fraction inside [lo, hi] is known in closed form
  const auto expected_inside = [&](double scale, double dof) {
    const auto [lo, hi] = nees_bounds(dof, M, 0.95);
    return chi_square_cdf(hi * M / scale, M * dof) - chi_square_cdf(lo * M / scale, M * dof);
  };
  const auto tol = [&](double p) { return 4.0 * std::sqrt(p * (1.0 - p) / E); };  // binomial, 4 sigma
  for (const auto& [q, dof] : {std::pair{&MethodNeesSummary::heading, 1.0}, std::pair{&MethodNeesSummary::position, 3.0}}) {
    const double pc = expected_inside(1.0, dof), po = expected_inside(2.0, dof);
    EXPECT_NEAR(pc, 0.95, 1e-9);
    EXPECT_NEAR((c.*q).fraction_inside, pc, tol(pc)) << "dof " << dof;
    EXPECT_NEAR((o.*q).fraction_inside, po, tol(po)) << "dof " << dof;
    EXPECT_LT(po, 0.5);
    EXPECT_NEAR((o.*q).fraction_above, 1.0 - po, tol(po)) << "dof " << dof;  // optimistic: above, not below
    EXPECT_EQ((c.*q).dof, dof);
  }

  // the same numbers as aggregating the series directly, in run order
  std::vector<NeesEpochSeries> direct;
  for (const auto& l : b.lines) direct.push_back(parse_nees_line(l).methods.at("consistent").position);
  const NeesEpochSummary d = aggregate_nees_epochs(direct, 3.0, 0.1);
  EXPECT_EQ(to_json(d).dump(), to_json(c.position).dump());

  const nlohmann::json j = nees_summary_json(s);
  EXPECT_EQ(j["methods"]["consistent"]["heading"]["epochs"], E);
  EXPECT_FALSE(j["methods"]["consistent"]["heading"].contains("mean"));  // no per-epoch arrays in summary.json
  EXPECT_EQ(nees_epochs_json(s)["methods"]["consistent"]["heading"]["mean"].size(), static_cast<std::size_t>(E));
  std::ostringstream md;
  write_nees_markdown(md, s);
  EXPECT_NE(md.str().find("| consistent |"), std::string::npos) << md.str();
}

TEST(NeesEpochsSummary, TheLineOrderOfTheSidecarDoesNotChangeABit) {
  const Batch b = draw_batch(12, 50, 42);
  std::vector<std::string> shuffled = b.lines;
  std::reverse(shuffled.begin(), shuffled.end());
  std::swap(shuffled[1], shuffled[5]);
  std::vector<RunRecord> records = b.records;
  std::reverse(records.begin(), records.end());
  const auto a = summarize_nees_epochs(write_lines("nees_order_a.jsonl", b.lines), b.records);
  const auto c = summarize_nees_epochs(write_lines("nees_order_c.jsonl", shuffled), records);
  EXPECT_EQ(nees_epochs_json(a).dump(), nees_epochs_json(c).dump());
}

TEST(NeesEpochsSummary, FailedMethodsRunsWithoutALineAndATornTailAreLeftOut) {
  Batch b = draw_batch(6, 20, 43);
  b.records[2].methods["optimistic"]["failed"] = 1.0;  // its metrics are left out of summary.json: so is its NEES
  std::vector<std::string> lines = b.lines;
  lines.erase(lines.begin() + 4);  // run 4: no line (a batch begun by an older winta)
  const std::string torn = b.lines[4].substr(0, 40);  // a killed writer's partial line, no '\n'
  const auto s = summarize_nees_epochs(write_lines("nees_left_out.jsonl", lines, torn), b.records);
  EXPECT_EQ(s.runs, 5u);
  EXPECT_EQ(s.runs_without_series, 1u);
  EXPECT_EQ(s.methods.at("consistent").heading_runs, 5);
  EXPECT_EQ(s.methods.at("optimistic").heading_runs, 4);
  EXPECT_EQ(s.methods.at("optimistic").heading.runs.front(), 4);
}

TEST(NeesEpochsSummary, TheSidecarOfAnotherBatchIsRefused) {
  Batch b = draw_batch(3, 5, 44);
  b.records[1].seed = 99;
  const std::string path = write_lines("nees_foreign.jsonl", b.lines);
  try {
    summarize_nees_epochs(path, b.records);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("run 1 has seed 1001"), std::string::npos) << e.what();
  }
  EXPECT_THROW(summarize_nees_epochs(path + ".missing", b.records), std::runtime_error);
}

}  // namespace
}  // namespace winta::eval

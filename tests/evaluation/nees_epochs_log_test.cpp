// The sidecar line of a run's per-epoch NEES: it reads back as the record written (float precision
// stated, epochs with gaps), names what is wrong in a bad line, and merges shards like runs.jsonl.
#include "evaluation/nees_epochs_log.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <stdexcept>

namespace winta::eval {
namespace {

NeesEpochSeries series(std::vector<long long> k, std::vector<double> v) {
  NeesEpochSeries s;
  s.epoch = std::move(k);
  s.nees = std::move(v);
  return s;
}

RunNeesEpochs example() {
  RunNeesEpochs r;
  r.run = 7;
  r.seed = 18446744073709551557ull;  // above 2^63: must survive as an unsigned integer
  r.period_s = 0.1;
  r.methods["baseline"].heading = at_float_precision(series({0, 1, 2, 5, 6, 9}, {0.5, 1.0 / 3.0, 2.0, 1e-9, 3e5, 1.25}));
  r.methods["baseline"].position = at_float_precision(series({3}, {4.2}));
  r.methods["gnss_only"].position = at_float_precision(series({10, 20}, {2.0, 0.1}));
  return r;
}

TEST(NeesEpochsLog, ALineReadsBackAsTheRecordWritten) {
  const RunNeesEpochs r = example();
  const std::string line = to_nees_line(r);
  EXPECT_EQ(line.rfind("{\"run\":7,\"seed\":18446744073709551557,\"period_s\":0.1,", 0), 0u) << line;
  // the gaps give spans [first, count]
  EXPECT_NE(line.find("\"epochs\":[[0,3],[5,2],[9,1]]"), std::string::npos) << line;
  EXPECT_EQ(line.find("\"heading\"", line.find("gnss_only")), std::string::npos);  // no heading: left out
  const RunNeesEpochs back = parse_nees_line(line);
  EXPECT_TRUE(back == r);
  EXPECT_EQ(to_nees_line(back), line);
  EXPECT_EQ(nees_line_run(line), 7u);
  EXPECT_EQ(nees_line_run("{\"seed\":1,\"run\":12}"), 12u);  // key order of another writer
}

TEST(NeesEpochsLog, ValuesAreKeptAtFloatPrecision) {
  const NeesEpochSeries s = at_float_precision(series({0, 1, 2}, {1.0 / 3.0, 1e300, 2.5}));
  EXPECT_EQ(s.nees[0], static_cast<double>(1.0f / 3.0f));
  EXPECT_NE(s.nees[0], 1.0 / 3.0);
  EXPECT_EQ(s.nees[1], static_cast<double>(FLT_MAX));  // beyond float range: the largest float
  EXPECT_EQ(s.nees[2], 2.5);
  RunNeesEpochs r;
  r.methods["m"].heading = s;
  EXPECT_TRUE(parse_nees_line(to_nees_line(r)) == r);
  RunNeesEpochs full = r;  // a value not rounded to float is not what the line holds
  full.methods["m"].heading.nees[0] = 1.0 / 3.0;
  EXPECT_FALSE(parse_nees_line(to_nees_line(full)) == full);
}

TEST(NeesEpochsLog, ABadLineNamesWhatIsWrong) {
  const auto what = [](const std::string& line) {
    try {
      parse_nees_line(line);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(what(R"({"seed":1,"period_s":0.1,"methods":{}})").find("'run'"), std::string::npos);
  EXPECT_NE(what(R"({"run":1,"seed":1,"period_s":0,"methods":{}})").find("period_s"), std::string::npos);
  EXPECT_NE(what(R"({"run":1,"seed":1,"period_s":0.1,"methods":{"m":{"heading":{"epochs":[[0,2]],"nees":[1]}}}})")
                .find("1 nees values for 2 epochs"),
            std::string::npos);
  EXPECT_NE(what(R"({"run":1,"seed":1,"period_s":0.1,"methods":{"m":{"heading":{"epochs":[[5,1],[2,1]],"nees":[1,2]}}}})")
                .find("increasing"),
            std::string::npos);
  EXPECT_NE(what(R"({"run":1,"seed":1,"period_s":0.1,"methods":{"m":{"position":{"epochs":[[0,1]],"nees":["x"]}}}})")
                .find("methods.m.position.nees"),
            std::string::npos);
  EXPECT_THROW(nees_line_run(R"({"seed":1})"), std::runtime_error);
}

TEST(NeesEpochsLog, MergeSortsByRunKeepsExactRepeatsOnceAndRefusesConflicts) {
  RunNeesEpochs a = example(), b = example(), c = example();
  a.run = 2;
  b.run = 0;
  c.run = 1;
  const std::string la = to_nees_line(a), lb = to_nees_line(b), lc = to_nees_line(c);
  const auto merged = merge_nees_lines({{la, lc}, {lb, la}});
  ASSERT_EQ(merged.size(), 3u);
  EXPECT_EQ(merged[0], lb);
  EXPECT_EQ(merged[1], lc);
  EXPECT_EQ(merged[2], la);
  RunNeesEpochs other = a;
  other.seed = 5;
  EXPECT_THROW(merge_nees_lines({{la}, {to_nees_line(other)}}), std::runtime_error);
}

}  // namespace
}  // namespace winta::eval

// run_batch and its sidecar nees_epochs.jsonl: every recorded run has exactly one sidecar line,
// whatever the thread count; a kill between the two appends, a torn tail or a run dropped from
// runs.jsonl leave no stale line after a resume, which recomputes only the missing runs; and
// --rerun-failed replaces the failed runs' lines. A fake run function keeps this to milliseconds.
#include "app/batch.h"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "io/atomic_file.h"

namespace winta::app {
namespace {
using nlohmann::json;

std::string fresh_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("winta_batch_test_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

// The sidecar's lines by run; fails the test on a run with two lines.
std::map<std::uint64_t, std::string> sidecar(const std::string& path) {
  std::map<std::uint64_t, std::string> out;
  for (const auto& l : io::read_jsonl_lines(path).lines) {
    const auto run = json::parse(l)["run"].get<std::uint64_t>();
    EXPECT_TRUE(out.emplace(run, l).second) << "two sidecar lines for run " << run;
  }
  return out;
}

std::set<std::uint64_t> recorded(const std::string& path) {
  std::set<std::uint64_t> out;
  for (const auto& l : io::read_jsonl_lines(path).lines) out.insert(json::parse(l)["run"].get<std::uint64_t>());
  return out;
}

std::string nees_line(std::uint64_t run, std::uint64_t seed, int attempt) {
  return json{{"run", run}, {"seed", seed}, {"attempt", attempt}}.dump();
}

struct FakeRuns {
  std::atomic<int> calls{0};
  std::set<std::uint64_t> failing;  // these runs fail
  int attempt = 1;
  RunFunction fn() {
    return [this](std::uint64_t run, std::uint64_t seed) {
      ++calls;
      const bool fail = failing.count(run) > 0;
      RunOutput o;
      o.record = {{"run", run}, {"seed", seed}, {"status", fail ? "failed" : "ok"}, {"reason", ""},
                  {"methods", json::object()}};
      if (run != 3) o.nees_line = nees_line(run, seed, attempt);  // run 3 gives no sidecar line
      return o;
    };
  }
};

BatchOptions options(const std::string& dir, std::uint64_t runs, int threads) {
  BatchOptions o;
  o.runs = runs;
  o.threads = threads;
  o.master_seed = 5;
  o.runs_path = dir + "/runs.jsonl";
  o.nees_path = dir + "/nees_epochs.jsonl";
  return o;
}

TEST(BatchSidecar, EveryRecordedRunHasOneLineWhateverTheThreads) {
  std::map<std::uint64_t, std::string> first;
  for (int threads : {1, 3}) {
    const std::string dir = fresh_dir("threads" + std::to_string(threads));
    FakeRuns fake;
    const BatchReport r = run_batch(options(dir, 10, threads), fake.fn());
    EXPECT_EQ(r.executed, 10u);
    const auto lines = sidecar(dir + "/nees_epochs.jsonl");
    EXPECT_EQ(lines.size(), 9u);  // all but run 3
    EXPECT_EQ(lines.count(3), 0u);
    EXPECT_EQ(recorded(dir + "/runs.jsonl").size(), 10u);
    if (first.empty()) first = lines;
    else EXPECT_EQ(lines, first);
  }
}

TEST(BatchSidecar, AResumeDropsStaleLinesAndRecomputesOnlyTheMissingRuns) {
  const std::string dir = fresh_dir("resume");
  FakeRuns fake;
  run_batch(options(dir, 8, 2), fake.fn());
  const auto complete = sidecar(dir + "/nees_epochs.jsonl");
  // A kill between the two appends of run 9 (sidecar written, runs.jsonl not) and a torn line from a
  // kill inside the next sidecar write; run 6's record lost (as if it never finished), its line kept.
  io::append_line_durable(dir + "/nees_epochs.jsonl", nees_line(9, 0, 7));
  std::string kept;
  for (const auto& l : io::read_jsonl_lines(dir + "/runs.jsonl").lines)
    if (json::parse(l)["run"] != 6) kept += l + "\n";
  io::write_file_atomic(dir + "/runs.jsonl", kept);
  // a second, stale line of run 6 (attempt 7, so that a kept stale line would show)
  io::append_line_durable(dir + "/nees_epochs.jsonl", nees_line(6, 0, 7));
  { std::ofstream(dir + "/nees_epochs.jsonl", std::ios::app) << "{\"run\":10,\"se"; }

  FakeRuns again;
  const BatchReport r = run_batch(options(dir, 12, 1), again.fn());
  EXPECT_EQ(r.already_done, 7u);
  EXPECT_EQ(again.calls.load(), 5);  // 6 and 8..11
  const auto lines = sidecar(dir + "/nees_epochs.jsonl");
  EXPECT_EQ(recorded(dir + "/runs.jsonl").size(), 12u);
  EXPECT_EQ(lines.size(), 11u);  // 0..11 but 3
  for (const auto& [run, line] : complete) EXPECT_EQ(lines.at(run), line) << "run " << run;
  EXPECT_EQ(json::parse(lines.at(9))["attempt"], 1);
  EXPECT_FALSE(io::read_jsonl_lines(dir + "/nees_epochs.jsonl").torn_tail);
}

TEST(BatchSidecar, RerunFailedReplacesTheFailedRunsLines) {
  const std::string dir = fresh_dir("rerun");
  FakeRuns fake;
  fake.failing = {1, 4};
  run_batch(options(dir, 6, 2), fake.fn());
  const auto before = sidecar(dir + "/nees_epochs.jsonl");
  FakeRuns rerun;
  rerun.attempt = 2;
  BatchOptions o = options(dir, 6, 2);
  o.rerun_failed = true;
  run_batch(o, rerun.fn());
  EXPECT_EQ(rerun.calls.load(), 2);
  const auto after = sidecar(dir + "/nees_epochs.jsonl");
  ASSERT_EQ(after.size(), before.size());
  for (const auto& [run, line] : after) {
    const int want = (run == 1 || run == 4) ? 2 : 1;
    EXPECT_EQ(json::parse(line)["attempt"], want) << "run " << run;
  }
}

TEST(BatchSidecar, WithoutASidecarPathNoneIsWritten) {
  const std::string dir = fresh_dir("none");
  FakeRuns fake;
  BatchOptions o = options(dir, 3, 1);
  o.nees_path.clear();
  run_batch(o, fake.fn());
  EXPECT_FALSE(std::filesystem::exists(dir + "/nees_epochs.jsonl"));
  EXPECT_EQ(recorded(dir + "/runs.jsonl").size(), 3u);
}

}  // namespace
}  // namespace winta::app

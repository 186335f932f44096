#include "io/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "io/text_parse.h"
#include "io_test_util.h"

namespace winta::io {
namespace {

std::size_t count_entries(const std::string& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicFile, WritesReplacesAndLeavesNoTemporaries) {
  const std::string dir = test::make_temp_dir();
  const std::string path = dir + "/metrics.json";
  write_file_atomic(path, "{\"a\": 1}\n");
  EXPECT_EQ(read_file_bytes(path), "{\"a\": 1}\n");
  write_file_atomic(path, "{\"a\": 2}\n", AtomicWriteOptions{true, true});
  EXPECT_EQ(read_file_bytes(path), "{\"a\": 2}\n");
  EXPECT_EQ(count_entries(dir), 1u);
  EXPECT_THROW(write_file_atomic(dir + "/no/such/dir/x", "x"), std::runtime_error);
  EXPECT_EQ(count_entries(dir), 1u);
}

TEST(AtomicFile, WriterWithoutCommitLeavesTargetUntouched) {
  const std::string dir = test::make_temp_dir();
  const std::string path = dir + "/out.txt";
  write_file_atomic(path, "old\n");
  {
    AtomicFileWriter w(path);
    w.stream() << "new content that is never committed\n";
  }
  EXPECT_EQ(read_file_bytes(path), "old\n");
  {
    AtomicFileWriter w(path);
    w.stream() << "new " << 42 << '\n';
    w.commit();
    EXPECT_TRUE(w.committed());
    EXPECT_THROW(w.commit(), std::runtime_error);
  }
  EXPECT_EQ(read_file_bytes(path), "new 42\n");
  EXPECT_EQ(count_entries(dir), 1u);
}

TEST(AtomicFile, AppendLineDurableAndTornTail) {
  const std::string dir = test::make_temp_dir();
  const std::string path = dir + "/runs.jsonl";
  EXPECT_TRUE(read_jsonl_lines(path).lines.empty());
  append_line_durable(path, "{\"seed\": 1}");
  append_line_durable(path, "{\"seed\": 2}\n");
  EXPECT_THROW(append_line_durable(path, "{\"a\":\n1}"), std::runtime_error);
  {  // simulate a torn device-level write
    std::ofstream out(path, std::ios::app | std::ios::binary);
    out << "{\"seed\": 3, \"tru";
  }
  JsonlContent c = read_jsonl_lines(path);
  ASSERT_EQ(c.lines.size(), 2u);
  EXPECT_EQ(c.lines[1], "{\"seed\": 2}");
  EXPECT_TRUE(c.torn_tail);
  EXPECT_TRUE(truncate_torn_tail(path));
  EXPECT_FALSE(truncate_torn_tail(path));
  append_line_durable(path, "{\"seed\": 3}");
  c = read_jsonl_lines(path);
  ASSERT_EQ(c.lines.size(), 3u);
  EXPECT_EQ(c.lines[2], "{\"seed\": 3}");
  EXPECT_FALSE(c.torn_tail);
}

TEST(AtomicFile, AppendRepairsTornTailBeforeWriting) {
  const std::string dir = test::make_temp_dir();
  const std::string path = dir + "/runs.jsonl";
  append_line_durable(path, "{\"seed\": 1}");
  std::ofstream(path, std::ios::app | std::ios::binary) << "{\"seed\": 2, \"to";
  EXPECT_EQ(append_line_durable(path, "{\"seed\": 2}"), 15u);
  EXPECT_EQ(read_file_bytes(path), "{\"seed\": 1}\n{\"seed\": 2}\n");
  std::ofstream(dir + "/only_torn.jsonl", std::ios::binary) << "{\"se";
  EXPECT_EQ(append_line_durable(dir + "/only_torn.jsonl", "{}"), 4u);
  EXPECT_EQ(read_file_bytes(dir + "/only_torn.jsonl"), "{}\n");
}

std::uintmax_t file_size_or_zero(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t n = std::filesystem::file_size(path, ec);
  return ec ? 0 : n;
}

TEST(AtomicFile, SigkillDuringAppendsNeverLeavesAGluedOrHalfRecord) {
  // A child appends long lines as fast as it can and is SIGKILLed at arbitrary moments. Linux may
  // tear the last write() (fatal signals are checked between page copies), but every record that
  // read_jsonl_lines returns must be whole, and the next append removes the torn tail.
  const std::string dir = test::make_temp_dir();
  const std::string path = dir + "/runs.jsonl";
  const std::string payload(3000, 'x');
  int torn_seen = 0;
  for (int round = 0; round < 6; ++round) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      for (int i = 0;; ++i) append_line_durable(path, "{\"i\":" + std::to_string(i) + ",\"p\":\"" + payload + "\"}", false);
    }
    // Wait until the child has appended at least one more whole record (on a loaded machine or
    // under ASan it may not get a time slice within the sleep below), then kill it mid-stream.
    const auto size_before = file_size_or_zero(path);
    for (int wait = 0; wait < 1000 && file_size_or_zero(path) < size_before + 2 * 3020; ++wait) ::usleep(10000);
    ::usleep(20000 + 7000 * round);
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    const JsonlContent c = read_jsonl_lines(path);
    torn_seen += c.torn_tail;
    for (const std::string& l : c.lines) {
      ASSERT_EQ(l.substr(0, 5), "{\"i\":");
      ASSERT_EQ(l.size(), l.find("\"p\":\"") + 5 + 3000 + 2) << "round " << round << ": " << l.substr(0, 30);
    }
  }
  append_line_durable(path, "{\"done\":1}");
  const JsonlContent c = read_jsonl_lines(path);
  EXPECT_FALSE(c.torn_tail);
  EXPECT_EQ(c.lines.back(), "{\"done\":1}");
  EXPECT_GT(c.lines.size(), 6u);
  std::printf("[ measured ] torn tails after SIGKILL: %d of 6 rounds, %zu whole records\n", torn_seen, c.lines.size());
}

}  // namespace
}  // namespace winta::io

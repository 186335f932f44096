// PCD directory source (io/pcd_directory.h): file order, the three time conventions and their
// precedence, the shift into replay time, and bad inputs naming the file / line.
#include "io/pcd_directory.h"

#include <gtest/gtest.h>

#include <fstream>

#include "io/pcd.h"
#include "io_test_util.h"

namespace winta::io {
namespace {

LidarScan scan_at(double t_start, double t_end) {
  LidarScan s;
  s.t_start_s = t_start;
  s.t_end_s = t_end;
  LidarPoint p;
  p.x_m = 1.5f;
  p.t_offset_s = 0.04f;
  s.points.push_back(p);
  p.x_m = 2.5f;
  p.t_offset_s = 0.08f;
  s.points.push_back(p);
  return s;
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// A PCD without the winta comment (a foreign tool's file): ascii, x y z t.
void write_foreign(const std::string& path) {
  write_text(path, "VERSION 0.7\nFIELDS x y z t\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 2\nHEIGHT 1\n"
                   "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n1 0 0 0.01\n2 0 0 0.05\n");
}

TEST(PcdDirectory, CommentTimesInFileOrderShiftedToReplayTime) {
  const std::string dir = test::make_temp_dir();
  write_pcd(dir + "/000001.pcd", scan_at(100000.1, 100000.2));
  write_pcd(dir + "/000000.pcd", scan_at(100000.0, 100000.1));
  write_text(dir + "/notes.txt", "not a scan");
  const auto files = list_pcd_scans(dir);
  ASSERT_EQ(files.size(), 2u);
  EXPECT_NE(files[0].path.find("000000.pcd"), std::string::npos);
  const LidarScan s = read_pcd_scan(files[1], 100000.0);
  EXPECT_DOUBLE_EQ(s.t_start_s, 100000.1 - 100000.0);
  EXPECT_DOUBLE_EQ(s.t_end_s, 100000.2 - 100000.0);
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.points[1].x_m, 2.5f);  // binary float32: exact
}

TEST(PcdDirectory, TimesFileWinsOverTheComment) {
  const std::string dir = test::make_temp_dir();
  write_pcd(dir + "/a.pcd", scan_at(5.0, 5.1));
  write_foreign(dir + "/b.pcd");
  write_text(dir + "/times.txt", "# file t_start [t_end]\na.pcd 10.0 10.1\n\nb.pcd 10.1\n");
  const auto files = list_pcd_scans(dir, dir + "/times.txt");
  ASSERT_EQ(files.size(), 2u);
  const LidarScan a = read_pcd_scan(files[0], 0.0);
  EXPECT_DOUBLE_EQ(a.t_start_s, 10.0);
  EXPECT_DOUBLE_EQ(a.t_end_s, 10.1);
  const LidarScan b = read_pcd_scan(files[1], 0.0);
  EXPECT_DOUBLE_EQ(b.t_start_s, 10.1);
  EXPECT_NEAR(b.t_end_s, 10.1 + 0.05, 1e-7);  // no t_end: start + largest point offset
}

TEST(PcdDirectory, NumericFileNameIsTheStartTime) {
  const std::string dir = test::make_temp_dir();
  write_foreign(dir + "/1752003261.250000.pcd");
  const auto files = list_pcd_scans(dir);
  const LidarScan s = read_pcd_scan(files[0], 1752003261.0);
  EXPECT_NEAR(s.t_start_s, 0.25, 1e-6);
  EXPECT_NEAR(s.t_end_s, 0.30, 1e-6);
}

TEST(PcdDirectory, BadInputNamesFileAndLine) {
  const std::string dir = test::make_temp_dir();
  test::expect_input_error([&] { list_pcd_scans(dir + "/missing"); }, 0, {"directory"});
  test::expect_input_error([&] { list_pcd_scans(dir); }, 0, {"*.pcd"});
  write_foreign(dir + "/scan_a.pcd");
  // no time at all: not in a times file, no comment, non-numeric name
  test::expect_input_error([&] { read_pcd_scan(list_pcd_scans(dir)[0], 0.0); }, 0, {"scan_a.pcd", "times"});
  write_text(dir + "/t1.txt", "scan_a.pcd 1.0 0.5\n");
  test::expect_input_error([&] { list_pcd_scans(dir, dir + "/t1.txt"); }, 1, {"t_end >= t_start"});
  write_text(dir + "/t2.txt", "scan_a.pcd 1.0\nscan_b.pcd 2.0\n");
  test::expect_input_error([&] { list_pcd_scans(dir, dir + "/t2.txt"); }, 2, {"scan_b.pcd"});
  write_foreign(dir + "/scan_c.pcd");
  write_text(dir + "/t3.txt", "scan_a.pcd 1.0\n");
  test::expect_input_error([&] { list_pcd_scans(dir, dir + "/t3.txt"); }, 0, {"missing", "scan_c.pcd"});
  write_text(dir + "/t4.txt", "scan_a.pcd 1.0\nscan_a.pcd 2.0\nscan_c.pcd 3\n");
  test::expect_input_error([&] { list_pcd_scans(dir, dir + "/t4.txt"); }, 2, {"duplicated"});
}

}  // namespace
}  // namespace winta::io

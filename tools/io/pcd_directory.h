#pragma once
// A directory of PCD scans as a LiDAR source for replay (one file per sweep, see io/pcd.h for the
// file format). Convention (tools/app/replay_notes.md, "PCD scans"):
// - Files: every `*.pcd` directly in the directory, processed in lexicographic order of their
//   names (zero-pad numeric names: 000001.pcd, or fixed-width stamps).
// - Scan times on the scans' own clock; read_pcd_scan subtracts t0_s (the replay passes
//   source.pcd_t0_s, by default the IMU file's file_time_of_t0_s). First match wins:
//   1. a times file (`times_path`): one line per scan `<file name> <t_start> [<t_end>]`, '#'
//      comments and blank lines ignored; every listed file must exist and every *.pcd must be listed;
//   2. the `# winta t_start_s=... t_end_s=...` comment that io::write_pcd (winta export) writes;
//   3. the file name stem as a decimal number of seconds (e.g. `1752003261.123456.pcd`), with
//      t_end = t_start + the largest per-point time offset.
//   A scan with none of these is an InputError naming the file. Times must strictly increase.
#include <optional>
#include <string>
#include <vector>

#include "core/lidar_scan.h"

namespace winta::io {

struct PcdScanFile {
  std::string path;
  std::optional<double> t_start_s;  // from the times file (file time base) if given there
  std::optional<double> t_end_s;
};

// Lists the scans of `dir` (and reads `times_path` if not empty). Throws InputError.
std::vector<PcdScanFile> list_pcd_scans(const std::string& dir, const std::string& times_path = "");

// Reads one listed scan with its times resolved (rules above) and shifted by -t0_s into replay time.
LidarScan read_pcd_scan(const PcdScanFile& f, double t0_s);

}  // namespace winta::io

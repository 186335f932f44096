#include "io/pcd_directory.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>

#include "io/input_error.h"
#include "io/pcd.h"
#include "io/text_parse.h"

namespace winta::io {
namespace {

namespace fs = std::filesystem;

std::string quote(const std::string& s) { return "\"" + s + "\""; }

// The stem as a plain decimal number of seconds, or nullopt.
std::optional<double> stem_seconds(const std::string& path) {
  const std::string stem = fs::path(path).stem().string();
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(stem.data(), stem.data() + stem.size(), v);
  if (ec != std::errc() || ptr != stem.data() + stem.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// True when the header (before DATA) carries the winta time comment.
bool has_winta_time_comment(std::string_view bytes) {
  const std::size_t data = bytes.find("\nDATA");
  const std::string_view header = bytes.substr(0, data == std::string_view::npos ? bytes.size() : data);
  return header.find("t_start_s=") != std::string_view::npos;
}

}  // namespace

std::vector<PcdScanFile> list_pcd_scans(const std::string& dir, const std::string& times_path) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir, 0, "expected a directory of PCD scans, found none");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".pcd") names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  if (names.empty()) throw InputError(dir, 0, "expected *.pcd files, found none");
  std::vector<PcdScanFile> out;
  out.reserve(names.size());
  for (const auto& n : names) out.push_back({(fs::path(dir) / n).string(), std::nullopt, std::nullopt});
  if (times_path.empty()) return out;

  // Times file: `<file name> <t_start> [<t_end>]` per line.
  const std::string text = read_file_bytes(times_path);
  std::map<std::string, std::pair<double, std::optional<double>>> times;
  for (const TextLine& l : split_lines(text)) {
    const std::string_view line = trim(l.text);
    if (line.empty() || line.front() == '#') continue;
    const LineContext ctx{&times_path, l.number};
    const auto f = split_fields(line);
    expect_columns(f, 2, 3, ctx);
    const std::string name = fs::path(std::string(f[0])).filename().string();
    const double t0 = parse_double(f[1], ctx, "column 2 (t_start [s])");
    std::optional<double> t1;
    if (f.size() == 3) {
      t1 = parse_double(f[2], ctx, "column 3 (t_end [s])");
      if (!(*t1 >= t0)) ctx.fail("expected t_end >= t_start, found " + format_double_exact(*t1));
    }
    if (!times.emplace(name, std::make_pair(t0, t1)).second) ctx.fail("duplicated scan " + quote(name));
    if (!fs::exists(fs::path(dir) / name)) ctx.fail("scan " + quote(name) + " is not in " + dir);
  }
  for (auto& s : out) {
    const std::string name = fs::path(s.path).filename().string();
    const auto it = times.find(name);
    if (it == times.end()) throw InputError(times_path, 0, "expected a line for every scan, missing " + quote(name));
    s.t_start_s = it->second.first;
    s.t_end_s = it->second.second;
  }
  return out;
}

LidarScan read_pcd_scan(const PcdScanFile& f, double t0_s) {
  const std::string bytes = read_file_bytes(f.path);
  PcdReadOptions opt;
  const bool comment = has_winta_time_comment(bytes);
  if (!f.t_start_s && !comment) {
    const auto s = stem_seconds(f.path);
    if (!s)
      throw InputError(f.path, 0, "expected scan times (a times file line, the '# winta t_start_s=' comment or a "
                                  "numeric file name), found none");
    opt.t_start_s = *s;
  }
  LidarScan scan = parse_pcd(bytes, f.path, opt);
  if (f.t_start_s) {  // the times file wins over the comment
    const double dur = scan.t_end_s - scan.t_start_s;
    scan.t_start_s = *f.t_start_s;
    scan.t_end_s = f.t_end_s ? *f.t_end_s : *f.t_start_s + dur;
  }
  scan.t_start_s -= t0_s;
  scan.t_end_s -= t0_s;
  return scan;
}

}  // namespace winta::io

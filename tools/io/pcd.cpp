#include "io/pcd.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/text_parse.h"

namespace winta::io {

namespace {

struct Field {
  std::string name;
  int size = 4;
  char type = 'F';
  int count = 1;
  std::size_t offset = 0;  // byte offset inside a binary record
  std::size_t column = 0;  // first column inside an ascii line
};

template <typename T>
double load(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return static_cast<double>(v);
}

double load_value(const char* p, const Field& f) {
  switch (f.type) {
    case 'F': return f.size == 4 ? load<float>(p) : load<double>(p);
    case 'U':
      switch (f.size) {
        case 1: return load<std::uint8_t>(p);
        case 2: return load<std::uint16_t>(p);
        case 4: return load<std::uint32_t>(p);
        default: return load<std::uint64_t>(p);
      }
    default:
      switch (f.size) {
        case 1: return load<std::int8_t>(p);
        case 2: return load<std::int16_t>(p);
        case 4: return load<std::int32_t>(p);
        default: return load<std::int64_t>(p);
      }
  }
}

template <typename T>
void store(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}

// Parses "key=value" from the winta comment line; returns false if absent or malformed.
bool comment_value(std::string_view line, std::string_view key, double& value) {
  const std::size_t k = line.find(key);
  if (k == std::string_view::npos) return false;
  std::string_view rest = line.substr(k + key.size());
  const std::size_t end = rest.find_first_of(" \t");
  rest = rest.substr(0, end);
  std::string tmp(rest);
  char* e = nullptr;
  const double v = std::strtod(tmp.c_str(), &e);
  if (tmp.empty() || e != tmp.c_str() + tmp.size() || !std::isfinite(v)) return false;
  value = v;
  return true;
}

double parse_number_allow_nonfinite(std::string_view tok, const LineContext& ctx, const std::string& what) {
  std::string lower;
  for (char c : tok) lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  if (lower == "nan" || lower == "-nan" || lower == "+nan") return NAN;
  if (lower == "inf" || lower == "+inf" || lower == "infinity") return INFINITY;
  if (lower == "-inf" || lower == "-infinity") return -INFINITY;
  return parse_double(tok, ctx, what);
}

}  // namespace

std::string format_pcd(const LidarScan& scan) {
  const std::size_t n = scan.points.size();
  std::string out = "# .PCD v0.7 - Point Cloud Data file format\n# winta t_start_s=";
  append_double(out, scan.t_start_s);
  out += " t_end_s=";
  append_double(out, scan.t_end_s);
  out += "\nVERSION 0.7\nFIELDS x y z intensity t ring range\nSIZE 4 4 4 4 4 2 4\nTYPE F F F F F U F\n"
         "COUNT 1 1 1 1 1 1 1\nWIDTH " + std::to_string(n) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " +
         std::to_string(n) + "\nDATA binary\n";
  out.reserve(out.size() + n * 26);
  for (const LidarPoint& p : scan.points) {
    store(out, p.x_m);
    store(out, p.y_m);
    store(out, p.z_m);
    store(out, p.intensity);
    store(out, p.t_offset_s);
    store(out, p.ring);
    store(out, p.range_m);
  }
  return out;
}

void write_pcd(const std::string& path, const LidarScan& scan) {
  write_file_atomic(path, format_pcd(scan), AtomicWriteOptions{false, false});
}

std::vector<std::string> PcdReadOptions::validate() const {
  std::vector<std::string> errors;
  if (!std::isfinite(t_start_s)) errors.push_back("t_start_s: must be finite");
  return errors;
}

namespace {

// The header of a PCD file and where its data start.
struct PcdHeader {
  std::vector<Field> fields;
  long long width = -1, height = 1, points = -1;
  std::string data_kind;  // "ascii" | "binary"
  bool have_size = false, have_type = false;
  double t_start_s = 0.0;
  double t_end_comment = NAN;
  std::size_t pos = 0, line_no = 0;  // first byte and line number of the data
  std::size_t record = 0, columns = 0;  // binary record size [bytes], ascii columns
};

void read_field_values(std::string_view key, const std::vector<std::string_view>& f, const LineContext& ctx,
                       PcdHeader& h) {
  const std::size_t nv = f.size() - 1;
  if (h.fields.empty()) ctx.fail("expected FIELDS before " + std::string(key));
  if (nv != h.fields.size())
    ctx.fail("expected " + std::to_string(h.fields.size()) + " values after " + std::string(key) + ", found " +
             std::to_string(nv));
  for (std::size_t i = 0; i < nv; ++i) {
    Field& fi = h.fields[i];
    if (key == "SIZE") {
      fi.size = static_cast<int>(parse_int(f[i + 1], ctx, "SIZE of " + fi.name, 1, 8));
    } else if (key == "COUNT") {
      fi.count = static_cast<int>(parse_int(f[i + 1], ctx, "COUNT of " + fi.name, 1, 4096));
    } else {
      if (f[i + 1].size() != 1 || std::string_view("FUI").find(f[i + 1][0]) == std::string_view::npos)
        ctx.fail("expected TYPE F, U or I for " + fi.name + ", found '" + std::string(f[i + 1]) + "'");
      fi.type = f[i + 1][0];
    }
  }
  if (key == "SIZE") h.have_size = true;
  if (key == "TYPE") h.have_type = true;
}

// One non-empty header line: a '# winta' time comment or a keyword.
void read_header_line(std::string_view line, const LineContext& ctx, PcdHeader& h) {
  if (line.front() == '#') {
    double v = 0;
    if (comment_value(line, "t_start_s=", v)) h.t_start_s = v;
    if (comment_value(line, "t_end_s=", v)) h.t_end_comment = v;
    return;
  }
  const auto f = split_fields(line);
  const std::string_view key = f[0];
  const std::size_t nv = f.size() - 1;
  if (key == "VERSION" || key == "VIEWPOINT") return;
  if (key == "FIELDS") {
    if (nv == 0 || nv > 64) ctx.fail("expected 1 to 64 field names after FIELDS, found " + std::to_string(nv));
    h.fields.assign(nv, Field{});
    for (std::size_t i = 0; i < nv; ++i) h.fields[i].name = std::string(f[i + 1]);
  } else if (key == "SIZE" || key == "TYPE" || key == "COUNT") {
    read_field_values(key, f, ctx, h);
  } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
    if (nv != 1) ctx.fail("expected one value after " + std::string(key) + ", found " + std::to_string(nv));
    const long long v = parse_int(f[1], ctx, std::string(key), 0, 1LL << 31);
    (key == "WIDTH" ? h.width : key == "HEIGHT" ? h.height : h.points) = v;
  } else if (key == "DATA") {
    if (nv != 1) ctx.fail("expected 'DATA ascii' or 'DATA binary'");
    h.data_kind = std::string(f[1]);
    if (h.data_kind == "binary_compressed")
      ctx.fail("DATA binary_compressed is not supported; re-save as binary or ascii (e.g. pcl_convert_pcd_ascii_binary)");
    if (h.data_kind != "ascii" && h.data_kind != "binary")
      ctx.fail("expected 'DATA ascii' or 'DATA binary', found '" + h.data_kind + "'");
  } else {
    ctx.fail("expected a PCD header keyword (VERSION FIELDS SIZE TYPE COUNT WIDTH HEIGHT VIEWPOINT POINTS DATA), found '" +
             std::string(key.substr(0, 40)) + "'");
  }
}

// Header lines up to DATA, then the checks and the record layout of the fields.
PcdHeader read_header(std::string_view bytes, const std::string& source, double t_start_s) {
  PcdHeader h;
  h.t_start_s = t_start_s;
  while (h.data_kind.empty()) {
    if (h.pos >= bytes.size()) throw InputError(source, h.line_no, "expected a 'DATA' header line, found end of file");
    std::size_t end = bytes.find('\n', h.pos);
    if (end == std::string_view::npos) end = bytes.size();
    const std::string_view line = trim(bytes.substr(h.pos, end - h.pos));
    h.pos = end + 1;
    ++h.line_no;
    if (!line.empty()) read_header_line(line, LineContext{&source, h.line_no}, h);
  }
  const LineContext hdr{&source, h.line_no};
  if (h.fields.empty() || !h.have_size || !h.have_type) hdr.fail("expected FIELDS, SIZE and TYPE before DATA");
  if (h.width < 0) hdr.fail("expected a WIDTH header line before DATA");
  if (h.points < 0) h.points = h.width * h.height;
  if (h.points != h.width * h.height)
    hdr.fail("expected POINTS = WIDTH * HEIGHT = " + std::to_string(h.width * h.height) + ", found " +
             std::to_string(h.points));
  for (Field& f : h.fields) {
    if (f.type == 'F' && f.size != 4 && f.size != 8) hdr.fail("expected SIZE 4 or 8 for float field " + f.name);
    if (f.type != 'F' && f.size != 1 && f.size != 2 && f.size != 4 && f.size != 8)
      hdr.fail("expected SIZE 1, 2, 4 or 8 for integer field " + f.name);
    f.offset = h.record;
    f.column = h.columns;
    h.record += static_cast<std::size_t>(f.size) * static_cast<std::size_t>(f.count);
    h.columns += static_cast<std::size_t>(f.count);
  }
  return h;
}

// The fields a point is made of (x, y, z required; the others optional).
struct PointFields {
  const Field *x, *y, *z, *intensity, *t, *ring, *range;
};

PointFields point_fields(const PcdHeader& h, const std::string& source) {
  const auto find = [&](std::initializer_list<const char*> names) -> const Field* {
    for (const char* n : names)
      for (const Field& f : h.fields)
        if (f.name == n) return &f;
    return nullptr;
  };
  PointFields pf{find({"x"}), find({"y"}), find({"z"}), find({"intensity"}), find({"t", "time", "timestamp", "t_offset"}),
                 find({"ring"}), find({"range"})};
  if (!pf.x || !pf.y || !pf.z) LineContext{&source, h.line_no}.fail("expected fields x, y and z in FIELDS");
  return pf;
}

}  // namespace

LidarScan parse_pcd(std::string_view bytes, const std::string& source, const PcdReadOptions& opt) {
  if (const auto errors = opt.validate(); !errors.empty())
    throw InputError(source, 0, "bad read options: " + errors.front());
  const PcdHeader h = read_header(bytes, source, opt.t_start_s);
  const std::vector<Field>& fields = h.fields;
  const PointFields pf = point_fields(h, source);
  const std::size_t line_no = h.line_no, record = h.record, columns = h.columns;
  const std::string& data_kind = h.data_kind;
  LidarScan scan;
  scan.t_start_s = h.t_start_s;

  const std::size_t n = static_cast<std::size_t>(h.points);
  const std::string_view data = h.pos <= bytes.size() ? bytes.substr(h.pos) : std::string_view();
  if (data_kind == "binary" && data.size() / record < n)  // checked before allocating anything
    throw InputError(source, 0, "truncated binary data: expected " + std::to_string(n) + " points of " +
                                    std::to_string(record) + " bytes, found " + std::to_string(data.size()) + " bytes");
  std::vector<double> vals(fields.size());
  std::vector<TextLine> lines;
  if (data_kind == "ascii") {
    lines = split_lines(data);
    while (!lines.empty() && trim(lines.back().text).empty()) lines.pop_back();
    if (lines.size() < n)
      throw InputError(source, line_no + lines.size(), "truncated ascii data: expected " + std::to_string(n) +
                                                           " point lines, found " + std::to_string(lines.size()));
  }
  scan.points.reserve(n);
  double max_t = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    if (data_kind == "binary") {
      const char* rec = data.data() + k * record;
      for (std::size_t i = 0; i < fields.size(); ++i) vals[i] = load_value(rec + fields[i].offset, fields[i]);
    } else {
      const LineContext ctx{&source, line_no + lines[k].number};
      const auto f = split_fields(lines[k].text);
      expect_columns(f, columns, columns, ctx);
      for (std::size_t i = 0; i < fields.size(); ++i) {
        std::string_view tok = f[fields[i].column];
        // NaN/inf are legal in PCD ascii for invalid points; the finiteness check below decides.
        vals[i] = parse_number_allow_nonfinite(tok, ctx, "field " + fields[i].name);
      }
    }
    const auto val = [&](const Field* f) { return vals[static_cast<std::size_t>(f - fields.data())]; };
    LidarPoint p;
    const double x = val(pf.x), y = val(pf.y), z = val(pf.z);
    const double t = pf.t ? val(pf.t) : 0.0;
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || !std::isfinite(t)) {
      if (opt.skip_nonfinite_points) continue;
      throw InputError(source, data_kind == "ascii" ? line_no + lines[k].number : 0,
                       "expected finite x y z t for point " + std::to_string(k) + ", found NaN/inf");
    }
    const double lim = std::numeric_limits<float>::max();
    if (std::abs(x) > lim || std::abs(y) > lim || std::abs(z) > lim || std::abs(t) > lim)
      throw InputError(source, 0, "point " + std::to_string(k) + " exceeds the float range");
    p.x_m = static_cast<float>(x);
    p.y_m = static_cast<float>(y);
    p.z_m = static_cast<float>(z);
    p.t_offset_s = static_cast<float>(t);
    const double inten = pf.intensity ? val(pf.intensity) : 0.0;
    p.intensity = std::isfinite(inten) && std::abs(inten) < lim ? static_cast<float>(inten) : 0.0f;
    const double ring = pf.ring ? val(pf.ring) : 0.0;
    p.ring = std::isfinite(ring) && ring >= 0 && ring <= 65535 ? static_cast<std::uint16_t>(ring) : 0;
    const double range = pf.range ? val(pf.range) : std::sqrt(x * x + y * y + z * z);
    p.range_m = std::isfinite(range) && std::abs(range) < lim ? static_cast<float>(range) : 0.0f;
    if (t > max_t) max_t = t;
    scan.points.push_back(p);
  }
  scan.t_end_s = std::isfinite(h.t_end_comment) ? h.t_end_comment : scan.t_start_s + max_t;
  return scan;
}

LidarScan read_pcd(const std::string& path, const PcdReadOptions& opt) {
  return parse_pcd(read_file_bytes(path), path, opt);
}

}  // namespace winta::io

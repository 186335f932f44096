#include "io/rtklibexplorer_log.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/rotation.h"
#include "io/rtklib_tag.h"
#include "support/real_data.h"
#include "io/text_parse.h"
#include "io_test_util.h"

namespace winta::io {
namespace {

std::string real_dir() {
  const char* env = std::getenv("WINTA_REAL_DATA_DIR");
  const std::string base = env ? env : std::string(WINTA_SOURCE_DIR) + "/../shared/data/real";
  return base + "/rtklibexplorer-gnss-imu";
}

bool have_car_data() { return std::filesystem::exists(real_dir() + "/drive_0708/imu_1934.csv"); }

#define SKIP_WITHOUT_DATA()                                                                             \
  WINTA_REQUIRE_REAL_DATA(have_car_data(), "real car log not found at "                                   \
                                               << real_dir()                                             \
                                               << " (set WINTA_REAL_DATA_DIR to the folder holding "      \
                                                  "rtklibexplorer-gnss-imu/)")

// Loaded once: the whole file set takes ~0.1 s to parse.
const RealLog& car_log() {
  static const RealLog log = read_rtklibexplorer_log(car_log_options(real_dir()));
  return log;
}

// Mean IMU rate about body z over (t_c - h, t_c + h] (sums increments whose end falls inside).
double imu_rate_z(const std::vector<ImuSample>& imu, double t_c, double h) {
  auto it = std::lower_bound(imu.begin(), imu.end(), t_c - h, [](const ImuSample& s, double t) { return s.t_s <= t; });
  double sum = 0.0, dt = 0.0;
  for (; it != imu.end() && it->t_s <= t_c + h; ++it) {
    sum += it->dtheta_b_rad.z();
    dt += it->dt_s;
  }
  return dt > 0 ? sum / dt : NAN;
}

// Correlation between GNSS course rate (from positions, speed > 3 m/s) and IMU body-z rate with
// the IMU sampled at t + shift_s. Also returns the regression slope imu ~ gnss.
Eigen::Vector2d heading_rate_agreement(const RealLog& log, double shift_s) {
  // Course of the segments [k-m, k] and [k, k+m]: their difference over the mean spacing is the
  // heading rate weighted by a triangle centred on t_k (symmetric, so it adds no lag).
  const std::size_t m = 2;
  const auto& g = log.gnss;
  std::vector<double> a, b;
  for (std::size_t k = m; k + m < g.size(); ++k) {
    const Eigen::Vector3d d0 = g[k].p_n_m - g[k - m].p_n_m, d1 = g[k + m].p_n_m - g[k].p_n_m;
    const double dt0 = g[k].t_s - g[k - m].t_s, dt1 = g[k + m].t_s - g[k].t_s;
    if (d0.head<2>().norm() / dt0 < 3.0 || d1.head<2>().norm() / dt1 < 3.0) continue;
    const double rate = wrap_pi(std::atan2(d1.y(), d1.x()) - std::atan2(d0.y(), d0.x())) / (0.5 * (dt0 + dt1));
    // Triangle-weighted IMU rate over the same support: mean of box means over shifted windows.
    double w = 0.0;
    const int n_sub = 10;
    for (int j = 0; j < n_sub; ++j) {
      const double off = (j + 0.5) / n_sub * dt0 - 0.5 * dt0;
      w += imu_rate_z(log.imu, g[k].t_s + shift_s + off, 0.5 * dt0) / n_sub;
    }
    if (!std::isfinite(w)) continue;
    a.push_back(rate);
    b.push_back(w);
  }
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
  ma /= a.size();
  mb /= b.size();
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return {sab / std::sqrt(saa * sbb), sab / saa};
}

TEST(RealCarLog, CountsMatchTheReadme) {
  SKIP_WITHOUT_DATA();
  const RealLog& log = car_log();
  EXPECT_EQ(log.gnss.size(), 2197u);
  EXPECT_EQ(log.imu_lines, 54860u);
  EXPECT_EQ(log.imu_rows_skipped_truncated, 0u);
  // README: 2.1 % of rows repeat the previous row; they are dropped, and one row starts the chain.
  EXPECT_NEAR(static_cast<double>(log.imu_rows_repeated) / log.imu_lines, 0.021, 0.002);
  EXPECT_EQ(log.imu.size(), log.imu_lines - log.imu_rows_repeated - 1);
  int fix = 0, flt = 0;
  for (const GnssSample& g : log.gnss) (g.status == GnssStatus::Fix ? fix : flt) += g.status == GnssStatus::Fix || g.status == GnssStatus::Float;
  EXPECT_EQ(fix, 2189);
  EXPECT_EQ(flt, 8);
  // 4 Hz with no gaps: epoch k sits at k * 0.25 s after rounding; heights are ellipsoidal now.
  EXPECT_NEAR(log.gnss.back().t_s, 549.0, 1e-6);
  EXPECT_NEAR(log.gnss[1].t_s, 0.25, 1e-6);
  EXPECT_NEAR(log.ned_origin.h_m, 1601.474 - 21.387, 1e-6);
  EXPECT_EQ(log.gnss_v_n_mps.size(), log.gnss.size());
  EXPECT_NEAR(log.t0_gps_s, 2374 * 604800.0 + 243258.5, 1e-6);
  // IMU data start ~3.4 s after the first GNSS epoch and end ~3.1 s after the last.
  EXPECT_NEAR(log.imu.front().t_s, 3.4, 0.35);
  EXPECT_NEAR(log.imu.back().t_s, 549.0 + 3.1, 0.35);
  double dt_sum = 0;
  for (const ImuSample& s : log.imu) {
    ASSERT_GT(s.dt_s, 0.0);
    dt_sum += s.dt_s;
  }
  EXPECT_NEAR(dt_sum / log.imu.size(), 0.010 * 54860.0 / log.imu.size(), 2e-4);
}

TEST(RealCarLog, EnvelopeMappingMatchesTheReadme) {
  SKIP_WITHOUT_DATA();
  const RealLog& log = car_log();
  const double t_open = 1752003261.854;
  // t_env = T0 + 0.1404 + (c - 261916)/1000 * 1.00001268
  EXPECT_NEAR(log.time_map(261916.0) - t_open, 0.1404, 0.002);
  EXPECT_NEAR(log.time_map.scale, 1.00001268, 1e-6);
  EXPECT_LT(log.envelope_rms_latency_s, 0.05);
  // Repository mapping pins the second line to the open time and has a ~292 ppm scale error.
  RealLogOptions o = car_log_options(real_dir());
  o.time_mapping = ImuTimeMapping::RepositoryLinear;
  const RealLog rep = read_rtklibexplorer_log(o);
  EXPECT_NEAR(rep.time_map(261916.0), t_open, 1e-6);
  EXPECT_NEAR(rep.time_map.scale, 548.731 / ((810487.0 - 261916.0) / 1000.0), 1e-9);
  EXPECT_NEAR((rep.time_map.scale - log.time_map.scale) * 1e6, 292 - 12.7, 15);
  // README: the repository's t is 140 ms earlier than t_env at the start and 13 ms later at the end.
  EXPECT_NEAR(rep.time_map(261916.0) - log.time_map(261916.0), -0.140, 0.01);
  EXPECT_NEAR(rep.time_map(810487.0) - log.time_map(810487.0), 0.013, 0.01);
}

TEST(RealCarLog, StaticAccelerometerAndGravityDirection) {
  SKIP_WITHOUT_DATA();
  const RealLog& log = car_log();
  // Stationary from 0 to 37.5 s after the first epoch (README); average 5..35 s.
  Eigen::Vector3d dv = Eigen::Vector3d::Zero();
  double dt = 0;
  for (const ImuSample& s : log.imu)
    if (s.t_s > 5 && s.t_s < 35) dv += s.dvel_b_mps, dt += s.dt_s;
  const Eigen::Vector3d f_b = dv / dt;
  std::printf("[ measured ] static f_b = %.4f %.4f %.4f m/s^2, |f| = %.5f g\n", f_b.x(), f_b.y(), f_b.z(), f_b.norm() / 9.80665);
  EXPECT_NEAR(f_b.norm() / 9.80665, 1.0128, 0.002);
  // FRD body at rest: specific force points up, i.e. along -z, within the slope of the street.
  EXPECT_LT(f_b.z(), -0.98 * f_b.norm());
}

TEST(RealCarLog, BodyYawRateFollowsGnssHeadingRateAndTimeIsAligned) {
  SKIP_WITHOUT_DATA();
  const RealLog& log = car_log();
  // FRD: positive body z rate = heading increasing clockwise seen from above, like the GNSS course.
  const Eigen::Vector2d at0 = heading_rate_agreement(log, 0.0);
  std::printf("[ measured ] r %.4f slope %.4f at zero shift\n", at0[0], at0[1]);
  EXPECT_GT(at0[0], 0.99);  // README: |r| = 0.997-0.999
  EXPECT_NEAR(at0[1], 1.0, 0.03);
  // With the default -0.24 s offset the best lag is within a couple of samples of zero.
  double best_shift = 0, best_r = -1;
  for (int i = -40; i <= 40; ++i) {
    const double r = heading_rate_agreement(log, 0.01 * i)[0];
    if (r > best_r) best_r = r, best_shift = 0.01 * i;
  }
  std::printf("[ measured ] best shift %.2f s, r %.4f\n", best_shift, best_r);
  EXPECT_NEAR(best_shift, 0.0, 0.03) << "best r " << best_r;
}

TEST(RealCarLog, MountingRotationLevelsForwardAcceleration) {
  SKIP_WITHOUT_DATA();
  const RealLog& log = car_log();
  // Along-track acceleration from the receiver velocity against body-frame specific force while
  // driving straight: forward slope ~1, lateral slope ~0 (a wrong yaw mounting would leak
  // sin(10.7 deg) = 0.19 of it into y).
  std::vector<double> a, fx, fy;
  const auto& g = log.gnss;
  const auto& v = log.gnss_v_n_mps;
  for (std::size_t k = 1; k + 1 < g.size(); ++k) {
    const double sp = v[k].head<2>().norm();
    if (sp < 3.0) continue;
    // Along-track specific force: acceleration plus gravity along the road grade (nose up when vD < 0).
    const double acc = (v[k + 1] - v[k - 1]).head<2>().dot(v[k].head<2>() / sp) / (g[k + 1].t_s - g[k - 1].t_s) -
                       9.80 * v[k].z() / v[k].norm();
    const double yaw_rate = imu_rate_z(log.imu, g[k].t_s, 0.25);
    if (std::abs(yaw_rate) > 0.02) continue;  // straight only: no centripetal term
    Eigen::Vector3d dv = Eigen::Vector3d::Zero();
    double dt = 0;
    for (const ImuSample& s : log.imu)
      if (s.t_s > g[k].t_s - 0.25 && s.t_s <= g[k].t_s + 0.25) dv += s.dvel_b_mps, dt += s.dt_s;
    if (dt <= 0) continue;
    a.push_back(acc);
    fx.push_back(dv.x() / dt);
    fy.push_back(dv.y() / dt);
  }
  ASSERT_GT(a.size(), 100u);
  const auto slope = [&](const std::vector<double>& y) {
    double ma = 0, my = 0;
    for (std::size_t i = 0; i < a.size(); ++i) ma += a[i], my += y[i];
    ma /= a.size();
    my /= a.size();
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < a.size(); ++i) sxy += (a[i] - ma) * (y[i] - my), sxx += (a[i] - ma) * (a[i] - ma);
    return sxy / sxx;
  };
  std::printf("[ measured ] forward slope %.3f lateral slope %.3f over %zu epochs\n", slope(fx), slope(fy), a.size());
  EXPECT_NEAR(slope(fx), 1.0, 0.08);
  EXPECT_NEAR(slope(fy), 0.0, 0.06);
}

TEST(RealWalkLog, TruncatedEndsAndClockMatchTheReadme) {
  SKIP_WITHOUT_DATA();
  WINTA_REQUIRE_REAL_DATA(std::filesystem::exists(real_dir() + "/walk_0827/imu_1730.csv"), "walk log absent");
  const RealLog walk = read_rtklibexplorer_log(walk_log_options(real_dir()));
  EXPECT_EQ(walk.gnss.size(), 536u);
  EXPECT_EQ(walk.imu_lines, 20457u);
  EXPECT_EQ(walk.imu_rows_skipped_truncated, 2u);  // README: first and last lines truncated
  EXPECT_NEAR(static_cast<double>(walk.imu_rows_repeated) / 20455.0, 0.34, 0.02);
  // t_env = 1756402240.961 + 0.0123 + (c - 3326345)/1000 * 1.00001123
  EXPECT_NEAR(walk.time_map(3326345.0) - 1756402240.961, 0.0123, 0.002);
  // 134 s of data pin the slope only loosely: 4 ppm is 0.5 ms over the log (README residual 0.4 ms rms).
  EXPECT_NEAR(walk.time_map.scale, 1.00001123, 4e-6);
  RealLogOptions o = walk_log_options(real_dir());
  o.time_mapping = ImuTimeMapping::RepositoryLinear;
  const RealLog rep = read_rtklibexplorer_log(o);
  EXPECT_NEAR(rep.time_map(3326345.0), 1756402240.961, 1e-6);
  EXPECT_NEAR(rep.time_map.scale, 134.271 / ((3460597.0 - 3326345.0) / 1000.0), 1e-9);
}

// ---- bad input on small synthetic copies of the format ------------------------------------
struct MiniLog {
  std::string dir;
  RealLogOptions opt;
};

std::string tag_bytes(std::uint32_t n_records, std::uint32_t bytes_per_record) {
  std::string b(76, '\0');
  std::memcpy(b.data(), "TIMETAG RTKLIB demo5", 20);
  const std::uint32_t t_open = 1752003261;
  std::memcpy(b.data() + 64, &t_open, 4);
  const double frac = 0.854;
  std::memcpy(b.data() + 68, &frac, 8);
  for (std::uint32_t i = 1; i <= n_records; ++i) {
    const std::uint32_t rec[2] = {10 * i, bytes_per_record * i};  // one 10 ms line per record
    b.append(reinterpret_cast<const char*>(rec), 8);
  }
  return b;
}

MiniLog make_mini_log(const std::string& csv, const std::string& tag) {
  MiniLog m;
  m.dir = test::make_temp_dir();
  std::ofstream(m.dir + "/imu.csv", std::ios::binary) << csv;
  std::ofstream(m.dir + "/imu.csv.tag", std::ios::binary) << tag;
  std::ofstream(m.dir + "/gnss.pos") << "% header\n2025/07/08 19:34:21.999 40.0 -105.0 1600.0 1 21 0.01 0.01 0.02 0 0 0 0 0\n";
  m.opt.imu_csv_path = m.dir + "/imu.csv";
  m.opt.imu_tag_path = m.dir + "/imu.csv.tag";
  m.opt.gnss_pos_path = m.dir + "/gnss.pos";
  m.opt.imu_time_offset_s = 0.0;
  m.opt.tag_line_terminator_bytes = 1;
  return m;
}

std::string csv_rows(int n, int c0 = 1000) {
  std::string s;
  for (int i = 0; i < n; ++i)
    s += "0.0" + std::to_string(i % 10) + ",0.000,1.000,0.100,-0.200,0.0" + std::to_string(i % 7) + "," + std::to_string(c0 + 10 * i) + "\n";
  return s;
}

TEST(RealLogBadInput, TruncatedEndsAreSkippedMiddleIsAnError) {
  const std::string rows = csv_rows(40);
  const std::size_t line_len = rows.find('\n') + 1;  // all rows have equal length
  // Truncated first and last lines (logger started/stopped mid-line) are tolerated.
  MiniLog ok = make_mini_log("1.000,9990\n" + rows + "0.01,0.0", tag_bytes(40, static_cast<std::uint32_t>(line_len)));
  const RealLog log = read_rtklibexplorer_log(ok.opt);
  EXPECT_EQ(log.imu_rows_skipped_truncated, 2u);
  EXPECT_EQ(log.imu.size(), 39u);
  // Reference rate: gyro x 0.1 deg/s through roll 180 -> body x +0.1 deg/s (roll keeps x) then yaw 185.35.
  std::string bad = rows;
  bad.replace(bad.find('\n', 10 * line_len) + 1, 10, "0.0");  // mangles line 12
  MiniLog m = make_mini_log(bad, tag_bytes(40, static_cast<std::uint32_t>(line_len)));
  test::expect_input_error([&] { read_rtklibexplorer_log(m.opt); }, 12, {"imu.csv:12"});
  std::string nonmono = rows + "0.0,0.0,1.0,0.0,0.0,0.0,1005\n";
  MiniLog n = make_mini_log(nonmono + csv_rows(1, 2000), tag_bytes(41, static_cast<std::uint32_t>(line_len)));
  test::expect_input_error([&] { read_rtklibexplorer_log(n.opt); }, 41, {"non-monotonic IMU counter"});
  // A tag file whose ticks run 10x too fast implies an impossible IMU clock.
  std::string fast = tag_bytes(40, static_cast<std::uint32_t>(line_len));
  for (std::uint32_t i = 0; i < 40; ++i) {
    const std::uint32_t tick = 100 * (i + 1);
    std::memcpy(fast.data() + 76 + 8 * i, &tick, 4);
  }
  MiniLog f = make_mini_log(rows, fast);
  test::expect_input_error([&] { read_rtklibexplorer_log(f.opt); }, 0, {"imu.csv.tag", "clock scale"});
  std::string nan_row = rows + "0.0,nan,1.0,0.0,0.0,0.0,5000\n" + csv_rows(1, 6000);
  MiniLog nr = make_mini_log(nan_row, tag_bytes(41, static_cast<std::uint32_t>(line_len)));
  test::expect_input_error([&] { read_rtklibexplorer_log(nr.opt); }, 41, {"finite", "ay"});
}

TEST(RealLogBadInput, TagFileErrors) {
  test::expect_input_error([] { parse_time_tag(std::string(50, 'T'), "x.tag"); }, 0, {"x.tag", "76 bytes"});
  std::string wrong = tag_bytes(3, 100);
  wrong[0] = 'X';
  test::expect_input_error([&] { parse_time_tag(wrong, "x.tag"); }, 0, {"TIMETAG RTKLIB"});
  std::string dec = tag_bytes(3, 100);
  const std::uint32_t back = 1;
  std::memcpy(dec.data() + 76 + 16, &back, 4);  // third record's tick goes backwards
  test::expect_input_error([&] { parse_time_tag(dec, "x.tag"); }, 0, {"byte 92", "tick"});
  const TimeTagFile t = parse_time_tag(tag_bytes(3, 100) + "abc", "x.tag");
  EXPECT_TRUE(t.truncated_tail);
  EXPECT_EQ(t.records.size(), 3u);
  EXPECT_NEAR(t.time_open_s, 1752003261.854, 1e-6);
}

TEST(RealLogBadInput, LowerEnvelopeKnownAnswer) {
  // Points on y = 2 + 0.5 x plus non-negative latencies; the envelope recovers the line.
  std::vector<double> x, y;
  for (int i = 0; i <= 100; ++i) {
    x.push_back(i);
    y.push_back(2 + 0.5 * i + ((i * 37) % 11 == 0 ? 0.0 : 0.01 * ((i * 37) % 11)));
  }
  const Eigen::Vector2d l = lower_envelope_line(x, y);
  EXPECT_NEAR(l[0], 2.0, 1e-12);
  EXPECT_NEAR(l[1], 0.5, 1e-12);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_GE(y[i], l[0] + l[1] * x[i] - 1e-12);
}

}  // namespace
}  // namespace winta::io

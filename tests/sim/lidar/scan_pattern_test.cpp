// Scan patterns: counts per sweep, timing, angular coverage, non-repetition.
#include "sim/lidar/scan_pattern.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

namespace winta::sim {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

LidarOptions with_model(LidarModel model) {
  LidarOptions o;
  o.model = model;
  return o;
}

double elevation_deg(const Eigen::Vector3d& d) { return std::asin(d.z()) / kDeg; }
double azimuth_deg(const Eigen::Vector3d& d) { return std::atan2(d.y(), d.x()) / kDeg; }

TEST(ScanPattern, SpinningCountsTimesAndBeams) {
  struct Case { LidarModel model; int beams; int columns; double el_min, el_max; };
  for (const Case c : {Case{LidarModel::Vlp16, 16, 1800, -15, 15}, Case{LidarModel::Hdl32, 32, 1800, -30.67, 10.67},
                       Case{LidarModel::Os1_64, 64, 1024, -22.5, 22.5}}) {
    const ScanPattern p(with_model(c.model));
    std::vector<ScanRay> rays;
    p.generate(3.7, rays);
    ASSERT_EQ(rays.size(), static_cast<std::size_t>(c.beams * c.columns)) << lidar_model_name(c.model);
    EXPECT_EQ(p.nominal_rays_per_scan(), rays.size());
    EXPECT_EQ(p.packet_stride(), c.beams);
    std::set<int> rings;
    double el_lo = 90, el_hi = -90;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const ScanRay& r = rays[i];
      EXPECT_NEAR(r.dir_s.norm(), 1.0, 1e-12);
      const int col = static_cast<int>(i) / c.beams;
      EXPECT_NEAR(r.t_offset_s, col * 0.1 / c.columns, 1e-12);  // column firing time
      rings.insert(r.ring);
      el_lo = std::min(el_lo, elevation_deg(r.dir_s));
      el_hi = std::max(el_hi, elevation_deg(r.dir_s));
      if (i % c.beams > 0) {  // ring 0 lowest
        EXPECT_GT(elevation_deg(r.dir_s), elevation_deg(rays[i - 1].dir_s));
      }
    }
    EXPECT_EQ(rings.size(), static_cast<std::size_t>(c.beams));
    EXPECT_NEAR(el_lo, c.el_min, 0.01);
    EXPECT_NEAR(el_hi, c.el_max, 0.02);
    // sweep starts at the rear and turns clockwise seen from above (azimuth decreasing)
    EXPECT_NEAR(std::abs(azimuth_deg(rays[0].dir_s)), 180.0, 1e-9);
    EXPECT_LT(azimuth_deg(rays[c.beams * c.columns / 4].dir_s), 91.0);
    EXPECT_GT(azimuth_deg(rays[c.beams * c.columns / 4].dir_s), 89.0);
  }
  LidarOptions os = with_model(LidarModel::Os1_64);
  os.os1_columns = 2048;
  EXPECT_EQ(ScanPattern(os).nominal_rays_per_scan(), 64u * 2048u);
  LidarOptions fast = with_model(LidarModel::Vlp16);
  fast.scan_rate_hz = 20;  // 0.4 deg at 20 Hz
  EXPECT_EQ(ScanPattern(fast).columns(), 900);
}

TEST(ScanPattern, CustomTableKeepsRingNumbers) {
  LidarOptions o = with_model(LidarModel::Custom);
  o.custom_elevations_deg = {-5.0, 3.0, 0.0};
  o.custom_azimuth_step_deg = 1.0;
  const ScanPattern p(o);
  std::vector<ScanRay> rays;
  p.generate(0.0, rays);
  ASSERT_EQ(rays.size(), 3u * 360u);
  for (const ScanRay& r : rays) {
    const double expected[3] = {-5.0, 3.0, 0.0};
    EXPECT_NEAR(elevation_deg(r.dir_s), expected[r.ring], 1e-9);
  }
  o.custom_elevations_deg.clear();
  EXPECT_THROW(ScanPattern{o}, std::invalid_argument);
}

// Fraction of cells of a grid hit by the rays (cells given by a caller's index function).
template <typename CellFn>
double coverage(const std::vector<ScanRay>& rays, int n_cells, CellFn cell) {
  std::set<int> hit;
  for (const ScanRay& r : rays) {
    const int c = cell(r.dir_s);
    if (c >= 0) hit.insert(c);
  }
  return static_cast<double>(hit.size()) / n_cells;
}

TEST(ScanPattern, Mid70RosetteFillsItsCircle) {
  const ScanPattern p(with_model(LidarModel::Mid70));
  EXPECT_NEAR(p.mid70_half_fov_rad(), 35.2 * kDeg, 1e-12);
  // 1 deg cells of the (off-axis angle, roll) image plane inside a 34 deg circle
  std::vector<int> cell_ids;
  int n_cells = 0;
  std::vector<int> grid(80 * 80, -1);
  for (int i = 0; i < 80; ++i) {
    for (int j = 0; j < 80; ++j) {
      const double u = i - 40 + 0.5, v = j - 40 + 0.5;
      if (std::hypot(u, v) < 34.0) grid[i * 80 + j] = n_cells++;
    }
  }
  const auto cell = [&](const Eigen::Vector3d& d) {
    const double a = std::acos(std::min(1.0, d.x())) / kDeg;
    const double rho = std::hypot(d.y(), d.z());
    const double u = rho > 0 ? a * d.y() / rho : 0, v = rho > 0 ? a * d.z() / rho : 0;
    const int i = static_cast<int>(std::floor(u + 40)), j = static_cast<int>(std::floor(v + 40));
    return (i < 0 || j < 0 || i >= 80 || j >= 80) ? -1 : grid[i * 80 + j];
  };
  std::vector<ScanRay> all, scan;
  double cov1 = 0;
  for (int k = 0; k < 10; ++k) {
    p.generate(0.1 * k, scan);
    ASSERT_EQ(scan.size(), 10000u);  // 100 k pts/s at 10 Hz
    for (const ScanRay& r : scan) {
      EXPECT_LE(std::acos(std::min(1.0, r.dir_s.x())), 35.2 * kDeg + 1e-9);
      EXPECT_GE(r.t_offset_s, 0.0);
      EXPECT_LT(r.t_offset_s, 0.1);
    }
    all.insert(all.end(), scan.begin(), scan.end());
    if (k == 0) cov1 = coverage(all, n_cells, cell);
  }
  const double cov10 = coverage(all, n_cells, cell);
  std::printf("mid70 coverage of 1-deg cells: 1 scan %.3f, 10 scans %.3f\n", cov1, cov10);
  EXPECT_GT(cov10, 0.95);  // fills its circle within a second
  EXPECT_GT(cov10, cov1 + 0.1);  // non-repetitive: more sweeps cover more
}

TEST(ScanPattern, LivoxPatternContinuesAcrossSweeps) {
  const ScanPattern p(with_model(LidarModel::Mid70));
  std::vector<ScanRay> a, b;
  p.generate(0.0, a);
  p.generate(0.1, b);
  // the next sweep continues the pattern: one 10 us pulse later, not a repetition
  EXPECT_NEAR(b.front().t_offset_s + 0.1 - a.back().t_offset_s, 1e-5, 1e-12);
  EXPECT_GT((a.front().dir_s - b.front().dir_s).norm(), 1e-3);
}

TEST(ScanPattern, Mid360CoverageGrowsOverSweeps) {
  const ScanPattern p(with_model(LidarModel::Mid360));
  EXPECT_EQ(p.num_rings(), 4);
  // 1 x 1 deg cells over 360 x (-7..52)
  const int n_az = 360, n_el = 59;
  const auto cell = [&](const Eigen::Vector3d& d) {
    const int ia = std::min(n_az - 1, static_cast<int>(std::floor(azimuth_deg(d) + 180.0)));
    const int ie = std::min(n_el - 1, static_cast<int>(std::floor(elevation_deg(d) + 7.0)));
    return ie < 0 ? -1 : ia * n_el + ie;
  };
  std::vector<ScanRay> all, scan;
  std::vector<double> cov;
  for (int k = 0; k < 5; ++k) {
    p.generate(0.1 * k, scan);
    ASSERT_EQ(scan.size(), 20000u);  // 200 k pts/s at 10 Hz
    std::set<int> az_bins;
    for (const ScanRay& r : scan) {
      EXPECT_GE(elevation_deg(r.dir_s), -7.0 - 1e-9);
      EXPECT_LE(elevation_deg(r.dir_s), 52.0 + 1e-9);
      az_bins.insert(std::min(71, static_cast<int>(std::floor((azimuth_deg(r.dir_s) + 180.0) / 5.0))));
    }
    EXPECT_EQ(az_bins.size(), 72u);  // 360 deg within every sweep
    all.insert(all.end(), scan.begin(), scan.end());
    cov.push_back(coverage(all, n_az * n_el, cell));
  }
  std::printf("mid360 coverage of 1-deg cells after 1..5 sweeps: %.3f %.3f %.3f %.3f %.3f\n", cov[0], cov[1], cov[2],
              cov[3], cov[4]);
  for (int k = 1; k < 5; ++k) EXPECT_GT(cov[k], cov[k - 1]);
  EXPECT_GT(cov[0], 0.4);
  EXPECT_GT(cov[4], 0.9);
}

TEST(LidarOptions, ValidateNamesBadFields) {
  LidarOptions o;
  EXPECT_TRUE(o.validate().empty());
  o.scan_rate_hz = 0;
  o.range_sigma_m = -1;
  o.dropout_probability = 2;
  o.num_threads = 0;
  const auto bad = o.validate();
  ASSERT_EQ(bad.size(), 4u);
  EXPECT_NE(bad[0].find("scan_rate_hz"), std::string::npos);
  EXPECT_NE(bad[1].find("range_sigma_m"), std::string::npos);
  EXPECT_NE(bad[2].find("dropout_probability"), std::string::npos);
  EXPECT_NE(bad[3].find("num_threads"), std::string::npos);
  EXPECT_EQ(lidar_model_from_name("os1-64"), LidarModel::Os1_64);
  EXPECT_EQ(lidar_model_from_name("mid360"), LidarModel::Mid360);
  EXPECT_FALSE(lidar_model_from_name("hdl64").has_value());
  EXPECT_DOUBLE_EQ(with_model(LidarModel::Mid70).effective_max_range_m(), 260.0);
}

TEST(ScanPattern, SweepInBlocksIsBitIdenticalToGenerate) {
  // the simulator streams a sweep block by block; the rays must not depend on the block size
  LidarOptions custom = with_model(LidarModel::Custom);
  custom.custom_elevations_deg = {3.0, -1.0, 7.5};
  custom.custom_azimuth_step_deg = 0.5;
  for (const LidarOptions& o : {with_model(LidarModel::Vlp16), with_model(LidarModel::Os1_64), custom,
                                with_model(LidarModel::Mid70), with_model(LidarModel::Mid360)}) {
    const ScanPattern p(o);
    for (double t_start : {0.0, 0.1, 1234.5678}) {
      std::vector<ScanRay> whole;
      p.generate(t_start, whole);
      for (std::size_t block : {std::size_t{1}, std::size_t{7}, std::size_t{2048}, whole.size() + 5}) {
        ScanPattern::Sweep sweep = p.sweep(t_start);
        ASSERT_EQ(sweep.size(), whole.size());
        std::vector<ScanRay> part;
        std::size_t i = 0;
        while (sweep.remaining() > 0) {
          sweep.next(block, part);
          ASSERT_EQ(part.size(), std::min(block, whole.size() - i));
          for (const ScanRay& r : part) {
            ASSERT_LT(i, whole.size());
            const ScanRay& w = whole[i++];
            // exact equality: the same operations in the same order
            ASSERT_EQ(r.t_offset_s, w.t_offset_s);
            ASSERT_EQ(r.dir_s.x(), w.dir_s.x());
            ASSERT_EQ(r.dir_s.y(), w.dir_s.y());
            ASSERT_EQ(r.dir_s.z(), w.dir_s.z());
            ASSERT_EQ(r.ring, w.ring);
          }
        }
        EXPECT_EQ(i, whole.size());
        sweep.next(block, part);  // exhausted: nothing more
        EXPECT_TRUE(part.empty());
      }
    }
  }
}

}  // namespace
}  // namespace winta::sim

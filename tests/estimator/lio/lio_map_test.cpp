// Voxel downsampling, the voxel-hash map's approximate kNN and the plane fit: known answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <Eigen/Geometry>
#include <cmath>

#include "core/random.h"
#include "estimator/lio/plane_fit.h"
#include "estimator/lio/voxel_downsample.h"
#include "estimator/lio/voxel_hash_map.h"

namespace winta::est {
namespace {

TEST(VoxelDownsample, CountsAndCentroids) {
  // 4 voxels of 0.5 m, with 1, 2, 3 and 4 points at known positions (incl. negative coordinates).
  std::vector<Eigen::Vector3f> pts = {
      {0.1f, 0.1f, 0.1f},                                                    // voxel (0,0,0)
      {0.6f, 0.1f, 0.1f}, {0.8f, 0.3f, 0.1f},                               // voxel (1,0,0)
      {-0.1f, -0.1f, -0.1f}, {-0.3f, -0.2f, -0.4f}, {-0.2f, -0.3f, -0.1f},   // voxel (-1,-1,-1)
      {5.1f, 5.1f, 5.1f}, {5.2f, 5.2f, 5.2f}, {5.3f, 5.3f, 5.3f}, {5.4f, 5.4f, 5.4f}};
  const auto out = voxel_downsample(pts, 0.5f);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_NEAR((out[0] - Eigen::Vector3f(0.1f, 0.1f, 0.1f)).norm(), 0.0, 1e-6);
  EXPECT_NEAR((out[1] - Eigen::Vector3f(0.7f, 0.2f, 0.1f)).norm(), 0.0, 1e-6);
  EXPECT_NEAR((out[2] - Eigen::Vector3f(-0.2f, -0.2f, -0.2f)).norm(), 0.0, 1e-6);
  EXPECT_NEAR((out[3] - Eigen::Vector3f(5.25f, 5.25f, 5.25f)).norm(), 0.0, 1e-5);
}

TEST(VoxelDownsample, NearestToCentroidKeepsAMeasuredPoint) {
  // One voxel, centroid (-0.2, -0.2, -0.2): the closest measured point is the third.
  const std::vector<Eigen::Vector3f> pts = {{-0.1f, -0.1f, -0.1f}, {-0.3f, -0.2f, -0.4f}, {-0.2f, -0.3f, -0.1f}};
  const auto out = voxel_downsample(pts, 0.5f, DownsampleMode::NearestToCentroid);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0], pts[2]);
}

TEST(VoxelDownsample, GridOfPointsKeepsOnePerVoxel) {
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) pts.emplace_back(0.1f * i + 0.05f, 0.1f * j + 0.05f, 0.25f);  // 4 m x 4 m
  const auto out = voxel_downsample(pts, 1.0f);
  EXPECT_EQ(out.size(), 16u);
  for (const auto& p : out) EXPECT_NEAR(std::fmod(p.x(), 1.0f), 0.5f, 1e-4);
}

std::vector<Eigen::Vector3f> brute_knn(const std::vector<Eigen::Vector3f>& pts, const Eigen::Vector3f& q, int k) {
  std::vector<std::pair<float, int>> d;
  for (int i = 0; i < static_cast<int>(pts.size()); ++i) d.emplace_back((pts[i] - q).squaredNorm(), i);
  std::partial_sort(d.begin(), d.begin() + k, d.end());
  std::vector<Eigen::Vector3f> out;
  for (int i = 0; i < k; ++i) out.push_back(pts[d[i].second]);
  return out;
}

// The approximate search is exact whenever the true k-th neighbour lies inside the searched
// block: within one voxel for Full27, within half a voxel for Octant8.
void check_knn_against_brute_force(NeighbourVoxels nb, float exact_radius_fraction) {
  Rng rng(42);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 20000; ++i)
    pts.emplace_back(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-2, 2));
  VoxelMapOptions mo;
  mo.voxel_m = 1.0;
  mo.max_points_per_voxel = 255;
  mo.min_point_spacing_m = 0.0;
  mo.neighbours = nb;
  VoxelHashMap map(mo);
  map.insert(pts);
  ASSERT_EQ(map.num_points(), pts.size());
  std::vector<Eigen::Vector3f> got;
  std::vector<float> got_d2;
  int checked = 0;
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3f q(rng.uniform(-9, 9), rng.uniform(-9, 9), rng.uniform(-1.5, 1.5));
    const auto want = brute_knn(pts, q, 5);
    map.knn(q, 5, &got, &got_d2);
    ASSERT_EQ(got.size(), 5u);
    for (int j = 1; j < 5; ++j) EXPECT_LE(got_d2[j - 1], got_d2[j]);
    if ((want[4] - q).norm() >= exact_radius_fraction * mo.voxel_m) continue;
    ++checked;
    for (int j = 0; j < 5; ++j) EXPECT_NEAR((got[j] - want[j]).norm(), 0.0, 1e-6) << "query " << i << " nb " << j;
  }
  EXPECT_GT(checked, 300);
}

TEST(VoxelHashMap, Full27KnnMatchesBruteForce) { check_knn_against_brute_force(NeighbourVoxels::Full27, 1.0f); }
TEST(VoxelHashMap, Octant8KnnMatchesBruteForce) { check_knn_against_brute_force(NeighbourVoxels::Octant8, 0.5f); }
TEST(VoxelHashMap, Centre7KnnFindsNearPoints) {
  // Centre7 misses edge/corner voxels, but a neighbour within half a voxel along one axis is found.
  VoxelMapOptions mo;
  mo.neighbours = NeighbourVoxels::Centre7;
  VoxelHashMap map(mo);
  map.insert({{0.5f, 0.5f, 0.5f}, {1.5f, 0.5f, 0.5f}, {2.5f, 2.5f, 2.5f}});
  std::vector<Eigen::Vector3f> got;
  std::vector<float> d2;
  map.knn({0.9f, 0.5f, 0.5f}, 5, &got, &d2);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_NEAR(d2[0], 0.16f, 1e-5);
  EXPECT_NEAR(d2[1], 0.36f, 1e-5);
}

TEST(VoxelHashMap, CapacitySpacingAndRemoval) {
  VoxelMapOptions mo;
  mo.voxel_m = 1.0;
  mo.max_points_per_voxel = 3;
  mo.min_point_spacing_m = 0.2;
  VoxelHashMap map(mo);
  // Same voxel: 0.1 m apart is rejected, then the capacity of 3 stops the rest.
  map.insert({{0.1f, 0.1f, 0.1f}, {0.2f, 0.1f, 0.1f}, {0.5f, 0.1f, 0.1f}, {0.9f, 0.1f, 0.1f}, {0.9f, 0.9f, 0.9f}});
  EXPECT_EQ(map.num_voxels(), 1u);
  EXPECT_EQ(map.num_points(), 3u);
  // Thousands of voxels; removing beyond 10 m keeps exactly those whose centre is within 10 m.
  std::vector<Eigen::Vector3f> far;
  for (int x = -30; x < 30; ++x)
    for (int y = -30; y < 30; ++y) far.emplace_back(x + 0.5f, y + 0.5f, 0.5f);
  map.insert(far);
  map.remove_far({0.f, 0.f, 0.f}, 10.0f);
  std::size_t expect = 0;
  for (const auto& p : far) expect += (p.norm() <= 10.0f);
  EXPECT_EQ(map.num_voxels(), expect);
  std::vector<Eigen::Vector3f> got;
  std::vector<float> d2;
  map.knn({0.4f, 0.4f, 0.4f}, 5, &got, &d2);  // the index still works after the rebuild
  ASSERT_FALSE(got.empty());
  map.knn({25.5f, 25.5f, 0.5f}, 5, &got, &d2);
  EXPECT_TRUE(got.empty());
}

// Points of the plane z = 2.3 on a 3 x 3 lattice 0.3 m apart over the map voxel (0, 0, 2), so they
// span the plane (fit_plane's extent test).
std::vector<Eigen::Vector3f> voxel_floor_points(int n) {
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < n; ++i) pts.emplace_back(0.2f + 0.3f * (i % 3), 0.2f + 0.3f * (i / 3), 2.3f);
  return pts;
}

TEST(VoxelHashMap, VoxelPlaneIsThePlaneAtItsKnownDistance) {
  VoxelMapOptions mo;
  mo.max_points_per_voxel = 16;
  mo.plane_min_points = 8;
  VoxelHashMap map(mo);
  map.insert(voxel_floor_points(8));
  const Plane* plane = map.voxel_plane({0.6f, 0.4f, 2.9f});  // anywhere inside that voxel
  ASSERT_NE(plane, nullptr);
  // n . x + d = 0 with |n| = 1: the plane z = 2.3, i.e. n = +-e_z and d = -+2.3
  EXPECT_NEAR(std::abs(plane->normal.z()), 1.0, 1e-9);
  EXPECT_NEAR(plane->normal.dot(Eigen::Vector3d(0.6, 0.4, 2.9)) + plane->d, 0.6 * plane->normal.z(), 1e-6);
  EXPECT_EQ(map.voxel_plane({0.5f, 0.5f, 1.5f}), nullptr);  // an empty voxel
}

TEST(VoxelHashMap, VoxelPlaneNeedsEnoughPlanarPointsAndIsRefitted) {
  VoxelMapOptions mo;
  mo.max_points_per_voxel = 16;
  mo.plane_min_points = 8;
  mo.plane_threshold_m = 0.05;
  VoxelHashMap map(mo);
  map.insert(voxel_floor_points(7));
  EXPECT_EQ(map.voxel_plane({0.5f, 0.5f, 2.5f}), nullptr);  // 7 < plane_min_points
  map.insert({{0.5f, 0.8f, 2.3f}});
  ASSERT_NE(map.voxel_plane({0.5f, 0.5f, 2.5f}), nullptr);  // 8: fitted now
  // A point 0.4 m off the plane (a pole in a ground voxel): the cached fit is stale and the refit
  // fails the threshold, so the voxel no longer answers (the caller falls back to kNN).
  map.insert({{0.8f, 0.8f, 2.7f}});
  EXPECT_EQ(map.voxel_plane({0.5f, 0.5f, 2.5f}), nullptr);
}

TEST(VoxelHashMap, VoxelPlanesSurvivePruning) {
  VoxelMapOptions mo;
  mo.max_points_per_voxel = 16;
  VoxelHashMap map(mo);
  std::vector<Eigen::Vector3f> pts;
  for (int vx = -20; vx <= 20; vx += 10)
    for (const Eigen::Vector3f& p : voxel_floor_points(8)) pts.push_back(p + Eigen::Vector3f(static_cast<float>(vx), 0.f, 0.f));
  map.insert(pts);
  for (int vx = -20; vx <= 20; vx += 10) ASSERT_NE(map.voxel_plane({vx + 0.5f, 0.5f, 2.5f}), nullptr);
  map.remove_far({10.f, 0.f, 2.f}, 15.0f);  // keeps the voxels at x = 0, 10, 20
  EXPECT_EQ(map.voxel_plane({-19.5f, 0.5f, 2.5f}), nullptr);
  for (int vx = 0; vx <= 20; vx += 10) {
    const Plane* plane = map.voxel_plane({vx + 0.5f, 0.5f, 2.5f});
    ASSERT_NE(plane, nullptr);
    EXPECT_NEAR(std::abs(plane->normal.dot(Eigen::Vector3d(vx + 0.5, 0.5, 2.3)) + plane->d), 0.0, 1e-6);
  }
}

TEST(PlaneFit, RecoversKnownPlane) {
  const Eigen::Vector3d n = Eigen::Vector3d(1, 2, -2).normalized();
  const double d = -3.0;
  Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
  std::vector<Eigen::Vector3f> pts;
  Rng rng(7);
  for (int i = 0; i < 5; ++i) {
    const Eigen::Vector3d p = -d * n + rng.uniform(-0.5, 0.5) * u + rng.uniform(-0.5, 0.5) * v + rng.normal(0, 0.002) * n;
    pts.push_back(p.cast<float>());
  }
  const Plane pl = fit_plane(pts, 0.1);
  ASSERT_TRUE(pl.valid);
  const double sign = pl.normal.dot(n) > 0 ? 1 : -1;
  EXPECT_NEAR((sign * pl.normal - n).norm(), 0.0, 0.02);
  EXPECT_NEAR(sign * pl.d, d, 0.01);
  // One point 0.3 m off the plane: the 0.1 m test rejects the fit.
  pts[2] += (0.3 * n).cast<float>();
  EXPECT_FALSE(fit_plane(pts, 0.1).valid);
  // Collinear points have no plane.
  std::vector<Eigen::Vector3f> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}};
  EXPECT_FALSE(fit_plane(line, 0.1).valid);
}

}  // namespace
}  // namespace winta::est

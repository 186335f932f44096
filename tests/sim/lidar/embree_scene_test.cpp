// EmbreeScene: geometry conversion from MuJoCo geoms, distances, occlusion, vehicle exclusion.
#include "sim/lidar/embree_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lidar_test_world.h"

namespace winta::sim {
namespace {

using test::load_mjcf;
using test::wrap_world;

TEST(EmbreeScene, PlaneAndBoxDistances) {
  auto m = load_mjcf(wrap_world(
      "<geom type='plane' size='0 0 1'/>"
      "<geom type='box' size='1 2 3' pos='10 0 3' euler='0 0 30'/>"));
  const EmbreeScene scene(m.get(), -1);
  EXPECT_EQ(scene.included_geoms().size(), 2u);
  // straight down from 2 m
  const RayHit down = scene.intersect({5, 5, 2}, {0, 0, -1});
  ASSERT_TRUE(down.hit());
  EXPECT_NEAR(down.t_m, 2.0, 1e-5);
  EXPECT_EQ(down.geom_id, 0);
  EXPECT_NEAR(std::abs(down.n_w.z()), 1.0, 1e-6);
  // slanted to the plane: 2 / sin(20 deg)
  const double e = 20.0 * 3.14159265358979 / 180.0;
  const RayHit slant = scene.intersect({0, 0, 2}, {std::cos(e), 0, -std::sin(e)}, 0.0, 1e9);
  ASSERT_TRUE(slant.hit());
  EXPECT_NEAR(slant.t_m, 2.0 / std::sin(e), 1e-4 * 2.0 / std::sin(e));
  // rotated box: the ray through its centre along the face normal (-x' rotated by 30 deg)
  const Eigen::Vector3d n_face(-std::cos(30 * 3.14159265358979 / 180), -std::sin(30 * 3.14159265358979 / 180), 0);
  const Eigen::Vector3d centre(10, 0, 3);
  const RayHit face = scene.intersect(centre + 6.0 * n_face, -n_face);
  ASSERT_TRUE(face.hit());
  EXPECT_NEAR(face.t_m, 5.0, 1e-5);  // 6 m from the centre, half extent 1
  EXPECT_EQ(face.geom_id, 1);
  EXPECT_NEAR(std::abs(face.n_w.cast<double>().dot(n_face)), 1.0, 1e-5);
  // tfar limits the hit
  EXPECT_FALSE(scene.intersect(centre + 6.0 * n_face, -n_face, 0.0, 4.9).hit());
}

TEST(EmbreeScene, CurvedGeomsWithinTessellationError) {
  auto m = load_mjcf(wrap_world(
      "<geom type='sphere' size='0.5' pos='0 10 1'/>"
      "<geom type='cylinder' size='0.3 2' pos='10 0 2'/>"
      "<geom type='capsule' size='0.4 1' pos='-10 0 3'/>"
      "<geom type='ellipsoid' size='1 2 0.5' pos='0 -10 1'/>"));
  const EmbreeScene scene(m.get(), -1);
  // worst radial error r (pi/n)^2 / 4 with n = 48
  const double k = std::pow(3.14159265358979 / 48, 2) / 4 * 1.5;
  for (double a : {0.0, 0.1, 0.3, 0.77}) {  // approach angles around the axis
    const Eigen::Vector3d d(std::sin(a), std::cos(a), 0);
    EXPECT_NEAR(scene.intersect(Eigen::Vector3d(0, 10, 1) - 5 * d, d).t_m, 4.5, 0.5 * k + 1e-5);
    const Eigen::Vector3d dc(std::cos(a), std::sin(a), 0);
    EXPECT_NEAR(scene.intersect(Eigen::Vector3d(10, 0, 1.5) - 5 * dc, dc).t_m, 4.7, 0.3 * k + 1e-5);
  }
  EXPECT_NEAR(scene.intersect({-10, 0, 10}, {0, 0, -1}).t_m, 10 - (3 + 1 + 0.4), 0.4 * k + 1e-5);  // capsule top
  EXPECT_NEAR(scene.intersect({0, -10, 10}, {0, 0, -1}).t_m, 10 - 1.5, 0.5 * k + 1e-5);           // ellipsoid top
  EXPECT_NEAR(scene.intersect({0, -20, 1}, {0, 1, 0}).t_m, 8.0, 2.0 * k + 1e-5);                   // ellipsoid side
}

TEST(EmbreeScene, MeshGeomUsesModelVertices) {
  // a tetrahedron mesh; its top vertex at z = 1 above the mesh frame
  auto m = load_mjcf(
      "<mujoco><asset><mesh name='tet' vertex='0 0 0  1 0 0  0 1 0  0 0 1'/></asset>"
      "<worldbody><geom type='mesh' mesh='tet' pos='0 0 0'/></worldbody></mujoco>");
  const EmbreeScene scene(m.get(), -1);
  ASSERT_EQ(scene.num_triangles(), 4);
  // straight down through (0.2, 0.2): the slanted face x + y + z = 1 -> z = 0.6
  const RayHit h = scene.intersect({0.2, 0.2, 5}, {0, 0, -1});
  ASSERT_TRUE(h.hit());
  EXPECT_NEAR(h.t_m, 5.0 - 0.6, 1e-5);
}

TEST(EmbreeScene, OcclusionForSkyVisibility) {
  auto m = load_mjcf(wrap_world("<geom type='plane' size='0 0 1'/><geom type='box' size='5 5 1' pos='0 0 20'/>"));
  const EmbreeScene scene(m.get(), -1);
  EXPECT_TRUE(scene.occluded({0, 0, 1}, {0, 0, 1}));
  EXPECT_FALSE(scene.occluded({0, 0, 1}, {0, 0, 1}, 10.0));  // box starts at 19 m
  EXPECT_FALSE(scene.occluded({30, 0, 1}, {0, 0, 1}));
  EXPECT_TRUE(scene.occluded({30, 0, 1}, Eigen::Vector3d(-1, 0, 0.7).normalized()));
  const auto fn = scene.occlusion_function();
  EXPECT_TRUE(fn({1, 1, 1}, {0, 0, 1}));
  EXPECT_FALSE(fn({1, 1, 1}, {1, 0, 0}));
}

TEST(EmbreeScene, VehicleSubtreeIsExcluded) {
  auto m = load_mjcf(wrap_world(
      "<geom type='plane' size='0 0 1'/>"
      "<geom type='box' size='1 1 1' pos='0 20 1'/>"
      "<body name='car' pos='0 0 1'><freejoint/><geom type='box' size='2 1 0.5'/>"
      "  <body name='mast' pos='0 0 0.5'><geom type='cylinder' size='0.1 0.5'/>"
      "    <body name='head'><geom type='sphere' size='0.2'/></body></body></body>"));
  const int car = mj_name2id(m.get(), mjOBJ_BODY, "car");
  ASSERT_GT(car, 0);
  const EmbreeScene all(m.get(), -1);
  const EmbreeScene world(m.get(), car);
  EXPECT_EQ(all.included_geoms().size(), 5u);
  ASSERT_EQ(world.included_geoms().size(), 2u);
  for (int g : world.included_geoms()) EXPECT_FALSE(body_in_subtree(m.get(), m->geom_bodyid[g], car));
  // from inside the car box: with the car excluded the ray reaches the ground / the far box
  EXPECT_NEAR(world.intersect({0, 0, 1}, {0, 0, -1}).t_m, 1.0, 1e-5);
  EXPECT_NEAR(world.intersect({0, 0, 1.2}, {0, 1, 0}).t_m, 19.0, 1e-4);
  EXPECT_LT(all.intersect({0, 0, 1.2}, {0, 1, 0}).t_m, 1.5f);
  // sky from the head: occluded by nothing once the car (mast, head) is excluded
  EXPECT_FALSE(world.occluded({0, 0, 1.5}, {0, 0, 1}));
  EXPECT_TRUE(all.occluded({0, 0, 1.0}, {0, 0, 1}));
}

TEST(EmbreeScene, SkipsTransparentGeomsLikeMjRay) {
  auto m = load_mjcf(
      "<mujoco><asset><material name='glass' rgba='1 1 1 0'/></asset><worldbody>"
      "<geom type='box' size='1 1 1' pos='0 0 5' rgba='1 0 0 0'/>"
      "<geom type='box' size='1 1 1' pos='0 0 10' material='glass'/>"
      "<geom type='box' size='1 1 1' pos='0 0 15'/></worldbody></mujoco>");
  const EmbreeScene scene(m.get(), -1);
  EXPECT_NEAR(scene.intersect({0, 0, 0}, {0, 0, 1}).t_m, 14.0, 1e-5);
  EmbreeSceneOptions keep;
  keep.skip_transparent = false;
  EXPECT_NEAR(EmbreeScene(m.get(), -1, keep).intersect({0, 0, 0}, {0, 0, 1}).t_m, 4.0, 1e-5);
  // mj_ray agrees with the default
  mjData* d = mj_makeData(m.get());
  mj_forward(m.get(), d);
  const mjtNum p[3] = {0, 0, 0}, v[3] = {0, 0, 1};
  int gid = -1;
  EXPECT_NEAR(mj_ray(m.get(), d, p, v, nullptr, 1, -1, &gid), 14.0, 1e-9);
  mj_deleteData(d);
}

TEST(EmbreeScene, RejectsBadInput) {
  auto m = load_mjcf(wrap_world("<geom type='plane' size='0 0 1'/>"));
  EXPECT_THROW(EmbreeScene(nullptr, -1), std::invalid_argument);
  EXPECT_THROW(EmbreeScene(m.get(), 99), std::invalid_argument);
  EmbreeSceneOptions bad;
  bad.curve_segments = 3;
  bad.plane_tile_m = 0;
  EXPECT_EQ(bad.validate().size(), 2u);
  EXPECT_THROW(EmbreeScene(m.get(), -1, bad), std::invalid_argument);
}

}  // namespace
}  // namespace winta::sim

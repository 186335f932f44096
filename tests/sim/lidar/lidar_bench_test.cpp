// Embree vs mj_ray on the same rays: every ray agrees on hit/miss and distance; prints speed.
#include "sim/lidar/lidar_bench.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "lidar_test_world.h"

namespace winta::sim {
namespace {

TEST(LidarBench, EmbreeAgreesWithMjRayOnBoxWorld) {
  auto m = test::load_mjcf(test::box_city_xml(12));
  const EmbreeScene scene(m.get(), -1);
  LidarBenchOptions o;
  o.lidar.model = LidarModel::Vlp16;
  o.repeats = 1;
  const LidarBenchResult r = bench_embree_vs_mjray(m.get(), nullptr, scene, o);
  EXPECT_EQ(r.n_rays, 16u * 1800u);
  EXPECT_GT(r.n_hits_mjray, r.n_rays / 3);
  EXPECT_EQ(r.n_hits_embree, r.n_hits_mjray);
  EXPECT_EQ(r.n_hit_miss_disagreements, 0u);
  EXPECT_LT(r.max_abs_distance_diff_m, 1e-3);
}

TEST(LidarBench, MjRaySkipsTheWholeVehicleSubtree) {
  auto m = test::load_mjcf(test::wrap_world(
      "<geom type='plane' size='0 0 1'/><geom type='box' size='2 2 3' pos='15 3 3'/>"
      "<body name='car' pos='0 0 1'><freejoint/><geom type='box' size='2 1 0.5'/>"
      "  <body name='mast' pos='0 0 0.5'><geom type='cylinder' size='0.1 0.5'/>"
      "    <body name='head'><geom type='sphere' size='0.2'/></body></body></body>"));
  const int car = mj_name2id(m.get(), mjOBJ_BODY, "car");
  const EmbreeScene scene(m.get(), car);
  LidarBenchOptions o;
  o.lidar.model = LidarModel::Vlp16;
  o.repeats = 1;
  o.p_w_sensor_m = {0.6, 0.0, 1.6};  // beside the mast, inside nothing
  o.mj_body_exclude = car;
  const LidarBenchResult r = bench_embree_vs_mjray(m.get(), nullptr, scene, o);
  EXPECT_EQ(r.n_hit_miss_disagreements, 0u);
  EXPECT_LT(r.max_abs_distance_diff_m, 1e-3);
  o.mj_body_exclude = -1;  // mj_ray now sees the mast and head that the scene left out
  EXPECT_GT(bench_embree_vs_mjray(m.get(), nullptr, scene, o).max_abs_distance_diff_m, 1.0);
}

// Speed is measured and printed, never asserted (shared 2-core machine).
TEST(LidarBench, CitySpinning32BeamPrintsSpeed) {
  auto m = test::load_mjcf(test::box_city_xml(50));  // 50 boxes + plane ~ a 600-triangle block
  const EmbreeScene scene(m.get(), -1);
  LidarBenchOptions o;  // hdl32: 32 beams x 1800 azimuths
  o.repeats = 3;
  const LidarBenchResult r = bench_embree_vs_mjray(m.get(), nullptr, scene, o);
  std::printf(
      "bench lidar: %zu rays, %d triangles | rtcIntersect16 %.1f Mrays/s | rtcIntersect1 %.1f Mrays/s | mj_ray %.2f "
      "Mrays/s | ratio %.1fx | full scan() %.1f Mrays/s | max |dt| %.2e m | hit/miss disagreements %zu (hits "
      "%zu/%zu)\n",
      r.n_rays, scene.num_triangles(), r.embree16_mrays_s, r.embree1_mrays_s, r.mjray_mrays_s,
      r.ratio_embree16_over_mjray, r.full_scan_mrays_s, r.max_abs_distance_diff_m, r.n_hit_miss_disagreements, r.n_hits_embree,
      r.n_hits_mjray);
  EXPECT_EQ(r.n_rays, 32u * 1800u);
  EXPECT_LE(r.n_hit_miss_disagreements, r.n_rays / 10000);  // edge grazes only
  EXPECT_LT(r.max_abs_distance_diff_m, 2e-3);
  EXPECT_GT(r.full_scan_mrays_s, 0.0);
}

TEST(LidarBench, LivoxPatternsPrintSpeed) {
  auto m = test::load_mjcf(test::box_city_xml(50));
  const EmbreeScene scene(m.get(), -1);
  for (const LidarModel model : {LidarModel::Mid70, LidarModel::Mid360}) {
    LidarBenchOptions o;
    o.lidar.model = model;
    o.repeats = 2;
    o.mj_ray_all_rays = false;
    const LidarBenchResult r = bench_embree_vs_mjray(m.get(), nullptr, scene, o);
    std::printf("bench lidar %s: %zu rays | rtcIntersect16 %.1f Mrays/s | full scan() %.1f Mrays/s | mj_ray %.2f | "
                "disagreements %zu | max |dt| %.2e m\n",
                lidar_model_name(model).c_str(), r.n_rays, r.embree16_mrays_s, r.full_scan_mrays_s, r.mjray_mrays_s,
                r.n_hit_miss_disagreements, r.max_abs_distance_diff_m);
    EXPECT_LE(r.n_hit_miss_disagreements, 2u);
    EXPECT_LT(r.max_abs_distance_diff_m, 2e-3);
  }
}

}  // namespace
}  // namespace winta::sim

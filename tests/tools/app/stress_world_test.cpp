// Hostile worlds of scenarios/stress (issue 9) seen from inside a run: the featureless tunnel
// really degenerates the LIO (its degeneracy flag fires for most scans inside, and for nearly
// all scans out of LiDAR reach of both portals), and the slope lifts the truth by the hill's
// height while the LIO keeps running.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "app/run_pipeline.h"
#include "app/scenario.h"
#include "app/world_assets.h"

namespace winta::app {
namespace {

std::string stress(const char* name) { return std::string(WINTA_SOURCE_DIR) + "/scenarios/stress/" + name; }

RunOptions lio_only() {
  RunOptions o;
  o.run_estimators = false;  // drive, sensors, LiDAR + LIO; no filters or metrics
  return o;
}

TEST(StressWorlds, TunnelDegeneratesTheLioForMostOfIt) {
  const Scenario s = load_scenario(stress("tunnel_degenerate.json"));
  const auto world = build_world_assets(s);
  const RunResult r = execute_run(s, *world, s.seed, lio_only());
  ASSERT_FALSE(r.failed) << r.failure_reason;
  ASSERT_FALSE(r.sim.streams.lio.empty());
  const sim::StraightRoad& road = world->model->layout().road;
  const double reach = s.lidar.effective_max_range_m();
  int inside = 0, inside_degenerate = 0, deep = 0, deep_degenerate = 0, outside = 0, outside_degenerate = 0;
  for (const OdometrySample& o : r.sim.streams.lio) {
    const double east = r.sim.drive.truth.interpolate(o.t_s).p_n_m.y();
    const bool degenerate = o.degenerate;
    if (east > road.roof_x0_m && east < road.roof_x1_m) {
      ++inside;
      inside_degenerate += degenerate;
      if (east > road.roof_x0_m + reach && east < road.roof_x1_m - reach) {
        ++deep;
        deep_degenerate += degenerate;
      }
    } else if (east < road.roof_x0_m - 10.0 || east > road.roof_x1_m + 10.0) {
      ++outside;
      outside_degenerate += degenerate;
    }
  }
  std::printf("tunnel %.0f m, LiDAR reach %.0f m: degenerate %d/%d scans inside, %d/%d deeper than the reach, "
              "%d/%d outside\n",
              road.roof_x1_m - road.roof_x0_m, reach, inside_degenerate, inside, deep_degenerate, deep,
              outside_degenerate, outside);
  ASSERT_GT(inside, 100);
  ASSERT_GT(deep, 50);
  EXPECT_GT(inside_degenerate, inside / 2);
  EXPECT_GE(deep_degenerate, 0.9 * deep);
  ASSERT_GT(outside, 20);
  EXPECT_LT(outside_degenerate, outside / 4);  // the street outside has structure
}

TEST(StressWorlds, SlopeLiftsTheTruthByTheHillHeight) {
  const Scenario s = load_scenario(stress("slope.json"));
  ASSERT_EQ(s.world.type, "hill");
  const auto world = build_world_assets(s);
  const RunResult r = execute_run(s, *world, s.seed, lio_only());
  ASSERT_FALSE(r.failed) << r.failure_reason;
  const double z0 = -r.sim.drive.truth.samples.front().p_n_m.z();
  double top = -1e9;
  for (const TruthSample& t : r.sim.drive.truth.samples) top = std::max(top, -t.p_n_m.z() - z0);
  EXPECT_NEAR(top, s.world.hill_height_m, 0.05);
  EXPECT_NEAR(-r.sim.drive.truth.samples.back().p_n_m.z() - z0, 0.0, 0.05) << "the route ends past the hill";
  ASSERT_GT(r.sim.streams.lio.size(), 100u);
  for (const OdometrySample& o : r.sim.streams.lio) ASSERT_TRUE(o.p_l_m.allFinite() && o.q_l_b.coeffs().allFinite());
}

}  // namespace
}  // namespace winta::app

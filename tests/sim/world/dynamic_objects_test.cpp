// Moving objects: positions on their paths in closed form (ping-pong, loop, parked), sweep bounds
// that hold every pose, option checks, and the generated crowd (reproducible, in its lanes).
#include "sim/world/dynamic_objects.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/random.h"
#include "sim/world/dynamic_crowd.h"
#include "sim/world/world_layout.h"

namespace winta::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

DynamicObjectOptions path(std::vector<Eigen::Vector2d> wps, double speed, double offset, const std::string& mode) {
  DynamicObjectOptions o;
  o.waypoints = std::move(wps);
  o.speed_mps = speed;
  o.start_offset_m = offset;
  o.mode = mode;
  return o;
}

void expect_at(const DynamicObject& obj, double t, double x, double y, double yaw_deg, double vx, double vy) {
  SCOPED_TRACE("t = " + std::to_string(t));
  const DynamicObjectPose p = obj.pose_at(t);
  EXPECT_NEAR(p.p_w_m.x(), x, 1e-12);
  EXPECT_NEAR(p.p_w_m.y(), y, 1e-12);
  EXPECT_NEAR(std::remainder(p.yaw_rad - yaw_deg * kPi / 180.0, 2 * kPi), 0.0, 1e-12);
  EXPECT_NEAR(p.v_w_mps.x(), vx, 1e-12);
  EXPECT_NEAR(p.v_w_mps.y(), vy, 1e-12);
}

TEST(DynamicObject, PingPongGoesThereAndBack) {
  // L = 10 + 5 = 15 m at 2 m/s from 1 m along: a cycle of 15 s
  const DynamicObject car(path({{0, 0}, {10, 0}, {10, 5}}, 2.0, 1.0, "ping_pong"));
  EXPECT_DOUBLE_EQ(car.path_length_m(), 15.0);
  expect_at(car, 0.0, 1, 0, 0, 2, 0);
  expect_at(car, 5.0, 10, 1, 90, 0, 2);    // 11 m along: 1 m up the second leg
  expect_at(car, 8.0, 10, 3, -90, 0, -2);  // 17 m: turned at the end 2 m ago, coming back
  expect_at(car, 11.0, 7, 0, 180, -2, 0);  // 23 m: back on the first leg
  expect_at(car, 15.0, 1, 0, 0, 2, 0);     // 31 m = one cycle (30 m) + 1
  EXPECT_NEAR(car.pose_at(0.0).p_w_m.z(), 0.75, 1e-12);  // bottom on the ground, car 1.5 m high
}

TEST(DynamicObject, LoopCloses) {
  const DynamicObject car(path({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, 1.0, 0.0, "loop"));
  EXPECT_DOUBLE_EQ(car.path_length_m(), 16.0);
  expect_at(car, 13.0, 0, 3, -90, 0, -1);  // on the closing leg back to the start
  expect_at(car, 17.0, 1, 0, 0, 1, 0);
  expect_at(car, 16.0 * 1000 + 6.5, 4, 2.5, 90, 0, 1);
}

TEST(DynamicObject, ParkedAndYawOffset) {
  DynamicObjectOptions o = path({{3, 4}}, 0.0, 0.0, "ping_pong");
  o.yaw_deg = 30.0;
  o.z_m = 2.0;
  const DynamicObject parked(o);
  for (double t : {0.0, 7.3, 1e4}) expect_at(parked, t, 3, 4, 30, 0, 0);
  EXPECT_NEAR(parked.pose_at(1.0).p_w_m.z(), 2.75, 1e-12);
  // travel offset: the body turned 90 deg from its direction of travel (east)
  DynamicObjectOptions sideways = path({{0, 0}, {10, 0}}, 1.0, 0.0, "ping_pong");
  sideways.yaw_deg = 90.0;
  expect_at(DynamicObject(sideways), 2.0, 2, 0, 90, 1, 0);
}

TEST(DynamicObject, SweepBoundsHoldEveryPose) {
  // a truck round a rotated, irregular loop and a pedestrian back and forth, over many windows
  DynamicObjectOptions truck = path({{0, 0}, {20, 5}, {18, 30}, {-4, 12}}, 9.0, 3.0, "loop");
  truck.size_m = {10, 2.5, 3.5};
  DynamicObjectOptions person = path({{5, 5}, {5, 9}, {7, 9}}, 1.4, 0.0, "ping_pong");
  person.kind = "cylinder";
  person.size_m = {0.5, 0.5, 1.75};
  Rng rng(5);
  for (const auto& opt : {truck, person}) {
    const DynamicObject obj(opt);
    const Eigen::Vector3d h = obj.half_size_m();
    for (int trial = 0; trial < 300; ++trial) {
      const double t0 = rng.uniform(0.0, 60.0), t1 = t0 + rng.uniform(0.0, trial % 10 == 0 ? 20.0 : 0.5);
      Eigen::Vector3d lo, hi;
      obj.bounds(t0, t1, lo, hi);
      for (int k = 0; k <= 50; ++k) {
        const DynamicObjectPose p = obj.pose_at(t0 + (t1 - t0) * k / 50.0);
        const double c = std::cos(p.yaw_rad), s = std::sin(p.yaw_rad);
        for (double sx : {-1.0, 1.0})
          for (double sy : {-1.0, 1.0})
            for (double sz : {-1.0, 1.0}) {
              // box corners; the cylinder's extreme points along x and y
              const Eigen::Vector3d corner =
                  obj.shape() == DynamicObject::Shape::Box
                      ? p.p_w_m + Eigen::Vector3d(c * sx * h.x() - s * sy * h.y(), s * sx * h.x() + c * sy * h.y(), sz * h.z())
                      : p.p_w_m + Eigen::Vector3d(sx * h.x(), sy * h.y(), sz * h.z());
              ASSERT_TRUE((corner.array() >= lo.array()).all() && (corner.array() <= hi.array()).all())
                  << "t0 " << t0 << " t1 " << t1 << " k " << k;
            }
      }
    }
  }
  // on a straight leg the bounds are the box's at the two ends (plus the 1 mm margin)
  const DynamicObject car(path({{0, 0}, {100, 0}}, 10.0, 10.0, "ping_pong"));
  Eigen::Vector3d lo, hi;
  car.bounds(0.0, 0.1, lo, hi);
  EXPECT_NEAR(lo.x(), 10.0 - 2.25, 2e-3);
  EXPECT_NEAR(hi.x(), 11.0 + 2.25, 2e-3);
  EXPECT_NEAR(hi.y(), 0.9, 2e-3);
}

TEST(DynamicObject, MovesLinearlyOnlyBetweenCorners) {
  // L = 10 + 5 m at 2 m/s from 1 m along: the corner at t = 4.5 s, the ping-pong turn at 7 s
  const DynamicObject car(path({{0, 0}, {10, 0}, {10, 5}}, 2.0, 1.0, "ping_pong"));
  EXPECT_TRUE(car.moves_linearly(0.0, 0.1));
  EXPECT_TRUE(car.moves_linearly(4.4, 4.49));
  EXPECT_FALSE(car.moves_linearly(4.4, 4.6));  // round the corner
  EXPECT_FALSE(car.moves_linearly(4.6, 4.4));  // either order
  EXPECT_TRUE(car.moves_linearly(4.6, 6.9));
  EXPECT_FALSE(car.moves_linearly(6.9, 7.1));  // the turn at the far end
  EXPECT_TRUE(car.moves_linearly(7.1, 9.4));   // back along the last leg
  // a loop's closing corner (the first waypoint) counts too: L = 40 m at 4 m/s, a lap every 10 s
  const DynamicObject lap(path({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 4.0, 0.0, "loop"));
  EXPECT_FALSE(lap.moves_linearly(9.9, 10.1));
  EXPECT_TRUE(lap.moves_linearly(10.1, 12.4));
  // linear: the pose anywhere in the interval is the pose at one time moved by v dt, same yaw
  const DynamicObjectPose a = car.pose_at(5.0), b = car.pose_at(6.5);
  EXPECT_NEAR((b.p_w_m.head<2>() - (a.p_w_m.head<2>() + 1.5 * a.v_w_mps)).norm(), 0.0, 1e-12);
  EXPECT_EQ(a.yaw_rad, b.yaw_rad);
  // parked: always
  EXPECT_TRUE(DynamicObject(path({{3, 4}}, 0.0, 0.0, "ping_pong")).moves_linearly(0.0, 100.0));
}

TEST(DynamicObject, OptionsNameWhatIsWrong) {
  auto first = [](const DynamicObjectOptions& o) {
    const auto bad = o.validate("obj");
    return bad.empty() ? std::string() : bad.front();
  };
  DynamicObjectOptions o = path({{0, 0}, {5, 0}}, 3.0, 0.0, "ping_pong");
  EXPECT_EQ(first(o), "");
  o.kind = "sphere";
  EXPECT_NE(first(o).find("obj.kind"), std::string::npos);
  o = path({}, 0.0, 0.0, "ping_pong");
  EXPECT_NE(first(o).find("obj.waypoints"), std::string::npos);
  o = path({{1, 1}, {1, 1}}, 2.0, 0.0, "loop");
  EXPECT_NE(first(o).find("obj.speed_mps"), std::string::npos);
  o = path({{1, 1}, {2, 1}}, 2.0, 0.0, "bounce");
  EXPECT_NE(first(o).find("obj.mode"), std::string::npos);
  EXPECT_THROW(DynamicObject{o}, std::invalid_argument);
}

TEST(DynamicCrowd, ReproducibleInItsLanesAndPrefixStable) {
  WorldOptions w;
  w.type = "street_canyon";
  w.street_width_m = 20.0;
  w.setback_m = 2.0;
  const WorldLayout layout = build_layout(w);
  DynamicCrowdOptions c;
  c.count = 40;
  const auto a = generate_crowd(layout, c, 77), b = generate_crowd(layout, c, 77), other = generate_crowd(layout, c, 78);
  ASSERT_EQ(a.size(), 40u);
  int pedestrians = 0, trucks = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].waypoints, b[i].waypoints);
    EXPECT_EQ(a[i].start_offset_m, b[i].start_offset_m);
    EXPECT_TRUE(a[i].validate("crowd").empty());
    if (a[i].kind == "cylinder") {
      ++pedestrians;
      EXPECT_GE(a[i].speed_mps, c.pedestrian_speed_min_mps);
      EXPECT_LE(a[i].speed_mps, c.pedestrian_speed_max_mps);
      // on a pavement: 0.65 of the setback beyond the kerb (10 m)
      EXPECT_NEAR(std::abs(a[i].waypoints[0].y()), 10.0 + 1.3, 1e-9);
    } else {
      trucks += a[i].label == "truck";
      EXPECT_GE(a[i].speed_mps, c.vehicle_speed_min_mps);
      EXPECT_LE(a[i].speed_mps, c.vehicle_speed_max_mps);
      // down one lane (a quarter of the width right of the centreline), back up the other
      ASSERT_EQ(a[i].waypoints.size(), 4u);
      EXPECT_NEAR(a[i].waypoints[0].y(), -5.0, 1e-9);
      EXPECT_NEAR(a[i].waypoints[2].y(), 5.0, 1e-9);
      EXPECT_EQ(a[i].mode, "loop");
    }
  }
  EXPECT_GT(pedestrians, 4);
  EXPECT_LT(pedestrians, 24);
  EXPECT_NE(a[0].start_offset_m, other[0].start_offset_m);
  // object i does not depend on how many follow it
  c.count = 7;
  const auto few = generate_crowd(layout, c, 77);
  for (std::size_t i = 0; i < few.size(); ++i) EXPECT_EQ(few[i].start_offset_m, a[i].start_offset_m);
  c.count = 0;
  EXPECT_TRUE(generate_crowd(layout, c, 77).empty());
}

TEST(DynamicCrowd, GridAndOpenWorldsStayInside) {
  for (const char* type : {"city", "open_field"}) {
    WorldOptions w;
    w.type = type;
    const WorldLayout layout = build_layout(w);
    DynamicCrowdOptions c;
    c.count = 30;
    for (const auto& o : generate_crowd(layout, c, 3)) {
      for (const auto& p : o.waypoints) {
        EXPECT_GE(p.x(), layout.min_x_m - 0.65 * w.setback_m - 1e-9) << type;
        EXPECT_LE(p.x(), layout.max_x_m + 0.65 * w.setback_m + 1e-9) << type;
        EXPECT_GE(p.y(), layout.min_y_m - 0.65 * w.setback_m - 1e-9) << type;
        EXPECT_LE(p.y(), layout.max_y_m + 0.65 * w.setback_m + 1e-9) << type;
      }
    }
  }
}

TEST(DynamicObject, TruthCsvHasARowPerObjectAndTime) {
  const auto objs = make_dynamic_objects({path({{0, 0}, {10, 0}}, 1.0, 0.0, "ping_pong"), path({{3, 3}}, 0.0, 0.0, "loop")});
  const std::string csv = dynamic_objects_csv(objs, 0.0, 2.0, 10.0);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 21 * 2);
  EXPECT_NE(csv.find("\n1.0000,0,box,,1.0000,0.0000,0.7500,"), std::string::npos);
}

}  // namespace
}  // namespace winta::sim

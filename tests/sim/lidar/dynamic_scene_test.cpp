// Moving objects in the LiDAR scene: closed-form box and cylinder hits, a moving box seen at each
// ray's own time, a parked object equal to the same static geometry, no change where none is hit.
#include "sim/lidar/dynamic_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "io/pcd.h"
#include "lidar_test_world.h"
#include "sim/lidar/lidar_simulator.h"

namespace winta::sim {
namespace {

using test::linear_truth;
using test::load_mjcf;
using test::upright_mounting;
using test::wrap_world;

constexpr double kPi = 3.14159265358979323846;

LidarOptions flat_fan(double step_deg) {
  LidarOptions o;
  o.model = LidarModel::Custom;
  o.custom_elevations_deg = {0.0};
  o.custom_azimuth_step_deg = step_deg;
  o.range_sigma_m = 0.0;
  o.grazing_cutoff_deg = 90.0;
  return o;
}

DynamicObjectOptions box(std::vector<Eigen::Vector2d> waypoints, double speed, Eigen::Vector3d size) {
  DynamicObjectOptions o;
  o.waypoints = std::move(waypoints);
  o.speed_mps = speed;
  o.size_m = size;
  return o;
}

TEST(DynamicObjectHit, BoxFacesInClosedForm) {
  // car 4 x 2 x 1.5 centred 10 m east (bottom on the ground), heading north: its long side along y
  DynamicObjectOptions o = box({{10, -5}, {10, 5}}, 0.0, {4, 2, 1.5});
  o.start_offset_m = 5.0;
  const DynamicObject car(o);
  ObjectHit h;
  ASSERT_TRUE(intersect_dynamic_object(car, 0.0, {0, 0, 0.5}, {1, 0, 0}, 0.0, 1e9, h));
  EXPECT_NEAR(h.t_m, 9.0, 1e-12);  // the west face at x = 10 - 1 (width 2 across the heading)
  EXPECT_NEAR(h.n_w.x(), -1.0, 1e-12);
  ASSERT_TRUE(intersect_dynamic_object(car, 0.0, {10, -20, 0.5}, {0, 1, 0}, 0.0, 1e9, h));
  EXPECT_NEAR(h.t_m, 18.0, 1e-12);  // the rear face at y = -2
  EXPECT_NEAR(h.n_w.y(), -1.0, 1e-12);
  ASSERT_TRUE(intersect_dynamic_object(car, 0.0, {10, 0, 10}, {0, 0, -1}, 0.0, 1e9, h));
  EXPECT_NEAR(h.t_m, 8.5, 1e-12);  // the roof
  EXPECT_NEAR(h.n_w.z(), 1.0, 1e-12);
  // from inside: the face it leaves through; tfar before the face: no hit; over the roof: none
  ASSERT_TRUE(intersect_dynamic_object(car, 0.0, {10, 0, 0.5}, {1, 0, 0}, 0.0, 1e9, h));
  EXPECT_NEAR(h.t_m, 1.0, 1e-12);
  EXPECT_NEAR(h.n_w.x(), 1.0, 1e-12);
  EXPECT_FALSE(intersect_dynamic_object(car, 0.0, {0, 0, 0.5}, {1, 0, 0}, 0.0, 8.9, h));
  EXPECT_FALSE(intersect_dynamic_object(car, 0.0, {0, 0, 1.6}, {1, 0, 0}, 0.0, 1e9, h));
  // yawed 45 deg (path to the north-east): a ray along the normal of its right-hand side face
  DynamicObjectOptions d = box({{0, 0}, {10, 10}}, 0.0, {4, 2, 1.5});
  d.start_offset_m = std::hypot(5.0, 5.0);  // centre at (5, 5)
  const DynamicObject diag(d);
  const Eigen::Vector3d n_face(std::sqrt(0.5), -std::sqrt(0.5), 0.0);  // the right-hand side face
  ASSERT_TRUE(intersect_dynamic_object(diag, 0.0, Eigen::Vector3d(5, 5, 0.5) + 7.0 * n_face, -n_face, 0.0, 1e9, h));
  EXPECT_NEAR(h.t_m, 6.0, 1e-12);
  EXPECT_NEAR((h.n_w - n_face).norm(), 0.0, 1e-12);
}

TEST(DynamicObjectHit, CylinderSideAndCap) {
  DynamicObjectOptions o;
  o.kind = "cylinder";
  o.size_m = {0.5, 0.0, 1.75};
  o.waypoints = {{3, 4}};
  const DynamicObject person(o);
  ObjectHit h;
  ASSERT_TRUE(intersect_dynamic_object(person, 7.0, {0, 0, 1}, Eigen::Vector3d(3, 4, 0) / 5.0, 0.0, 1e9, h));
  EXPECT_NEAR(h.t_m, 4.75, 1e-12);
  EXPECT_NEAR((h.n_w - Eigen::Vector3d(-0.6, -0.8, 0)).norm(), 0.0, 1e-12);
  // a ray 0.2 m off the axis: the chord's near end at 5 - sqrt(0.25^2 - 0.2^2) = 5 - 0.15
  ASSERT_TRUE(intersect_dynamic_object(person, 0.0, {-2, 4.2, 1}, {1, 0, 0}, 0.0, 1e9, h));
  EXPECT_NEAR(h.t_m, 4.85, 1e-12);
  ASSERT_TRUE(intersect_dynamic_object(person, 0.0, {3.1, 4, 5}, {0, 0, -1}, 0.0, 1e9, h));
  EXPECT_NEAR(h.t_m, 5.0 - 1.75, 1e-12);  // the top cap
  EXPECT_NEAR(h.n_w.z(), 1.0, 1e-12);
  EXPECT_FALSE(intersect_dynamic_object(person, 0.0, {-2, 4.3, 1}, {1, 0, 0}, 0.0, 1e9, h));
}

TEST(DynamicSweep, MovingBoxIsHitWhereItsPathPutsItAtEachRaysOwnTime) {
  // a box 2 m long (along its travel) coming straight at the sensor from the north at 10 m/s;
  // its front face is 3 m ahead at t = 0.5 s, when the sweep starts
  auto m = load_mjcf(wrap_world("<geom type='plane' size='0 0 1'/>"));
  const EmbreeScene scene(m.get(), -1);
  const double v = 10.0, t0 = 0.5;
  DynamicObjectOptions o = box({{0, 20}, {0, -20}}, v, {2, 4, 2});
  o.start_offset_m = 11.0;  // centre y = 20 - (11 + v t): 4 at t0
  const LidarSimulator sim(scene, flat_fan(0.2), upright_mounting(), {DynamicObject(o)});
  // the sensor stands at w = (0, 0, 1), facing north (its x = w y)
  const LidarScan s = sim.scan(linear_truth({0, 0, -1}, Eigen::Vector3d::Zero(), 0.0, 1.0), t0, 7, 0);
  const LidarPoint* first = nullptr;
  const LidarPoint* last = nullptr;
  int n_face = 0;
  for (const LidarPoint& p : s.points) {
    if (p.x_m <= 0.0 || std::abs(p.y_m) > 2.0 * p.x_m) continue;  // the face is within +-45 deg of north
    const double t = t0 + p.t_offset_s;
    const double face_y = 20.0 - (11.0 + v * t) - 1.0;
    EXPECT_NEAR(p.x_m, face_y, 1e-6) << "t_offset " << p.t_offset_s;
    if (!first || p.t_offset_s < first->t_offset_s) first = &p;
    if (!last || p.t_offset_s > last->t_offset_s) last = &p;
    ++n_face;
  }
  ASSERT_GT(n_face, 200);
  // two rays of one sweep see it at places v * dt apart
  const double dt = static_cast<double>(last->t_offset_s) - first->t_offset_s;
  ASSERT_GT(dt, 0.02);
  EXPECT_NEAR(first->x_m - last->x_m, v * dt, 1e-6);
}

TEST(DynamicSweep, NearestIsTheGapBetweenBoxes) {
  // the lower bound the packet cull relies on: box to the objects' sweep bounds, 0 when they overlap
  auto m = load_mjcf(wrap_world("<geom type='plane' size='0 0 1'/>"));
  const EmbreeScene scene(m.get(), -1);
  const std::vector<DynamicObject> objects = {DynamicObject(box({{20, 0}}, 0.0, {4, 2, 2})),   // x 18..22, y -1..1
                                              DynamicObject(box({{0, -30}}, 0.0, {2, 2, 2}))};  // y -31..-29
  const DynamicSweepScene sweep(scene.device(), objects, 0.0, 0.1);
  const double pad = 1e-3 + 1e-6 * 22.0;  // the bounds' margin: 1 mm + 1e-6 of the largest |coordinate| (x 22)
  EXPECT_NEAR(sweep.nearest_m({-1, -1, 0}, {1, 1, 1}), 17.0 - pad, 1e-5);
  EXPECT_NEAR(sweep.nearest_m({-1, -1, 5}, {1, 1, 6}), std::hypot(17.0, 3.0), 2e-3);  // over the roof height
  EXPECT_EQ(sweep.nearest_m({19, 0, 0}, {30, 1, 1}), 0.0);
  const std::vector<DynamicObject> none;
  EXPECT_EQ(DynamicSweepScene(scene.device(), none, 0.0, 0.1).nearest_m({0, 0, 0}, {1, 1, 1}),
            std::numeric_limits<double>::infinity());
}

TEST(DynamicSweep, ObjectTurningMidSweepIsHitAtItsPathPose) {
  // a box rounding a corner during the sweep (no single translation): each face point where the
  // closed-form pose at the ray's time puts the face
  auto m = load_mjcf(wrap_world("<geom type='plane' size='0 0 1'/>"));
  const EmbreeScene scene(m.get(), -1);
  DynamicObjectOptions o = box({{-10, 8}, {0, 8}, {0, 20}}, 10.0, {1, 1, 2});
  o.start_offset_m = 9.5;  // the corner at t = 0.05 s, mid-sweep (10 Hz)
  const DynamicObject obj(o);
  ASSERT_FALSE(obj.moves_linearly(0.0, 0.1));
  const LidarSimulator sim(scene, flat_fan(0.2), upright_mounting(), {obj});
  const LidarScan s = sim.scan(linear_truth({0, 0, -1}, Eigen::Vector3d::Zero(), 0.0, 1.0), 0.0, 7, 0);
  int n_obj = 0;
  for (const LidarPoint& p : s.points) {
    if (p.x_m < 5.0 || p.x_m > 12.0 || std::abs(p.y_m) > 12.0) continue;  // the ground plane is out of a flat fan
    const DynamicObjectPose pose = obj.pose_at(p.t_offset_s);
    // the sensor looks north (x = w y), y = w -x; the point lies on the object's surface
    const Eigen::Vector2d rel(-p.y_m - pose.p_w_m.x(), p.x_m - pose.p_w_m.y());
    EXPECT_NEAR(std::max(std::abs(rel.x()), std::abs(rel.y())), 0.5, 1e-4) << "t " << p.t_offset_s;
    ++n_obj;
  }
  EXPECT_GT(n_obj, 3);
}

TEST(DynamicSweep, ThreadCountDoesNotChangeAScanWithMovingObjects) {
  // 20 objects crossing a box city around a moving sensor: the same bytes on 1 and 2 threads, and
  // some of the points come from the objects (else the check would be empty)
  auto m = load_mjcf(test::box_city_xml(30));
  const EmbreeScene scene(m.get(), -1);
  std::vector<DynamicObjectOptions> crowd;
  for (int k = 0; k < 20; ++k) {
    const double y = -20.0 + 2.0 * k;
    crowd.push_back(box({{-25, y}, {25, y}}, 2.0 + 0.4 * k, k % 3 ? Eigen::Vector3d(4.5, 1.8, 1.5)
                                                                    : Eigen::Vector3d(0.5, 0.5, 1.75)));
    crowd.back().start_offset_m = 2.5 * k;
  }
  LidarOptions o;
  o.model = LidarModel::Mid360;
  o.dropout_probability = 0.05;
  o.beam_divergence_rad = 0.003;
  const auto truth = linear_truth({0, 0, -1.8}, {3, 1, 0}, 0.3);
  const std::string one = io::format_pcd(LidarSimulator(scene, o, upright_mounting(), make_dynamic_objects(crowd))
                                             .scan(truth, 0.1, 42, 1));
  o.num_threads = 2;
  const std::string two = io::format_pcd(LidarSimulator(scene, o, upright_mounting(), make_dynamic_objects(crowd))
                                             .scan(truth, 0.1, 42, 1));
  EXPECT_EQ(one, two);
  o.num_threads = 1;
  EXPECT_NE(one, io::format_pcd(LidarSimulator(scene, o, upright_mounting()).scan(truth, 0.1, 42, 1)));
}

TEST(DynamicSweep, ParkedObjectEqualsTheSameStaticGeometry) {
  // the same car once as a static MJCF box, once as a parked dynamic object; the sensor drives
  // past with range noise on, so every draw is the same in both. (A cylinder would differ by the
  // static tessellation's error, up to 1.1e-3 r: the dynamic one is exact.)
  const double yaw_deg = 30.0;
  std::ostringstream xml;
  xml << "<geom type='plane' size='0 0 1'/><geom type='box' size='2.25 0.9 0.75' pos='12 5 0.75' euler='0 0 " << yaw_deg
      << "'/>";
  auto m_static = load_mjcf(wrap_world(xml.str()));
  auto m_plane = load_mjcf(wrap_world("<geom type='plane' size='0 0 1'/>"));
  const EmbreeScene with_geoms(m_static.get(), -1), plane(m_plane.get(), -1);
  DynamicObjectOptions car = box({{12, 5}}, 0.0, {4.5, 1.8, 1.5});
  car.yaw_deg = yaw_deg;
  LidarOptions lo;
  lo.model = LidarModel::Vlp16;
  const auto truth = linear_truth({0, 0, -1.8}, {3, 1, 0}, 0.3);
  const LidarScan a = LidarSimulator(with_geoms, lo, upright_mounting()).scan(truth, 0.2, 3, 5);
  const LidarScan b =
      LidarSimulator(plane, lo, upright_mounting(), make_dynamic_objects({car})).scan(truth, 0.2, 3, 5);
  ASSERT_EQ(a.points.size(), b.points.size());
  int n_box = 0;
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    const LidarPoint &p = a.points[i], &q = b.points[i];
    ASSERT_EQ(p.t_offset_s, q.t_offset_s);
    ASSERT_EQ(p.ring, q.ring);
    EXPECT_NEAR(p.range_m, q.range_m, 2e-5 * p.range_m) << i;
    EXPECT_NEAR(p.intensity, q.intensity, 1e-4) << i;
    n_box += p.z_m > -1.7;  // above the ground
  }
  EXPECT_GT(n_box, 100);
}

}  // namespace
}  // namespace winta::sim

// World layouts, vehicle MJCF and the compiled SimModel.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <cstdint>
#include <fstream>
#include <string>

#include "core/rotation.h"
#include "sim/world/sim_model.h"

namespace winta::sim {
namespace {

const char* kWorldTypes[] = {"city", "street_canyon", "campus", "tunnel", "hill", "open_field", "empty"};

TEST(SimModel, CompilesEveryWorldWithBothVehicles) {
  for (const char* wt : kWorldTypes) {
    for (const char* vt : {"suv", "robot"}) {
      WorldOptions w;
      w.type = wt;
      const SimModel sm(w, default_vehicle_options(vt));
      const mjModel* m = sm.model();
      ASSERT_NE(m, nullptr);
      EXPECT_LE(m->ngeom, 300 + 10) << wt;
      EXPECT_GE(sm.vehicle_root_body(), 1);
      // every vehicle geom is in the vehicle subtree and no vehicle geom pair can collide
      int vehicle_geoms = 0;
      for (int g = 0; g < m->ngeom; ++g) {
        if (m->body_rootid[m->geom_bodyid[g]] != sm.vehicle_root_body()) continue;
        ++vehicle_geoms;
        EXPECT_EQ(m->geom_conaffinity[g], 0);
        EXPECT_EQ(m->geom_contype[g], 1);
      }
      EXPECT_EQ(vehicle_geoms, 5);
      EXPECT_NE(sm.mjcf().find("<freejoint"), std::string::npos);
      EXPECT_EQ(m->opt.integrator, mjINT_EULER);
      // procedural worlds have features, open fields have none
      const int world_geoms = m->ngeom - vehicle_geoms;
      if (std::string(wt) == "open_field" || std::string(wt) == "empty") {
        EXPECT_EQ(world_geoms, 1);
      } else {
        EXPECT_GE(world_geoms, 10) << wt;
      }
    }
  }
}

TEST(SimModel, WorldCollisionOptionKeepsTheGroundUnderTheWheels) {
  for (bool collide : {false, true}) {
    PhysicsOptions p;
    p.collide_with_world_geometry = collide;
    const SimModel sm(WorldOptions{}, VehicleOptions{}, p);
    const mjModel* m = sm.model();
    const int ground = mj_name2id(m, mjOBJ_GEOM, "ground");
    ASSERT_GE(ground, 0);
    EXPECT_EQ(m->geom_conaffinity[ground], 1);
    // the ground's pose is world coordinates either way
    EXPECT_EQ(m->geom_pos[3 * ground + 2], 0.0);
    EXPECT_EQ(m->body_pos[3 * m->geom_bodyid[ground] + 2], 0.0);
    int buildings = 0;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != 0) continue;
      ++buildings;
      EXPECT_EQ(m->geom_conaffinity[g], collide ? 1 : 0);
    }
    EXPECT_GT(buildings, 10);
  }
}

// Rays as the GNSS sky check and the LiDAR see them: the tunnel roofs the road, the canyon walls it.
TEST(SimModel, TunnelRoofsTheRoadAndCanyonWallsIt) {
  WorldOptions w;
  w.type = "tunnel";
  const SimModel tunnel(w, VehicleOptions{});
  const mjModel* m = tunnel.model();
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  const mjtNum up[3] = {0, 0, 1}, left[3] = {0, 1, 0};
  int geom = -1;
  for (double x : {-0.45 * w.tunnel_length_m, 0.0, 0.45 * w.tunnel_length_m}) {
    const mjtNum inside[3] = {x, 0.0, 2.0};
    EXPECT_NEAR(mj_ray(m, d, inside, up, nullptr, 1, tunnel.vehicle_root_body(), &geom), w.tunnel_height_m - 2.0, 1e-6);
    EXPECT_NEAR(mj_ray(m, d, inside, left, nullptr, 1, tunnel.vehicle_root_body(), &geom), 0.5 * w.tunnel_width_m, 1e-6);
  }
  const mjtNum outside[3] = {tunnel.layout().road.x0_m + 20.0, 0.0, 2.0};
  EXPECT_LT(mj_ray(m, d, outside, up, nullptr, 1, tunnel.vehicle_root_body(), &geom), 0.0);  // open sky
  mj_deleteData(d);

  w.type = "street_canyon";
  const SimModel canyon(w, VehicleOptions{});
  m = canyon.model();
  d = mj_makeData(m);
  mj_forward(m, d);
  int walled = 0;
  for (double x = -100.0; x <= 100.0; x += 10.0) {
    const mjtNum p[3] = {x, 0.0, 2.0};
    const mjtNum r = mj_ray(m, d, p, left, nullptr, 1, canyon.vehicle_root_body(), &geom);
    if (r > 0.0 && r < 0.5 * w.street_width_m + w.setback_m + 2.0) ++walled;
  }
  EXPECT_GE(walled, 12);  // facades line the street with only short gaps
  mj_deleteData(d);
}

// The hill: rays straight down see the ramp surface at grade * distance from its foot, the flat
// top at hill_height_m and the ground beyond; the ramps collide with the wheels even with world
// collisions off, and are no route obstacles.
TEST(SimModel, HillRampsHaveTheGivenGradeAndAreDrivable) {
  WorldOptions w;
  w.type = "hill";
  w.street_length_m = 160.0;
  w.hill_height_m = 2.0;
  w.hill_grade = 0.1;
  w.hill_top_length_m = 10.0;
  const SimModel sm(w, default_vehicle_options("robot"));
  const mjModel* m = sm.model();
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  const double run = w.hill_height_m / w.hill_grade;  // 20 m
  const double foot = -(run + 0.5 * w.hill_top_length_m);
  const mjtNum down[3] = {0, 0, -1};
  auto surface_z = [&](double x) {
    const mjtNum from[3] = {x, 0.5, 10.0};
    int geom = -1;
    return 10.0 - mj_ray(m, d, from, down, nullptr, 1, sm.vehicle_root_body(), &geom);
  };
  EXPECT_NEAR(surface_z(foot - 5.0), 0.0, 1e-6);
  for (double f : {0.1, 0.25, 0.5, 0.9}) {
    EXPECT_NEAR(surface_z(foot + f * run), f * w.hill_height_m, 1e-4) << f;
    EXPECT_NEAR(surface_z(-foot - f * run), f * w.hill_height_m, 1e-4) << f;
  }
  EXPECT_NEAR(surface_z(0.0), w.hill_height_m, 1e-6);
  EXPECT_NEAR(surface_z(-foot + 5.0), 0.0, 1e-6);
  mj_deleteData(d);
  int drivable = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    if (name == nullptr || std::string(name).rfind("hill", 0) != 0) continue;
    ++drivable;
    EXPECT_EQ(m->geom_conaffinity[g], 1) << name;
    EXPECT_NE(m->geom_bodyid[g], 0) << name;
  }
  EXPECT_EQ(drivable, 3);
  for (const Obstacle2d& o : sm.obstacles()) EXPECT_NE(o.label.rfind("hill", 0), 0u) << o.label;
  RouteOptions street;
  street.type = "street";
  EXPECT_TRUE(sm.check_route(street).empty());
  w.hill_grade = 0.01;  // 2 * 200 m of ramps do not fit on a 160 m street
  EXPECT_FALSE(w.validate().empty());
}

TEST(SimModel, SuvMassAndKnucklesHaveMass) {
  const SimModel sm(WorldOptions{}, default_vehicle_options("suv"));
  const mjModel* m = sm.model();
  double mass = 0.0;
  for (int b = 0; b < m->nbody; ++b)
    if (m->body_rootid[b] == sm.vehicle_root_body()) mass += m->body_mass[b];
  EXPECT_NEAR(mass, 2000.0, 100.0);
  const int knuckle = mj_name2id(m, mjOBJ_BODY, "knuckle_fl");
  ASSERT_GE(knuckle, 0);
  EXPECT_GT(m->body_mass[knuckle], 1.0);
  EXPECT_GE(mj_name2id(m, mjOBJ_ACTUATOR, "act_steer_fr"), 0);
}

TEST(WorldLayout, SameSeedSameLayoutOtherSeedOtherLayout) {
  WorldOptions a;
  a.seed = 7;
  WorldOptions b = a;
  WorldOptions c = a;
  c.seed = 8;
  const WorldLayout la = build_layout(a), lb = build_layout(b), lc = build_layout(c);
  ASSERT_EQ(la.items.size(), lb.items.size());
  for (std::size_t i = 0; i < la.items.size(); ++i) {
    EXPECT_EQ(la.items[i].x_m, lb.items[i].x_m);
    EXPECT_EQ(la.items[i].size_z_m, lb.items[i].size_z_m);
  }
  bool differs = la.items.size() != lc.items.size();
  for (std::size_t i = 0; !differs && i < la.items.size(); ++i) differs = la.items[i].x_m != lc.items[i].x_m;
  EXPECT_TRUE(differs);
}

TEST(WorldLayout, BuildingsStayOffTheStreets) {
  for (const char* wt : {"city", "campus"}) {
    WorldOptions o;
    o.type = wt;
    const WorldLayout l = build_layout(o);
    const double hw = 0.5 * o.street_width_m;
    int buildings = 0;
    for (const GeometryItem& g : l.items) {
      if (g.label != "building") continue;
      ++buildings;
      for (double x : l.grid.x_m) EXPECT_GT(std::abs(g.x_m - x) - 0.5 * g.size_x_m, hw) << wt;
      for (double y : l.grid.y_m) EXPECT_GT(std::abs(g.y_m - y) - 0.5 * g.size_y_m, hw) << wt;
      EXPECT_GE(g.size_z_m, o.building_height_min_m);
      EXPECT_LE(g.size_z_m, o.building_height_max_m);
    }
    EXPECT_GT(buildings, 3) << wt;
  }
}

TEST(WorldOptions, ValidateNamesTheBadField) {
  WorldOptions o;
  o.type = "moon";
  o.block_size_m = -1;
  const auto e = o.validate();
  ASSERT_EQ(e.size(), 2u);
  EXPECT_NE(e[0].find("world.type"), std::string::npos);
  EXPECT_NE(e[1].find("world.block_size_m"), std::string::npos);
  EXPECT_THROW(build_layout(o), std::runtime_error);
  PhysicsOptions p;
  p.integrator = "RK4";
  EXPECT_EQ(p.validate().size(), 1u);
  EXPECT_THROW(SimModel(WorldOptions{}, VehicleOptions{}, p), std::runtime_error);
}

// A unit cube [0,1]^3 as binary STL and as OBJ.
void write_cube_files(const std::string& stl, const std::string& obj) {
  const float v[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                        {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  std::ofstream s(stl, std::ios::binary);
  char header[80] = {0};
  s.write(header, 80);
  const std::uint32_t n = 12;
  s.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : f) {
    const float normal[3] = {0, 0, 0};
    s.write(reinterpret_cast<const char*>(normal), 12);
    for (int k = 0; k < 3; ++k) s.write(reinterpret_cast<const char*>(v[t[k]]), 12);
    const std::uint16_t attr = 0;
    s.write(reinterpret_cast<const char*>(&attr), 2);
  }
  std::ofstream o(obj);
  for (const auto& p : v) o << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (const auto& t : f) o << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
}

TEST(SimModel, ExplicitBoxCylinderStlAndObjGeometry) {
  const std::string dir = std::string(WINTA_BINARY_DIR) + "/";
  write_cube_files(dir + "winta_test_cube.stl", dir + "winta_test_cube.obj");
  WorldOptions o;
  o.type = "empty";
  GeometryItem box;
  box.type = "box";
  box.x_m = 30;
  box.y_m = 40;
  box.z_m = 5;
  box.size_x_m = 4;
  box.size_y_m = 2;
  box.size_z_m = 10;
  box.yaw_deg = 90;
  GeometryItem cyl = box;
  cyl.type = "cylinder";
  cyl.x_m = -30;
  GeometryItem stl;
  stl.type = "mesh";
  stl.mesh_file = dir + "winta_test_cube.stl";
  stl.mesh_scale = 3.0;
  stl.x_m = 50;
  GeometryItem obj = stl;
  obj.mesh_file = dir + "winta_test_cube.obj";
  obj.x_m = -50;
  o.extra = {box, cyl, stl, obj};
  const SimModel sm(o, VehicleOptions{});
  const mjModel* m = sm.model();
  EXPECT_EQ(m->nmesh, 2);
  // the yawed box: its footprint is 2 m along east and 4 m along north
  ASSERT_GE(sm.obstacles().size(), 4u);
  const Obstacle2d& ob = sm.obstacles()[0];
  EXPECT_NEAR(distance_to_obstacle(ob, 30 + 1.5, 40), 0.5, 1e-6);
  EXPECT_NEAR(distance_to_obstacle(ob, 30, 40 + 2.5), 0.5, 1e-6);
  // the scaled STL cube spans [50, 53] x [0, 3] x [0, 3]: a ray from above hits its top at z = 3
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  const mjtNum pnt[3] = {51.5, 1.5, 20.0}, dir_down[3] = {0, 0, -1};
  int geom = -1;
  const mjtNum dist = mj_ray(m, d, pnt, dir_down, nullptr, 1, sm.vehicle_root_body(), &geom);
  EXPECT_NEAR(dist, 17.0, 1e-6);
  ASSERT_GE(geom, 0);
  EXPECT_EQ(m->geom_type[geom], mjGEOM_MESH);
  const mjtNum pnt2[3] = {-48.5, 1.5, 20.0};
  EXPECT_NEAR(mj_ray(m, d, pnt2, dir_down, nullptr, 1, sm.vehicle_root_body(), &geom), 17.0, 1e-6);
  mj_deleteData(d);
}

TEST(SimModel, MuJoCoErrorsBecomeExceptionsWithTheMessage) {
  WorldOptions o;
  o.type = "empty";
  GeometryItem mesh;
  mesh.type = "mesh";
  mesh.mesh_file = "/nonexistent/dir/missing_mesh.stl";
  o.extra = {mesh};
  try {
    const SimModel sm(o, VehicleOptions{});
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing_mesh.stl"), std::string::npos) << e.what();
  }
  EXPECT_THROW(compile_mjcf("<mujoco><worldbody><geom type='box'/></worldbody></mujoco>", {}), std::runtime_error);
}

TEST(Mounting, LeverArmsAndRotationsIntoTheImuFrame) {
  VehicleOptions v;
  v.p_v_imu_m = {1.0, 0.0, -0.5};
  v.rpy_v_imu_deg = {0.0, 0.0, 90.0};  // IMU x points to the vehicle's right
  v.p_v_antenna_m = {1.0, 2.0, -1.5};
  v.p_v_lidar_m = {3.0, 0.0, -1.5};
  v.rpy_v_lidar_deg = {0.0, 0.0, 0.0};
  const winta::Mounting m = mounting_from_vehicle(v);
  // antenna is 2 m to the vehicle's right = along IMU x; 1 m up = IMU -z
  EXPECT_TRUE(m.p_b_antenna_m.isApprox(Eigen::Vector3d(2.0, 0.0, -1.0), 1e-12)) << m.p_b_antenna_m.transpose();
  // LiDAR 2 m forward = IMU -y
  EXPECT_TRUE(m.p_b_lidar_m.isApprox(Eigen::Vector3d(0.0, -2.0, -1.0), 1e-12));
  // the LiDAR's x (forward) is IMU -y, its z (up) is IMU -z
  const Eigen::Matrix3d R = m.q_b_lidar.toRotationMatrix();
  EXPECT_TRUE((R * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d(0, -1, 0), 1e-12));
  EXPECT_TRUE((R * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d(0, 0, -1), 1e-12));
  // default mounting: LiDAR upright and forward: x -> b x, y (left) -> b -y, z (up) -> b -z
  const Eigen::Matrix3d R0 = mounting_from_vehicle(VehicleOptions{}).q_b_lidar.toRotationMatrix();
  EXPECT_TRUE(R0.isApprox(Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix(), 1e-12));
}

}  // namespace
}  // namespace winta::sim

#pragma once
// Options of the simulated world: a ground plane, a seeded procedural layout and explicit
// geometry. Coordinates are MuJoCo world w = ENU (x east, y north, z up) [m], origin at the
// scenario's geodetic origin (same horizontal origin as the navigation frame n = NED).
#include <cstdint>
#include <string>
#include <vector>

#include "sim/world/dynamic_objects.h"

namespace winta::sim {

// One explicit static geometry item of the world.
struct GeometryItem {
  std::string type = "box";       // "box" | "cylinder" | "mesh"
  double x_m = 0.0;               // centre east [m]; for "mesh" the mesh origin
  double y_m = 0.0;               // centre north [m]
  double z_m = 0.0;               // centre height [m] (box/cylinder centre, mesh origin)
  double size_x_m = 1.0;          // box: full length along its local x [m]; cylinder: diameter [m]
  double size_y_m = 1.0;          // box: full width along its local y [m]; unused for cylinder
  double size_z_m = 1.0;          // box/cylinder: full height [m]
  double yaw_deg = 0.0;           // rotation about up (ENU z), counter-clockwise from east [deg]
  double pitch_deg = 0.0;         // box only: then about the item's own y axis; > 0 raises its +x end [deg]
  bool drivable = false;          // the vehicle drives on it (ramps): always collides with the
                                  // vehicle, sits on the static "ground" body, route checks ignore it
  std::string mesh_file;          // "mesh": path to an STL or OBJ file (MuJoCo 2.2.2 loads both)
  double mesh_scale = 1.0;        // "mesh": uniform scale applied to the file's vertices
  std::string label;              // free text ("building", "tree", "pole", "tunnel", ...) for debugging
};

struct WorldOptions {
  std::string type = "city";      // "city" | "street_canyon" | "campus" | "tunnel" | "hill" | "open_field" | "empty"
  std::uint64_t seed = 1;         // layout seed (the World random stream derives from it)

  // Street grid (city, campus).
  int blocks_x = 3;               // number of blocks east-west (city default 3; campus uses it too)
  int blocks_y = 3;               // number of blocks north-south
  double block_size_m = 40.0;     // side of one square block between street edges [m] (campus: x1.5)
  double street_width_m = 12.0;   // kerb-to-kerb street width [m]
  double setback_m = 2.0;         // free margin between kerb and buildings [m]

  // Buildings.
  double building_height_min_m = 6.0;   // lowest building [m]
  double building_height_max_m = 30.0;  // tallest building [m]
  double building_fill = 0.8;           // probability that a lot carries a building [0..1] (campus: x0.5)

  // Vertical features along streets (LiDAR landmarks).
  double pole_spacing_m = 25.0;   // street-light poles every this many metres along kerbs, 0 = none [m]
  double tree_density = 0.004;    // trees per square metre of an empty lot (city, campus) [1/m^2]

  // Street canyon and tunnel: one long straight street along east.
  double street_length_m = 300.0;   // length of the canyon street / whole tunnel road [m]
  double canyon_height_min_m = 25.0;  // canyon building height range [m]
  double canyon_height_max_m = 60.0;
  double tunnel_length_m = 120.0;   // roofed section length [m]
  double tunnel_width_m = 10.0;     // inner width wall to wall [m]
  double tunnel_height_m = 6.0;     // inner clear height [m]

  // Hill: the straight street of street_length_m (buildings along it, like the canyon) over a
  // hill in its middle: up-ramp, flat top, down-ramp, all drivable boxes.
  double hill_height_m = 2.0;       // height of the flat top above the ground [m]
  double hill_grade = 0.08;         // rise over run of both ramps [-] (0.08 = 8 %)
  double hill_top_length_m = 15.0;  // length of the flat top along the road [m]

  // Open field: the drivable square half-size [m] (also used for "empty").
  double field_half_size_m = 150.0;

  std::vector<GeometryItem> extra;  // explicit static geometry added to the procedural layout

  // Moving objects seen by the LiDAR only (not in the physics; sim/world/dynamic_objects.h):
  // the explicit ones and a crowd generated per run. Both empty by default. They are not part of
  // the compiled world (SimModel ignores them).
  std::vector<DynamicObjectOptions> dynamic_objects;
  DynamicCrowdOptions dynamic_objects_random;

  // Names every invalid field ("world.block_size_m must be > 0"); empty when valid.
  std::vector<std::string> validate() const;
};

}  // namespace winta::sim

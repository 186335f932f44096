#include "sim/world/world_layout.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/random.h"
#include "core/rotation.h"

namespace winta::sim {
namespace {

GeometryItem box(double x, double y, double z_bottom, double sx, double sy, double sz, const char* label) {
  GeometryItem g;
  g.type = "box";
  g.x_m = x;
  g.y_m = y;
  g.z_m = z_bottom + 0.5 * sz;
  g.size_x_m = sx;
  g.size_y_m = sy;
  g.size_z_m = sz;
  g.label = label;
  return g;
}

GeometryItem cylinder(double x, double y, double z_bottom, double diameter, double height, const char* label) {
  GeometryItem g;
  g.type = "cylinder";
  g.x_m = x;
  g.y_m = y;
  g.z_m = z_bottom + 0.5 * height;
  g.size_x_m = diameter;
  g.size_y_m = diameter;
  g.size_z_m = height;
  g.label = label;
  return g;
}

// Bounded appends keep the geom count (and the MJCF compile time) bounded; the physics model
// leaves the decor out (SimModel::physics_model), so the cap does not slow the drive.
struct ItemSink {
  std::vector<GeometryItem>* items;
  bool add(const GeometryItem& g) {
    if (static_cast<int>(items->size()) >= kMaxProceduralGeoms) return false;
    items->push_back(g);
    return true;
  }
};

// A tree = trunk plus a crown held above vehicle height (the crown is an obstacle for LiDAR and
// sky view only; route checks ignore geometry whose bottom is above the vehicle).
void add_tree(ItemSink& sink, Rng& rng, double x, double y) {
  const double trunk_h = rng.uniform(2.8, 4.0);
  sink.add(cylinder(x, y, 0.0, rng.uniform(0.25, 0.5), trunk_h, "tree_trunk"));
  sink.add(cylinder(x, y, trunk_h, rng.uniform(2.5, 5.0), rng.uniform(2.5, 5.0), "tree_crown"));
}

// Poles along both kerbs of a street segment from (x0,y0) to (x1,y1) (axis-aligned).
void add_poles(ItemSink& sink, double x0, double y0, double x1, double y1, double half_width,
               double setback, double spacing) {
  if (spacing <= 0.0) return;
  const double len = std::hypot(x1 - x0, y1 - y0);
  const double ux = (x1 - x0) / len, uy = (y1 - y0) / len;
  const double off = half_width + std::min(0.6, 0.5 * setback);
  const int n = static_cast<int>(std::floor(len / spacing));
  for (int k = 0; k < n; ++k) {
    const double s = (k + 0.5) * len / n;
    for (double side : {-1.0, 1.0}) {
      sink.add(cylinder(x0 + ux * s - uy * off * side, y0 + uy * s + ux * off * side, 0.0, 0.25, 8.0, "pole"));
    }
  }
}

void build_grid(const WorldOptions& o, Rng& rng, bool campus, WorldLayout& out) {
  ItemSink sink{&out.items};
  const double block = campus ? 1.5 * o.block_size_m : o.block_size_m;
  const double pitch = block + o.street_width_m;
  const double hw = 0.5 * o.street_width_m;
  out.has_grid = true;
  out.grid.street_width_m = o.street_width_m;
  for (int i = 0; i <= o.blocks_x; ++i) out.grid.x_m.push_back((i - 0.5 * o.blocks_x) * pitch);
  for (int j = 0; j <= o.blocks_y; ++j) out.grid.y_m.push_back((j - 0.5 * o.blocks_y) * pitch);
  out.min_x_m = out.grid.x_m.front() - hw;
  out.max_x_m = out.grid.x_m.back() + hw;
  out.min_y_m = out.grid.y_m.front() - hw;
  out.max_y_m = out.grid.y_m.back() + hw;

  const double fill = campus ? 0.5 * o.building_fill : o.building_fill;
  for (int i = 0; i < o.blocks_x; ++i) {
    for (int j = 0; j < o.blocks_y; ++j) {
      // block interior inside the setback, split into n x n lots
      const double x0 = out.grid.x_m[i] + hw + o.setback_m, x1 = out.grid.x_m[i + 1] - hw - o.setback_m;
      const double y0 = out.grid.y_m[j] + hw + o.setback_m, y1 = out.grid.y_m[j + 1] - hw - o.setback_m;
      const int n = campus ? 2 : rng.uniform_int(1, 3);
      const double lx = (x1 - x0) / n, ly = (y1 - y0) / n;
      for (int a = 0; a < n; ++a) {
        for (int b = 0; b < n; ++b) {
          const double cx = x0 + (a + 0.5) * lx, cy = y0 + (b + 0.5) * ly;
          if (rng.bernoulli(fill)) {
            // random footprint inside the lot, pushed towards a random corner (varied facades)
            const double sx = lx * rng.uniform(0.55, 0.92), sy = ly * rng.uniform(0.55, 0.92);
            const double ox = rng.uniform(-0.5, 0.5) * (lx - sx), oy = rng.uniform(-0.5, 0.5) * (ly - sy);
            const double h = rng.uniform(o.building_height_min_m, o.building_height_max_m);
            sink.add(box(cx + ox, cy + oy, 0.0, sx, sy, h, "building"));
          } else if (campus || o.tree_density > 0.0) {
            // open lot (lawn / square) with scattered trees
            const int trees = static_cast<int>(std::round(o.tree_density * lx * ly));
            for (int t = 0; t < trees; ++t) {
              add_tree(sink, rng, cx + rng.uniform(-0.4, 0.4) * lx, cy + rng.uniform(-0.4, 0.4) * ly);
            }
          }
        }
      }
    }
  }
  // street furniture along every block side: poles (city) or trees (campus)
  for (int i = 0; i < o.blocks_x; ++i) {
    for (std::size_t j = 0; j < out.grid.y_m.size(); ++j) {
      const double y = out.grid.y_m[j];
      const double xa = out.grid.x_m[i] + hw + o.setback_m, xb = out.grid.x_m[i + 1] - hw - o.setback_m;
      add_poles(sink, xa, y, xb, y, hw, o.setback_m, campus ? 2.0 * o.pole_spacing_m : o.pole_spacing_m);
    }
  }
  for (std::size_t i = 0; i < out.grid.x_m.size(); ++i) {
    for (int j = 0; j < o.blocks_y; ++j) {
      const double x = out.grid.x_m[i];
      const double ya = out.grid.y_m[j] + hw + o.setback_m, yb = out.grid.y_m[j + 1] - hw - o.setback_m;
      add_poles(sink, x, ya, x, yb, hw, o.setback_m, campus ? 2.0 * o.pole_spacing_m : o.pole_spacing_m);
    }
  }
}

// Buildings along both sides of a straight road (x in [xa, xb]), skipping [skip0, skip1].
void add_road_buildings(ItemSink& sink, Rng& rng, double xa, double xb, double skip0, double skip1,
                        double road_half_width, double setback, double h_min, double h_max) {
  for (double side : {-1.0, 1.0}) {
    double x = xa;
    while (x < xb) {
      const double len = rng.uniform(10.0, 30.0);
      const double end = std::min(x + len, xb);
      if (end - x > 4.0 && (end < skip0 || x > skip1)) {
        const double depth = rng.uniform(12.0, 25.0);
        const double inset = setback + rng.uniform(0.0, 1.5);  // uneven facade line
        const double cy = side * (road_half_width + inset + 0.5 * depth);
        sink.add(box(0.5 * (x + end), cy, 0.0, end - x, depth, rng.uniform(h_min, h_max), "building"));
      }
      x = end + rng.uniform(0.0, 4.0);
    }
  }
}

void build_canyon(const WorldOptions& o, Rng& rng, WorldLayout& out) {
  ItemSink sink{&out.items};
  const double half = 0.5 * o.street_length_m, hw = 0.5 * o.street_width_m;
  out.has_road = true;
  out.road = {-half, half, 0.0, o.street_width_m, 0.0, 0.0};
  out.min_x_m = -half;
  out.max_x_m = half;
  out.min_y_m = -hw;
  out.max_y_m = hw;
  add_road_buildings(sink, rng, -half, half, 1e9, -1e9, hw, o.setback_m, o.canyon_height_min_m,
                     o.canyon_height_max_m);
  add_poles(sink, -half, 0.0, half, 0.0, hw, o.setback_m, o.pole_spacing_m);
}

void build_tunnel(const WorldOptions& o, Rng& rng, WorldLayout& out) {
  ItemSink sink{&out.items};
  const double half = 0.5 * o.street_length_m, hw = 0.5 * o.street_width_m;
  const double t0 = -0.5 * o.tunnel_length_m, t1 = 0.5 * o.tunnel_length_m;
  out.has_road = true;
  out.road = {-half, half, 0.0, o.street_width_m, t0, t1};
  out.min_x_m = -half;
  out.max_x_m = half;
  out.min_y_m = -hw;
  out.max_y_m = hw;
  // the roofed section: two long flat walls and a roof, deliberately featureless inside
  const double wall = 0.5, iw = 0.5 * o.tunnel_width_m;
  const double len = o.tunnel_length_m;
  sink.add(box(0.0, iw + 0.5 * wall, 0.0, len, wall, o.tunnel_height_m, "tunnel_wall"));
  sink.add(box(0.0, -iw - 0.5 * wall, 0.0, len, wall, o.tunnel_height_m, "tunnel_wall"));
  sink.add(box(0.0, 0.0, o.tunnel_height_m, len, o.tunnel_width_m + 2.0 * wall, 1.0, "tunnel_roof"));
  // an embankment over the roof so the portals look like an underpass
  sink.add(box(0.0, 0.0, o.tunnel_height_m + 1.0, len, o.tunnel_width_m + 40.0, 2.0, "tunnel_embankment"));
  // ordinary street life before and after the tunnel, so LiDAR works outside
  const double road_half = std::max(hw, iw);
  add_road_buildings(sink, rng, -half, t0 - 5.0, 1e9, -1e9, road_half, o.setback_m, o.building_height_min_m,
                     o.building_height_max_m);
  add_road_buildings(sink, rng, t1 + 5.0, half, 1e9, -1e9, road_half, o.setback_m, o.building_height_min_m,
                     o.building_height_max_m);
  add_poles(sink, -half, 0.0, t0 - 2.0, 0.0, road_half, o.setback_m, o.pole_spacing_m);
  add_poles(sink, t1 + 2.0, 0.0, half, 0.0, road_half, o.setback_m, o.pole_spacing_m);
}

// A drivable box whose top face runs from (x0, 0, z0) to (x1, 0, z1) across the road (y = 0),
// thickness_m deep below that face: a ramp when z0 != z1 (pitch = atan of the grade).
GeometryItem drivable_slab(double x0, double z0, double x1, double z1, double width_m, double thickness_m,
                           const char* label) {
  const double run = x1 - x0, rise = z1 - z0;
  const double pitch = std::atan2(rise, run);
  GeometryItem g;
  g.type = "box";
  g.size_x_m = std::hypot(run, rise);
  g.size_y_m = width_m;
  g.size_z_m = thickness_m;
  g.pitch_deg = pitch * kRadToDeg;
  // centre = top-face midpoint minus half the thickness along the tilted box z axis (-sin, 0, cos)
  g.x_m = 0.5 * (x0 + x1) + 0.5 * thickness_m * std::sin(pitch);
  g.y_m = 0.0;
  g.z_m = 0.5 * (z0 + z1) - 0.5 * thickness_m * std::cos(pitch);
  g.drivable = true;
  g.label = label;
  return g;
}

void build_hill(const WorldOptions& o, Rng& rng, WorldLayout& out) {
  ItemSink sink{&out.items};
  const double half = 0.5 * o.street_length_m, hw = 0.5 * o.street_width_m;
  out.has_road = true;
  out.road = {-half, half, 0.0, o.street_width_m, 0.0, 0.0};
  out.min_x_m = -half;
  out.max_x_m = half;
  out.min_y_m = -hw;
  out.max_y_m = hw;
  // up-ramp, flat top, down-ramp centred on x = 0; the slabs reach 1 m below the ramp surface
  // (the ramps' lower ends dip under the ground plane, so the wheels roll straight onto them)
  const double h = o.hill_height_m, run = h / o.hill_grade, top = o.hill_top_length_m;
  const double a = -(run + 0.5 * top), b = 0.5 * top;
  sink.add(drivable_slab(a, 0.0, a + run, h, o.street_width_m, 1.0, "hill_ramp_up"));
  if (top > 0.0) sink.add(drivable_slab(-0.5 * top, h, b, h, o.street_width_m, h, "hill_top"));
  sink.add(drivable_slab(b, h, b + run, 0.0, o.street_width_m, 1.0, "hill_ramp_down"));
  add_road_buildings(sink, rng, -half, half, 1e9, -1e9, hw, o.setback_m, o.building_height_min_m,
                     o.building_height_max_m);
  add_poles(sink, -half, 0.0, half, 0.0, hw, o.setback_m, o.pole_spacing_m);
}

}  // namespace

WorldLayout build_layout(const WorldOptions& options) {
  const std::vector<std::string> errors = options.validate();
  if (!errors.empty()) {
    std::string all = "invalid world options:";
    for (const std::string& e : errors) all += " " + e + ";";
    throw std::runtime_error(all);
  }
  WorldLayout out;
  out.type = options.type;
  out.setback_m = options.setback_m;
  Rng rng(options.seed, RandomStream::World);
  if (options.type == "city") {
    build_grid(options, rng, false, out);
  } else if (options.type == "campus") {
    build_grid(options, rng, true, out);
  } else if (options.type == "street_canyon") {
    build_canyon(options, rng, out);
  } else if (options.type == "tunnel") {
    build_tunnel(options, rng, out);
  } else if (options.type == "hill") {
    build_hill(options, rng, out);
  } else {  // open_field, empty: ground only
    out.min_x_m = out.min_y_m = -options.field_half_size_m;
    out.max_x_m = out.max_y_m = options.field_half_size_m;
  }
  for (const GeometryItem& g : options.extra) {
    out.items.push_back(g);
    if (out.items.back().label.empty()) out.items.back().label = "extra";
  }
  const double extent = std::max({std::abs(out.min_x_m), std::abs(out.max_x_m), std::abs(out.min_y_m),
                                  std::abs(out.max_y_m)});
  out.ground_half_size_m = extent + 100.0;
  return out;
}

}  // namespace winta::sim

#pragma once
// Procedural, seeded world layouts (ENU world frame w, metres). The layout keeps, next to the
// static geometry, the street structure it was built around, so generated routes follow the
// streets and never cross buildings.
#include <string>
#include <vector>

#include "sim/world/world_options.h"

namespace winta::sim {

// Street grid of "city" and "campus": centrelines of north-south streets at x = x_m[i] and of
// east-west streets at y = y_m[j]; blocks lie between neighbouring centrelines.
struct StreetGrid {
  std::vector<double> x_m;     // ascending
  std::vector<double> y_m;     // ascending
  double street_width_m = 0.0;
};

// One straight road along east at y = y_m from x0_m to x1_m ("street_canyon", "tunnel", "hill").
struct StraightRoad {
  double x0_m = 0.0, x1_m = 0.0, y_m = 0.0, width_m = 0.0;
  double roof_x0_m = 0.0, roof_x1_m = 0.0;  // "tunnel": roofed section (equal when none)
};

struct WorldLayout {
  std::string type;                    // WorldOptions::type
  std::vector<GeometryItem> items;     // every static geom except the ground plane
  double min_x_m = 0.0, max_x_m = 0.0; // drivable bounds (routes must stay inside) [m]
  double min_y_m = 0.0, max_y_m = 0.0;
  double ground_half_size_m = 0.0;     // half side of the square ground plane [m]
  double setback_m = 0.0;              // kerb-to-facade margin (the pavement) [m]
  bool has_grid = false;
  StreetGrid grid;
  bool has_road = false;
  StraightRoad road;
};

// Builds the layout for `options` (throws std::runtime_error on invalid options). Same options
// and seed -> identical layout. Procedural geometry is capped at kMaxProceduralGeoms items.
WorldLayout build_layout(const WorldOptions& options);

inline constexpr int kMaxProceduralGeoms = 5000;

}  // namespace winta::sim

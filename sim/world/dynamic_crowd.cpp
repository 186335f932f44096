#include "sim/world/dynamic_crowd.h"

#include <algorithm>
#include <cmath>

#include "core/random.h"

namespace winta::sim {
namespace {

// One straight street: centreline from a to b, kerb-to-kerb half width, pavement width.
struct Street {
  Eigen::Vector2d a, b;
  double half_width_m = 0.0;
  double pavement_m = 0.0;
};

std::vector<Street> streets_of(const WorldLayout& layout) {
  std::vector<Street> out;
  if (layout.has_grid) {
    const StreetGrid& g = layout.grid;
    const double hw = 0.5 * g.street_width_m;
    for (double x : g.x_m) out.push_back({{x, g.y_m.front()}, {x, g.y_m.back()}, hw, layout.setback_m});
    for (double y : g.y_m) out.push_back({{g.x_m.front(), y}, {g.x_m.back(), y}, hw, layout.setback_m});
  } else if (layout.has_road) {
    const StraightRoad& r = layout.road;
    out.push_back({{r.x0_m, r.y_m}, {r.x1_m, r.y_m}, 0.5 * r.width_m, layout.setback_m});
  }
  return out;
}

DynamicObjectOptions kind_of(double u_kind, const DynamicCrowdOptions& o) {
  DynamicObjectOptions obj;
  if (u_kind < o.pedestrian_fraction) {
    obj.kind = "cylinder";
    obj.size_m = {0.5, 0.5, 1.75};
    obj.label = "pedestrian";
  } else if (u_kind < o.pedestrian_fraction + (1.0 - o.pedestrian_fraction) * o.truck_fraction) {
    obj.size_m = {10.0, 2.5, 3.5};
    obj.label = "truck";
  } else {
    obj.label = "car";
  }
  return obj;
}

// Vehicles: a loop down the right-hand lane, across at the street end and back up the other
// lane (lanes a quarter of the street width off the centreline). Pedestrians: back and forth on
// one pavement, 0.65 of its width from the kerb (clear of the poles and the facades).
void place_on_street(const Street& st, bool pedestrian, double u_side, DynamicObjectOptions& obj) {
  const Eigen::Vector2d along = (st.b - st.a).normalized();
  const Eigen::Vector2d left(-along.y(), along.x());
  if (pedestrian) {
    const double off = (u_side < 0.5 ? -1.0 : 1.0) * (st.half_width_m + 0.65 * st.pavement_m);
    obj.waypoints = {st.a + off * left, st.b + off * left};
    obj.mode = "ping_pong";
  } else {
    const double lane = 0.5 * st.half_width_m;
    obj.waypoints = {st.a - lane * left, st.b - lane * left, st.b + lane * left, st.a + lane * left};
    obj.mode = "loop";
  }
}

// Open worlds: a straight path inside the drivable square, 30..80 % of its side, any direction.
void place_in_open(const WorldLayout& layout, const double* u, DynamicObjectOptions& obj) {
  const double half = 0.5 * std::min(layout.max_x_m - layout.min_x_m, layout.max_y_m - layout.min_y_m);
  const double half_length = (0.15 + 0.25 * u[0]) * 2.0 * half;
  const double heading = 2.0 * 3.14159265358979323846 * u[1];
  const Eigen::Vector2d d(std::cos(heading), std::sin(heading));
  // the centre where both ends stay inside
  const Eigen::Vector2d room = (Eigen::Vector2d::Constant(half) - half_length * d.cwiseAbs()).cwiseMax(0.0);
  const Eigen::Vector2d mid(0.5 * (layout.min_x_m + layout.max_x_m), 0.5 * (layout.min_y_m + layout.max_y_m));
  const Eigen::Vector2d centre = mid + Eigen::Vector2d((2.0 * u[2] - 1.0) * room.x(), (2.0 * u[3] - 1.0) * room.y());
  obj.waypoints = {centre - half_length * d, centre + half_length * d};
  obj.mode = "ping_pong";
}

}  // namespace

std::vector<DynamicObjectOptions> generate_crowd(const WorldLayout& layout, const DynamicCrowdOptions& o,
                                                 std::uint64_t run_seed) {
  std::vector<DynamicObjectOptions> out;
  if (o.count <= 0) return out;
  const std::vector<Street> streets = streets_of(layout);
  Rng rng(run_seed, RandomStream::DynamicObjects);
  for (int i = 0; i < o.count; ++i) {
    // seven draws per object whatever it becomes, so object i is the same for every count > i
    double u[7];
    for (double& x : u) x = rng.uniform();
    DynamicObjectOptions obj = kind_of(u[0], o);
    const bool pedestrian = obj.kind == "cylinder";
    if (!streets.empty()) {
      const auto k = std::min(streets.size() - 1, static_cast<std::size_t>(u[1] * static_cast<double>(streets.size())));
      place_on_street(streets[k], pedestrian, u[2], obj);
    } else {
      const double open_u[4] = {u[1], u[2], u[3], u[6]};
      place_in_open(layout, open_u, obj);
    }
    obj.speed_mps = pedestrian ? o.pedestrian_speed_min_mps + (o.pedestrian_speed_max_mps - o.pedestrian_speed_min_mps) * u[4]
                               : o.vehicle_speed_min_mps + (o.vehicle_speed_max_mps - o.vehicle_speed_min_mps) * u[4];
    const DynamicObject path(obj);  // its length, for a start anywhere on the cycle
    obj.start_offset_m = u[5] * (obj.mode == "loop" ? 1.0 : 2.0) * path.path_length_m();
    out.push_back(obj);
  }
  return out;
}

std::vector<DynamicObject> dynamic_objects_for_run(const std::vector<DynamicObjectOptions>& explicit_objects,
                                                   const DynamicCrowdOptions& crowd, const WorldLayout& layout,
                                                   std::uint64_t run_seed) {
  std::vector<DynamicObject> out = make_dynamic_objects(explicit_objects);
  for (const auto& o : generate_crowd(layout, crowd, run_seed)) out.emplace_back(o);
  return out;
}

}  // namespace winta::sim

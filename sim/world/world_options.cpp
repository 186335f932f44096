#include "sim/world/world_options.h"

namespace winta::sim {

std::vector<std::string> WorldOptions::validate() const {
  std::vector<std::string> errors;
  auto need = [&errors](bool ok, const std::string& message) {
    if (!ok) errors.push_back(message);
  };
  need(type == "city" || type == "street_canyon" || type == "campus" || type == "tunnel" ||
           type == "hill" || type == "open_field" || type == "empty",
       "world.type must be city|street_canyon|campus|tunnel|hill|open_field|empty (got '" + type + "')");
  need(blocks_x >= 1 && blocks_x <= 8, "world.blocks_x must be in [1, 8]");
  need(blocks_y >= 1 && blocks_y <= 8, "world.blocks_y must be in [1, 8]");
  need(block_size_m >= 10.0, "world.block_size_m must be >= 10");
  need(street_width_m >= 4.0, "world.street_width_m must be >= 4");
  need(setback_m >= 0.5, "world.setback_m must be >= 0.5 (poles stand in the setback)");
  need(building_height_min_m > 0.0, "world.building_height_min_m must be > 0");
  need(building_height_max_m >= building_height_min_m,
       "world.building_height_max_m must be >= building_height_min_m");
  need(building_fill >= 0.0 && building_fill <= 1.0, "world.building_fill must be in [0, 1]");
  need(pole_spacing_m == 0.0 || pole_spacing_m >= 5.0, "world.pole_spacing_m must be 0 or >= 5");
  need(tree_density >= 0.0 && tree_density <= 0.05, "world.tree_density must be in [0, 0.05]");
  need(street_length_m >= 50.0, "world.street_length_m must be >= 50");
  need(canyon_height_min_m > 0.0 && canyon_height_max_m >= canyon_height_min_m,
       "world.canyon_height_min_m/max_m must be > 0 and ordered");
  need(tunnel_length_m >= 10.0 && tunnel_length_m <= street_length_m - 40.0,
       "world.tunnel_length_m must be in [10, street_length_m - 40]");
  need(tunnel_width_m >= 4.0, "world.tunnel_width_m must be >= 4");
  need(tunnel_height_m >= 3.0, "world.tunnel_height_m must be >= 3");
  need(hill_height_m > 0.0 && hill_height_m <= 20.0, "world.hill_height_m must be in (0, 20]");
  need(hill_grade > 0.0 && hill_grade <= 0.3, "world.hill_grade must be in (0, 0.3]");
  need(hill_top_length_m >= 0.0, "world.hill_top_length_m must be >= 0");
  if (type == "hill" && hill_height_m > 0.0 && hill_grade > 0.0) {
    need(2.0 * hill_height_m / hill_grade + hill_top_length_m <= street_length_m - 40.0,
         "world.street_length_m must exceed the hill (2 hill_height_m / hill_grade + hill_top_length_m) by 40 m");
  }
  need(field_half_size_m >= 20.0, "world.field_half_size_m must be >= 20");
  for (std::size_t i = 0; i < extra.size(); ++i) {
    const GeometryItem& g = extra[i];
    const std::string at = "world.extra[" + std::to_string(i) + "]";
    need(g.type == "box" || g.type == "cylinder" || g.type == "mesh", at + ".type must be box|cylinder|mesh");
    if (g.type == "mesh") {
      need(!g.mesh_file.empty(), at + ".mesh_file is required for a mesh");
      need(g.mesh_scale > 0.0, at + ".mesh_scale must be > 0");
    } else {
      need(g.pitch_deg == 0.0 || g.type == "box", at + ".pitch_deg is for boxes only");
      need(g.size_x_m > 0.0 && g.size_z_m > 0.0 && (g.type == "cylinder" || g.size_y_m > 0.0),
           at + ".size_* must be > 0");
    }
  }
  for (std::size_t i = 0; i < dynamic_objects.size(); ++i) {
    for (auto& e : dynamic_objects[i].validate("world.dynamic_objects[" + std::to_string(i) + "]")) errors.push_back(e);
  }
  for (auto& e : dynamic_objects_random.validate()) errors.push_back(e);
  return errors;
}

}  // namespace winta::sim

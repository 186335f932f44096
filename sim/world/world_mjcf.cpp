#include "sim/world/world_mjcf.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "core/rotation.h"

namespace winta::sim {
namespace {

const char* rgba_for(const std::string& label) {
  if (label == "building") return "0.7 0.7 0.65 1";
  if (label == "pole") return "0.3 0.3 0.3 1";
  if (label == "tree_trunk") return "0.4 0.25 0.1 1";
  if (label == "tree_crown") return "0.2 0.6 0.2 1";
  if (label.rfind("tunnel", 0) == 0) return "0.5 0.5 0.5 1";
  if (label.rfind("hill", 0) == 0) return "0.4 0.4 0.35 1";
  return "0.6 0.5 0.4 1";
}

}  // namespace

WorldMjcf world_mjcf(const WorldLayout& layout, bool collide_with_vehicle) {
  const int affinity = collide_with_vehicle ? 1 : 0;
  WorldMjcf out;
  char buf[512];
  const double h = layout.ground_half_size_m;
  std::snprintf(buf, sizeof(buf),
                "<geom name=\"ground\" type=\"plane\" size=\"%.3f %.3f 0.1\" contype=\"0\" conaffinity=\"1\" "
                "friction=\"1 0.005 0.0001\" rgba=\"0.35 0.35 0.35 1\"/>",
                h, h);
  // Without world collisions the ground sits on its own static body at the origin (its geom
  // pose is still in world coordinates): the world body then has no collidable geom and
  // MuJoCo's broad phase drops the world-vs-vehicle body pairs at once (~25 % faster steps).
  if (collide_with_vehicle) {
    out.geoms += std::string("    ") + buf + "\n";
  } else {
    out.geoms += std::string("    <body name=\"ground\">") + buf + "</body>\n";
  }
  // Drivable items (ramps) always collide with the vehicle and sit on their own static body at
  // the origin (world-frame poses), so route checks, which look at world-body geoms only, skip them.
  std::string drivable;
  std::map<std::string, std::string> mesh_dirs;  // vfs_name -> directory
  for (std::size_t i = 0; i < layout.items.size(); ++i) {
    const GeometryItem& g = layout.items[i];
    const double half_yaw = 0.5 * g.yaw_deg * kDegToRad;
    const std::string name = (g.label.empty() ? std::string("geom") : g.label) + "_" + std::to_string(i);
    if (g.type == "box") {
      // q = q_z(yaw) * q_y(-pitch): a positive pitch raises the box's +x end (ENU z up)
      const double half_pitch = -0.5 * g.pitch_deg * kDegToRad;
      const double cz = std::cos(half_yaw), sz = std::sin(half_yaw), cy = std::cos(half_pitch), sy = std::sin(half_pitch);
      std::snprintf(buf, sizeof(buf),
                    "    <geom name=\"%s\" type=\"box\" pos=\"%.4f %.4f %.4f\" quat=\"%.9f %.9f %.9f %.9f\" size=\"%.4f %.4f %.4f\" "
                    "contype=\"0\" conaffinity=\"%d\" rgba=\"%s\"/>\n",
                    name.c_str(), g.x_m, g.y_m, g.z_m, cz * cy, -sz * sy, cz * sy, sz * cy, 0.5 * g.size_x_m,
                    0.5 * g.size_y_m, 0.5 * g.size_z_m, g.drivable ? 1 : affinity, rgba_for(g.label));
      if (g.drivable) {
        drivable += buf;
        continue;
      }
    } else if (g.type == "cylinder") {
      std::snprintf(buf, sizeof(buf),
                    "    <geom name=\"%s\" type=\"cylinder\" pos=\"%.4f %.4f %.4f\" size=\"%.4f %.4f\" "
                    "contype=\"0\" conaffinity=\"%d\" rgba=\"%s\"/>\n",
                    name.c_str(), g.x_m, g.y_m, g.z_m, 0.5 * g.size_x_m, 0.5 * g.size_z_m, affinity, rgba_for(g.label));
    } else if (g.type == "mesh") {
      const std::size_t slash = g.mesh_file.find_last_of('/');
      const std::string dir = slash == std::string::npos ? "./" : g.mesh_file.substr(0, slash + 1);
      const std::string file = slash == std::string::npos ? g.mesh_file : g.mesh_file.substr(slash + 1);
      const auto it = mesh_dirs.find(file);
      if (it != mesh_dirs.end() && it->second != dir)
        throw std::runtime_error("two mesh files share the name '" + file + "'; rename one (" + g.mesh_file + ")");
      if (it == mesh_dirs.end()) {
        mesh_dirs[file] = dir;
        out.mesh_files.push_back({dir, file});
      }
      const std::string mesh_name = "mesh_" + std::to_string(i);
      std::snprintf(buf, sizeof(buf), "    <mesh name=\"%s\" file=\"%s\" scale=\"%.6f %.6f %.6f\"/>\n", mesh_name.c_str(),
                    file.c_str(), g.mesh_scale, g.mesh_scale, g.mesh_scale);
      out.assets += buf;
      std::snprintf(buf, sizeof(buf),
                    "    <geom name=\"%s\" type=\"mesh\" mesh=\"%s\" pos=\"%.4f %.4f %.4f\" quat=\"%.9f 0 0 %.9f\" "
                    "contype=\"0\" conaffinity=\"%d\" rgba=\"%s\"/>\n",
                    name.c_str(), mesh_name.c_str(), g.x_m, g.y_m, g.z_m, std::cos(half_yaw), std::sin(half_yaw),
                    affinity, rgba_for(g.label));
    } else {
      throw std::runtime_error("unknown geometry type '" + g.type + "' for item " + std::to_string(i));
    }
    out.geoms += buf;
  }
  if (!drivable.empty()) out.geoms += "    <body name=\"drivable\">\n" + drivable + "    </body>\n";
  return out;
}

}  // namespace winta::sim

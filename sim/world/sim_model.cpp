#include "sim/world/sim_model.h"

#include <mujoco/mujoco.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "sim/world/world_mjcf.h"

namespace winta::sim {
namespace {

int require_id(const mjModel* m, mjtObj type, const char* name) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) throw std::runtime_error(std::string("vehicle MJCF lacks '") + name + "'");
  return id;
}

}  // namespace

std::vector<std::string> PhysicsOptions::validate() const {
  std::vector<std::string> e;
  if (!(timestep_s >= 1e-4 && timestep_s <= 0.01)) e.push_back("physics.timestep_s must be in [1e-4, 0.01]");
  if (integrator != "Euler" && integrator != "implicit")
    e.push_back("physics.integrator must be Euler|implicit (RK4 biases accelerations; got '" + integrator + "')");
  if (!(gravity_mps2 > 9.7 && gravity_mps2 < 9.9)) e.push_back("physics.gravity_mps2 must be in (9.7, 9.9)");
  return e;
}

void SimModel::ModelDeleter::operator()(mjModel* m) const { mj_deleteModel(m); }

mjModel* compile_mjcf(const std::string& xml, const std::vector<MeshFileRef>& mesh_files) {
  // mjVFS is a few MB of fixed arrays: keep it off the stack
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* kName = "winta_model.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), kName, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCo VFS: cannot allocate the model file");
  const int slot = mj_findFileVFS(vfs.get(), kName);
  std::memcpy(vfs->filedata[slot], xml.data(), xml.size());
  // mj_addFileVFS of MuJoCo 2.2.2 ignores its directory argument (it opens the bare file name
  // relative to the working directory), so mesh files are read here and copied in
  for (const MeshFileRef& f : mesh_files) {
    std::ifstream in(f.directory + f.vfs_name, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.empty() || mj_makeEmptyFileVFS(vfs.get(), f.vfs_name.c_str(), static_cast<int>(bytes.size())) != 0) {
      mj_deleteVFS(vfs.get());
      throw std::runtime_error("cannot read mesh file '" + f.directory + f.vfs_name + "'");
    }
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), f.vfs_name.c_str())], bytes.data(), bytes.size());
  }
  char error[1024] = {0};
  mjModel* m = mj_loadXML(kName, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error(std::string("MuJoCo could not compile the model: ") + error);
  return m;
}

SimModel::SimModel(const WorldOptions& world, const VehicleOptions& vehicle, const PhysicsOptions& physics)
    : layout_(build_layout(world)), vehicle_(vehicle), geometry_(vehicle_geometry(vehicle.type)), physics_(physics) {
  std::vector<std::string> errors = vehicle.validate();
  for (const std::string& e : physics.validate()) errors.push_back(e);
  if (!errors.empty()) {
    std::string all = "invalid vehicle/physics options:";
    for (const std::string& e : errors) all += " " + e + ";";
    throw std::runtime_error(all);
  }
  mounting_ = mounting_from_vehicle(vehicle);
  const VehicleMjcf v = vehicle_mjcf(vehicle.type);
  char opt[256];
  std::snprintf(opt, sizeof(opt), "  <option timestep=\"%.6g\" integrator=\"%s\" gravity=\"0 0 %.6f\"/>\n",
                physics.timestep_s, physics.integrator.c_str(), -physics.gravity_mps2);
  auto full_mjcf = [&](const WorldLayout& layout) {
    const WorldMjcf w = world_mjcf(layout, physics.collide_with_world_geometry);
    std::string xml = "<mujoco model=\"winta_" + layout.type + "_" + vehicle.type + "\">\n";
    xml += "  <compiler angle=\"radian\"/>\n";
    xml += opt;
    xml += "  <asset>\n" + w.assets + "  </asset>\n";
    xml += "  <worldbody>\n" + w.geoms + v.body + "  </worldbody>\n";
    xml += "  <actuator>\n" + v.actuators + "  </actuator>\n";
    xml += "</mujoco>\n";
    return std::make_pair(xml, w.mesh_files);
  };
  {
    const auto [xml, meshes] = full_mjcf(layout_);
    mjcf_ = xml;
    model_.reset(compile_mjcf(mjcf_, meshes));
  }
  if (!physics.collide_with_world_geometry) {
    // The physics needs only what the vehicle can touch (ground, drivable ramps). MuJoCo updates
    // the pose of every geom at every step, static or not, so the decor (buildings, trees, poles:
    // 1000+ geoms in a campus) would triple the step time (seq001: 20 -> 69 us/step) for nothing.
    // Same bodies, joints and actuators in the same order, so every id below holds for both.
    WorldLayout touchable = layout_;
    touchable.items.clear();
    for (const GeometryItem& g : layout_.items)
      if (g.drivable) touchable.items.push_back(g);
    const auto [xml, meshes] = full_mjcf(touchable);
    physics_model_.reset(compile_mjcf(xml, meshes));
    if (physics_model_->nbody != model_->nbody || physics_model_->njnt != model_->njnt || physics_model_->nu != model_->nu)
      throw std::runtime_error("SimModel: physics and scene models differ in bodies/joints/actuators");
  }

  const mjModel* m = model_.get();
  ids_.root_body = require_id(m, mjOBJ_BODY, "vehicle");
  const int root_joint = require_id(m, mjOBJ_JOINT, "vehicle_root");
  ids_.root_qpos_adr = m->jnt_qposadr[root_joint];
  ids_.root_dof_adr = m->jnt_dofadr[root_joint];
  ids_.act_drive_left = require_id(m, mjOBJ_ACTUATOR, "act_drive_l");
  ids_.act_drive_right = require_id(m, mjOBJ_ACTUATOR, "act_drive_r");
  const bool suv = vehicle.type == "suv";
  if (suv) {
    ids_.act_steer_left = require_id(m, mjOBJ_ACTUATOR, "act_steer_fl");
    ids_.act_steer_right = require_id(m, mjOBJ_ACTUATOR, "act_steer_fr");
  }
  ids_.dof_wheel_left = m->jnt_dofadr[require_id(m, mjOBJ_JOINT, suv ? "spin_rl" : "spin_l")];
  ids_.dof_wheel_right = m->jnt_dofadr[require_id(m, mjOBJ_JOINT, suv ? "spin_rr" : "spin_r")];
  obstacles_ = obstacles_from_model(m, geometry_.height_m + 0.3);
}

SimModel::~SimModel() = default;

std::vector<std::string> SimModel::check_route(const RouteOptions& route) const {
  try {
    const RouteSkeleton sk = route_skeleton(layout_, route);
    const Route r = build_route(sk, route);
    return validate_route(sk, r, layout_, obstacles_, geometry_.half_width_m + 0.5);
  } catch (const std::exception& e) {
    return {e.what()};
  }
}

}  // namespace winta::sim

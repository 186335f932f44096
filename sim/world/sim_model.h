#pragma once
// The compiled MuJoCo model of one world with one vehicle. Built once, then shared read-only by
// every drive (each drive owns its mjData), so Monte-Carlo threads can share it.
#include <memory>
#include <string>
#include <vector>

#include "core/mounting.h"
#include "sim/world/route.h"
#include "sim/world/route_check.h"
#include "sim/world/vehicle.h"
#include "sim/world/world_layout.h"
#include "sim/world/world_mjcf.h"
#include "sim/world/world_options.h"

struct mjModel_;
typedef struct mjModel_ mjModel;

namespace winta::sim {

struct PhysicsOptions {
  double timestep_s = 0.002;       // physics step [s]; the truth is recorded at every step
  std::string integrator = "Euler";  // "Euler" | "implicit" (RK4 is refused: it biases accelerations)
  double gravity_mps2 = 9.81;      // MuJoCo gravity magnitude [m/s^2] (the truth is kinematic, so
                                   // the IMU generator's own gravity model is unaffected)
  bool collide_with_world_geometry = false;  // vehicle collides with buildings etc. (the ground
                                             // always); off by default: checked routes never
                                             // touch them and it costs ~25 % step time
                                             // (see world_mjcf.h for the ground body)
  std::vector<std::string> validate() const;
};

// MuJoCo indices of the vehicle parts drive() needs.
struct VehicleIds {
  int root_body = -1;        // body id of "vehicle" (its subtree = every vehicle geom)
  int root_qpos_adr = -1;    // free joint: qpos [x y z qw qx qy qz]
  int root_dof_adr = -1;     // free joint: qvel [vx vy vz (world) wx wy wz (body)]
  int act_steer_left = -1, act_steer_right = -1;  // suv only
  int act_drive_left = -1, act_drive_right = -1;
  int dof_wheel_left = -1, dof_wheel_right = -1;  // driven wheels
};

class SimModel {
 public:
  // Throws std::runtime_error with the MuJoCo compiler message if the model does not compile.
  SimModel(const WorldOptions& world, const VehicleOptions& vehicle, const PhysicsOptions& physics = {});
  ~SimModel();
  SimModel(const SimModel&) = delete;
  SimModel& operator=(const SimModel&) = delete;

  // The full model: every static geom of the world plus the vehicle. Ray casting (Embree scene,
  // mj_ray), GNSS occlusion and route checks use it.
  const mjModel* model() const { return model_.get(); }
  // The model drive() steps: without world collisions only the ground, drivable geoms and the
  // vehicle (bodies, joints and actuators identical to model(), so VehicleIds hold for both).
  const mjModel* physics_model() const { return physics_model_ ? physics_model_.get() : model_.get(); }
  int vehicle_root_body() const { return ids_.root_body; }
  const VehicleIds& ids() const { return ids_; }
  const std::string& mjcf() const { return mjcf_; }  // the exact XML compiled (debugging/export)
  const WorldLayout& layout() const { return layout_; }
  const VehicleOptions& vehicle() const { return vehicle_; }
  const VehicleGeometry& geometry() const { return geometry_; }
  const PhysicsOptions& physics() const { return physics_; }
  const winta::Mounting& mounting() const { return mounting_; }
  // Ground-plane footprints of the static geoms the vehicle could hit.
  const std::vector<Obstacle2d>& obstacles() const { return obstacles_; }
  // World bounds (drivable area) [m], ENU.
  double min_x_m() const { return layout_.min_x_m; }
  double max_x_m() const { return layout_.max_x_m; }
  double min_y_m() const { return layout_.min_y_m; }
  double max_y_m() const { return layout_.max_y_m; }

  // Everything wrong with a route in this world (generation errors, leaving the bounds, hitting
  // geometry within half the vehicle width + 0.5 m); empty when it can be driven.
  std::vector<std::string> check_route(const RouteOptions& route) const;

 private:
  struct ModelDeleter {
    void operator()(mjModel* m) const;
  };
  WorldLayout layout_;
  VehicleOptions vehicle_;
  VehicleGeometry geometry_;
  PhysicsOptions physics_;
  winta::Mounting mounting_;
  std::string mjcf_;
  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjModel, ModelDeleter> physics_model_;  // null when the world geometry collides (then model_)
  VehicleIds ids_;
  std::vector<Obstacle2d> obstacles_;
};

// Compiles an MJCF string (with optional mesh files) into a model; throws with MuJoCo's error.
mjModel* compile_mjcf(const std::string& xml, const std::vector<MeshFileRef>& mesh_files);

}  // namespace winta::sim

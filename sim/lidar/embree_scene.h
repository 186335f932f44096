#pragma once
// One Embree 3 scene per world, built once from the compiled MuJoCo model's geoms and shared
// read-only by every thread (Embree queries on a committed scene are thread-safe). Coordinates
// are MuJoCo world coordinates w (ENU). The vehicle's own geoms (the body subtree of
// `exclude_root_body`) are left out, so the sensors never see the car they ride on.
//
// Poses are those of mj_forward at qpos0: the scene is static. Geoms that mj_ray skips (rgba
// alpha 0) are skipped too by default, so both casters see the same world. Height fields are
// not supported (counted in skipped_geoms()).
#include <embree3/rtcore.h>
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace winta::sim {

struct EmbreeSceneOptions {
  int curve_segments = 48;                  // polygon sides of cylinders/capsules/spheres [-], default 48 (err <= r*1.1e-3)
  double infinite_plane_half_size_m = 2000; // half size of planes declared infinite (size 0) [m], default 2000
  double plane_tile_m = 250;                // planes are split into tiles of at most this edge [m], default 250
  bool skip_transparent = true;             // skip geoms with rgba alpha == 0 like mj_ray does, default true
  bool robust = false;  // RTC_SCENE_FLAG_ROBUST: no ray can slip through a shared triangle edge, at
                        // ~15 % of the speed. Off by default: the plane tiling is offset so that the
                        // round positions vehicles start at never sit on a tile edge or diagonal,
                        // where a ray exactly along an edge can be lost. Default false.

  std::vector<std::string> validate() const;
};

// One ray hit. t_m = +inf and geom_id = -1 on a miss.
struct RayHit {
  float t_m = std::numeric_limits<float>::infinity();
  Eigen::Vector3f n_w = Eigen::Vector3f::Zero();  // unit geometric normal in w (side not defined)
  int geom_id = -1;                               // MuJoCo geom id
  bool hit() const { return geom_id >= 0; }
};

// Up to 16 rays in SoA layout for rtcIntersect16. valid[i] = -1 active, 0 inactive.
struct alignas(64) RayPacket16 {
  float ox[16], oy[16], oz[16];  // origins in w [m]
  float dx[16], dy[16], dz[16];  // unit directions in w
  float tnear[16], tfar[16];     // [m]
  int valid[16];
};

struct alignas(64) HitPacket16 {
  float t_m[16];                 // +inf on a miss
  float nx[16], ny[16], nz[16];  // unit geometric normal in w
  int geom_id[16];               // -1 on a miss
};

class EmbreeScene {
 public:
  // exclude_root_body < 0: keep every geom. Throws std::runtime_error on Embree errors and
  // std::invalid_argument on bad input.
  EmbreeScene(const mjModel* m, int exclude_root_body, const EmbreeSceneOptions& options = {});
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // Any hit in (0, tfar]? dir_w need not be unit (tfar is then in units of |dir_w|).
  bool occluded(const Eigen::Vector3d& origin_w, const Eigen::Vector3d& dir_w,
                double tfar = std::numeric_limits<double>::infinity()) const;
  // Closest hit along a unit direction within [tnear, tfar].
  RayHit intersect(const Eigen::Vector3d& origin_w, const Eigen::Vector3d& dir_w, double tnear = 0.0,
                   double tfar = std::numeric_limits<double>::infinity()) const;
  // Packet of up to 16 coherent rays (rtcIntersect16). Call with FTZ/DAZ set (see FpModeGuard).
  void intersect16(const RayPacket16& rays, HitPacket16& hits) const;
  // Low level: casts a packet the caller filled completely (mask, tfar, geomID reset) in place;
  // geomID is an Embree id, map it with included_geoms().
  void intersect16_raw(const int* valid, RTCRayHit16& rayhit) const;

  // For the GNSS sky-occlusion model: true when the ray from origin_w along dir_w hits anything.
  std::function<bool(const Eigen::Vector3d&, const Eigen::Vector3d&)> occlusion_function() const;

  RTCScene handle() const { return scene_.get(); }
  RTCDevice device() const { return device_.get(); }  // for scenes built per sweep (dynamic_scene.h)
  int num_triangles() const { return num_triangles_; }
  const std::vector<int>& included_geoms() const { return embree_to_mj_geom_; }  // index = Embree geomID
  int skipped_geoms() const { return skipped_geoms_; }  // unsupported types (hfield)

 private:
  struct DeviceDeleter { void operator()(RTCDevice d) const { rtcReleaseDevice(d); } };
  struct SceneDeleter { void operator()(RTCScene s) const { rtcReleaseScene(s); } };
  std::unique_ptr<RTCDeviceTy, DeviceDeleter> device_;
  std::unique_ptr<RTCSceneTy, SceneDeleter> scene_;
  std::vector<int> embree_to_mj_geom_;
  int num_triangles_ = 0;
  int skipped_geoms_ = 0;
};

// Sets flush-to-zero and denormals-are-zero for the current thread (Embree's recommendation
// for speed) and restores the previous MXCSR on destruction, so callers' maths is unchanged.
class FpModeGuard {
 public:
  FpModeGuard();
  ~FpModeGuard();
  FpModeGuard(const FpModeGuard&) = delete;
  FpModeGuard& operator=(const FpModeGuard&) = delete;

 private:
  unsigned int saved_csr_;
};

// True when `body` is `root` or one of its descendants.
bool body_in_subtree(const mjModel* m, int body, int root);

}  // namespace winta::sim

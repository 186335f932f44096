#pragma once
// The moving objects of one sweep (sim/world/dynamic_objects.h) as a small Embree scene: one
// user primitive per object, bounded by the box the object sweeps during the sweep. Embree's
// BVH culls the rays that pass no object; for the others the intersection callback places the
// object at the ray's own firing time (the same time the ray's ego pose is taken at, and the
// point's stamp) and intersects the exact box or cylinder there in closed form. That is exact
// for any path (no motion-blur interpolation, no tessellation), so a moving car smears within a
// sweep exactly as the ego motion does.
//
// Rays are cast here after the static scene, with tfar = the static hit: the nearer surface
// wins. Built per sweep on the static scene's device; const queries are thread-safe.
#include <embree3/rtcore.h>

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

#include "sim/world/dynamic_objects.h"

namespace winta::sim {

struct ObjectHit {
  double t_m = std::numeric_limits<double>::infinity();  // distance along the ray (units of |dir_w|)
  Eigen::Vector3d n_w = Eigen::Vector3d::Zero();          // unit outward normal of the face hit, in w
};

// Closest hit of the ray origin_w + t dir_w, t in [tnear, tfar), with `object` placed at its pose
// at time t_s. A ray that starts inside the object hits the surface where it leaves it (as a ray
// from inside a static box hits the box's triangles from behind).
bool intersect_dynamic_object(const DynamicObject& object, double t_s, const Eigen::Vector3d& origin_w,
                              const Eigen::Vector3d& dir_w, double tnear, double tfar, ObjectHit& hit);

class DynamicSweepScene {
 public:
  // Keeps a reference to `objects` (must outlive the scene). Throws std::runtime_error on Embree
  // errors.
  DynamicSweepScene(RTCDevice device, const std::vector<DynamicObject>& objects, double t0_s, double t1_s);
  ~DynamicSweepScene();
  DynamicSweepScene(const DynamicSweepScene&) = delete;
  DynamicSweepScene& operator=(const DynamicSweepScene&) = delete;

  // Rays i < n (origin_w, dir_w: 3 n floats, xyz interleaved; t_s: firing times on the run's
  // clock) in the packets of cast_rays_packets (stride), after the static cast: where an object
  // lies nearer than t_hit[i] (or, on a static miss, within tfar), t_hit[i] and cos_incidence[i]
  // become the object's; object_hit[i] (may be null) is set to 1 there and left alone elsewhere.
  void cast(const float* origin_w, const float* dir_w, const double* t_s, std::size_t n, int stride, float tfar,
            int num_threads, float* t_hit, float* cos_incidence, unsigned char* object_hit = nullptr) const;

 private:
  struct SceneDeleter { void operator()(RTCScene s) const { rtcReleaseScene(s); } };
  struct Bounds {
    Eigen::Vector3d lo, hi;
  };
  static void bounds_fn(const RTCBoundsFunctionArguments* args);
  static void intersect_fn(const RTCIntersectFunctionNArguments* args);
  static void occluded_fn(const RTCOccludedFunctionNArguments* args);

  const std::vector<DynamicObject>& objects_;
  std::vector<Bounds> bounds_;
  std::unique_ptr<RTCSceneTy, SceneDeleter> scene_;
};

}  // namespace winta::sim

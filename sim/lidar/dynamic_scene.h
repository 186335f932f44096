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

  // A packet straight after its static cast (cast_rays_packets): each valid lane's tfar is its
  // static hit or the max range, its hit.geomID reset to RTC_INVALID_GEOMETRY_ID and its ray id
  // the index of its firing time in t_s (the run's clock) [s]. Lanes where an object lies nearer
  // get the object's distance (tfar), normal (Ng) and hit.geomID 0; call with FTZ/DAZ set.
  void intersect16(const int* valid, RTCRayHit16& rayhit, const double* t_s) const;
  // The smallest distance from the box [lo_w, hi_w] (e.g. of the ray origins) to any object's
  // bounds over the sweep [m]: a ray from inside the box that ends nearer meets no object.
  double nearest_m(const Eigen::Vector3d& lo_w, const Eigen::Vector3d& hi_w) const;

 private:
  struct SceneDeleter { void operator()(RTCScene s) const { rtcReleaseScene(s); } };
  struct Bounds {
    Eigen::Vector3d lo, hi;
  };
  // An object's motion over the sweep: linear = on one leg throughout, then p(t) = p_mid + v (t - t_mid)
  // at a fixed yaw (exact up to rounding, with no path lookup or trigonometry per ray); else
  // pose_at per ray.
  struct Motion {
    bool linear = false;
    double t_mid_s = 0.0;
    Eigen::Vector3d p_mid_w = Eigen::Vector3d::Zero();
    Eigen::Vector2d v_w = Eigen::Vector2d::Zero();
    double cos_yaw = 1.0, sin_yaw = 0.0;
  };
  // Object k at time t_s against one ray (intersect_dynamic_object with the sweep's motion).
  bool intersect_at(std::size_t k, double t_s, const Eigen::Vector3d& origin_w, const Eigen::Vector3d& dir_w,
                    double tnear, double tfar, ObjectHit& hit) const;
  static void bounds_fn(const RTCBoundsFunctionArguments* args);
  static void intersect_fn(const RTCIntersectFunctionNArguments* args);
  static void occluded_fn(const RTCOccludedFunctionNArguments* args);

  const std::vector<DynamicObject>& objects_;
  std::vector<Bounds> bounds_;
  std::vector<Motion> motion_;
  std::unique_ptr<RTCSceneTy, SceneDeleter> scene_;
};

}  // namespace winta::sim

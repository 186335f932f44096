#include "sim/lidar/dynamic_scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/lidar/embree_scene.h"

namespace winta::sim {
namespace {

// The context handed to the callbacks: Embree's own first, so the callback gets it back; the
// firing time of each ray indexed by the ray's id.
struct TimedContext {
  RTCIntersectContext context;
  const double* t_s;
};

struct Interval {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
};

// The entry (or, from inside, the exit) of the interval within [tnear, tfar); false if neither.
bool pick(const Interval& iv, double tnear, double tfar, double& t, bool& entering) {
  if (iv.lo > iv.hi) return false;
  if (iv.lo >= tnear && iv.lo < tfar) {
    t = iv.lo;
    entering = true;
    return true;
  }
  if (iv.hi >= tnear && iv.hi < tfar) {
    t = iv.hi;
    entering = false;
    return true;
  }
  return false;
}

// Slab test against the box [-h, h]^3 in the object frame.
bool intersect_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& h, double tnear,
                   double tfar, double& t, Eigen::Vector3d& n) {
  Interval iv;
  int axis_lo = -1, axis_hi = -1;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) {
      if (std::abs(o[a]) > h[a]) return false;
      continue;
    }
    double t1 = (-h[a] - o[a]) / d[a], t2 = (h[a] - o[a]) / d[a];
    if (t1 > t2) std::swap(t1, t2);
    if (t1 > iv.lo) iv.lo = t1, axis_lo = a;
    if (t2 < iv.hi) iv.hi = t2, axis_hi = a;
  }
  bool entering = false;
  if (!pick(iv, tnear, tfar, t, entering)) return false;
  const int axis = entering ? axis_lo : axis_hi;
  if (axis < 0) return false;
  n = Eigen::Vector3d::Zero();
  // entering: the face turned against the ray; leaving: the face the ray goes out through
  n[axis] = (d[axis] > 0.0) == entering ? -1.0 : 1.0;
  return true;
}

// Vertical cylinder of radius r and half height hz, centred at the origin of the object frame.
bool intersect_cylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r, double hz, double tnear,
                        double tfar, double& t, Eigen::Vector3d& n) {
  Interval side, cap;
  const double a = d.x() * d.x() + d.y() * d.y();
  const double b = o.x() * d.x() + o.y() * d.y();  // half the linear coefficient
  const double c = o.x() * o.x() + o.y() * o.y() - r * r;
  if (a == 0.0) {
    if (c > 0.0) return false;
  } else {
    const double disc = b * b - a * c;
    if (disc < 0.0) return false;
    const double sq = std::sqrt(disc);
    // the root without cancellation, the other from the product of the roots
    const double q = b >= 0.0 ? -(b + sq) : -(b - sq);
    double s1 = q / a, s2 = q != 0.0 ? c / q : -s1;
    if (s1 > s2) std::swap(s1, s2);
    side = {s1, s2};
  }
  if (d.z() == 0.0) {
    if (std::abs(o.z()) > hz) return false;
  } else {
    double z1 = (-hz - o.z()) / d.z(), z2 = (hz - o.z()) / d.z();
    if (z1 > z2) std::swap(z1, z2);
    cap = {z1, z2};
  }
  const Interval iv{std::max(side.lo, cap.lo), std::min(side.hi, cap.hi)};
  bool entering = false;
  if (!pick(iv, tnear, tfar, t, entering)) return false;
  const bool on_side = entering ? side.lo >= cap.lo : side.hi <= cap.hi;
  const Eigen::Vector3d p = o + t * d;
  n = on_side ? Eigen::Vector3d(p.x(), p.y(), 0.0) / r : Eigen::Vector3d(0.0, 0.0, p.z() >= 0.0 ? 1.0 : -1.0);
  return true;
}

// The object with its centre at p_w and its x axis at (c, s) = (cos, sin) of its yaw.
bool intersect_placed(const DynamicObject& object, const Eigen::Vector3d& p_w, double c, double s,
                      const Eigen::Vector3d& origin_w, const Eigen::Vector3d& dir_w, double tnear, double tfar,
                      ObjectHit& hit) {
  // the ray in the object frame: x along the object's yaw, z up, origin at its centre
  const Eigen::Vector3d rel = origin_w - p_w;
  const Eigen::Vector3d o(c * rel.x() + s * rel.y(), -s * rel.x() + c * rel.y(), rel.z());
  const Eigen::Vector3d d(c * dir_w.x() + s * dir_w.y(), -s * dir_w.x() + c * dir_w.y(), dir_w.z());
  const Eigen::Vector3d& h = object.half_size_m();
  double t = 0.0;
  Eigen::Vector3d n;
  const bool ok = object.shape() == DynamicObject::Shape::Box ? intersect_box(o, d, h, tnear, tfar, t, n)
                                                               : intersect_cylinder(o, d, h.x(), h.z(), tnear, tfar, t, n);
  if (!ok) return false;
  hit.t_m = t;
  hit.n_w = Eigen::Vector3d(c * n.x() - s * n.y(), s * n.x() + c * n.y(), n.z());
  return true;
}

}  // namespace

bool intersect_dynamic_object(const DynamicObject& object, double t_s, const Eigen::Vector3d& origin_w,
                              const Eigen::Vector3d& dir_w, double tnear, double tfar, ObjectHit& hit) {
  const DynamicObjectPose pose = object.pose_at(t_s);
  return intersect_placed(object, pose.p_w_m, std::cos(pose.yaw_rad), std::sin(pose.yaw_rad), origin_w, dir_w, tnear,
                          tfar, hit);
}

bool DynamicSweepScene::intersect_at(std::size_t k, double t_s, const Eigen::Vector3d& origin_w,
                                     const Eigen::Vector3d& dir_w, double tnear, double tfar, ObjectHit& hit) const {
  const Motion& m = motion_[k];
  if (!m.linear) return intersect_dynamic_object(objects_[k], t_s, origin_w, dir_w, tnear, tfar, hit);
  const double dt = t_s - m.t_mid_s;
  const Eigen::Vector3d p(m.p_mid_w.x() + m.v_w.x() * dt, m.p_mid_w.y() + m.v_w.y() * dt, m.p_mid_w.z());
  return intersect_placed(objects_[k], p, m.cos_yaw, m.sin_yaw, origin_w, dir_w, tnear, tfar, hit);
}

DynamicSweepScene::DynamicSweepScene(RTCDevice device, const std::vector<DynamicObject>& objects, double t0_s,
                                     double t1_s)
    : objects_(objects) {
  bounds_.reserve(objects.size());
  motion_.reserve(objects.size());
  const double t_mid = 0.5 * (t0_s + t1_s);
  for (const auto& o : objects) {
    Bounds b;
    o.bounds(t0_s, t1_s, b.lo, b.hi);
    bounds_.push_back(b);
    // on one leg for the whole sweep (nearly always): a translation from the pose mid-sweep
    const DynamicObjectPose mid = o.pose_at(t_mid);
    motion_.push_back({o.moves_linearly(t0_s, t1_s), t_mid, mid.p_w_m, mid.v_w_mps, std::cos(mid.yaw_rad),
                       std::sin(mid.yaw_rad)});
  }
  scene_.reset(rtcNewScene(device));
  if (!scene_) throw std::runtime_error("Embree: rtcNewScene failed (dynamic objects)");
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(geom, static_cast<unsigned>(objects.size()));
  rtcSetGeometryUserData(geom, this);
  rtcSetGeometryBoundsFunction(geom, &DynamicSweepScene::bounds_fn, nullptr);
  rtcSetGeometryIntersectFunction(geom, &DynamicSweepScene::intersect_fn);
  rtcSetGeometryOccludedFunction(geom, &DynamicSweepScene::occluded_fn);
  rtcCommitGeometry(geom);
  rtcAttachGeometryByID(scene_.get(), geom, 0);
  rtcReleaseGeometry(geom);
  rtcCommitScene(scene_.get());
  if (const RTCError err = rtcGetDeviceError(device); err != RTC_ERROR_NONE)
    throw std::runtime_error("Embree error " + std::to_string(static_cast<int>(err)) + " building the dynamic objects");
}

DynamicSweepScene::~DynamicSweepScene() = default;

void DynamicSweepScene::bounds_fn(const RTCBoundsFunctionArguments* args) {
  const auto* self = static_cast<const DynamicSweepScene*>(args->geometryUserPtr);
  const Bounds& b = self->bounds_[args->primID];
  // float bounds rounded outwards
  const auto down = [](double v) { return std::nextafter(static_cast<float>(v), -std::numeric_limits<float>::infinity()); };
  const auto up = [](double v) { return std::nextafter(static_cast<float>(v), std::numeric_limits<float>::infinity()); };
  args->bounds_o->lower_x = down(b.lo.x());
  args->bounds_o->lower_y = down(b.lo.y());
  args->bounds_o->lower_z = down(b.lo.z());
  args->bounds_o->upper_x = up(b.hi.x());
  args->bounds_o->upper_y = up(b.hi.y());
  args->bounds_o->upper_z = up(b.hi.z());
}

void DynamicSweepScene::intersect_fn(const RTCIntersectFunctionNArguments* args) {
  const auto* self = static_cast<const DynamicSweepScene*>(args->geometryUserPtr);
  const auto* ctx = reinterpret_cast<const TimedContext*>(args->context);
  const unsigned N = args->N;
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, N);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, N);
  for (unsigned k = 0; k < N; ++k) {
    if (args->valid[k] != -1) continue;
    const Eigen::Vector3d o(RTCRayN_org_x(ray, N, k), RTCRayN_org_y(ray, N, k), RTCRayN_org_z(ray, N, k));
    const Eigen::Vector3d d(RTCRayN_dir_x(ray, N, k), RTCRayN_dir_y(ray, N, k), RTCRayN_dir_z(ray, N, k));
    ObjectHit h;
    if (!self->intersect_at(args->primID, ctx->t_s[RTCRayN_id(ray, N, k)], o, d, RTCRayN_tnear(ray, N, k),
                            RTCRayN_tfar(ray, N, k), h))
      continue;
    const float t = static_cast<float>(h.t_m);
    if (!(t < RTCRayN_tfar(ray, N, k))) continue;  // rounded to float: keep the static hit on a tie
    RTCRayN_tfar(ray, N, k) = t;
    RTCHitN_Ng_x(hit, N, k) = static_cast<float>(h.n_w.x());
    RTCHitN_Ng_y(hit, N, k) = static_cast<float>(h.n_w.y());
    RTCHitN_Ng_z(hit, N, k) = static_cast<float>(h.n_w.z());
    RTCHitN_u(hit, N, k) = 0.0f;
    RTCHitN_v(hit, N, k) = 0.0f;
    RTCHitN_primID(hit, N, k) = args->primID;
    RTCHitN_geomID(hit, N, k) = args->geomID;
    RTCHitN_instID(hit, N, k, 0) = args->context->instID[0];
  }
}

void DynamicSweepScene::occluded_fn(const RTCOccludedFunctionNArguments* args) {
  const auto* self = static_cast<const DynamicSweepScene*>(args->geometryUserPtr);
  const auto* ctx = reinterpret_cast<const TimedContext*>(args->context);
  const unsigned N = args->N;
  for (unsigned k = 0; k < N; ++k) {
    if (args->valid[k] != -1) continue;
    RTCRayN* ray = args->ray;
    const Eigen::Vector3d o(RTCRayN_org_x(ray, N, k), RTCRayN_org_y(ray, N, k), RTCRayN_org_z(ray, N, k));
    const Eigen::Vector3d d(RTCRayN_dir_x(ray, N, k), RTCRayN_dir_y(ray, N, k), RTCRayN_dir_z(ray, N, k));
    ObjectHit h;
    if (self->intersect_at(args->primID, ctx->t_s[RTCRayN_id(ray, N, k)], o, d, RTCRayN_tnear(ray, N, k),
                           RTCRayN_tfar(ray, N, k), h))
      RTCRayN_tfar(ray, N, k) = -std::numeric_limits<float>::infinity();
  }
}

void DynamicSweepScene::intersect16(const int* valid, RTCRayHit16& rayhit, const double* t_s) const {
  TimedContext ctx;
  rtcInitIntersectContext(&ctx.context);
  ctx.context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  ctx.t_s = t_s;
  rtcIntersect16(valid, scene_.get(), &ctx.context, &rayhit);
}

double DynamicSweepScene::nearest_m(const Eigen::Vector3d& lo_w, const Eigen::Vector3d& hi_w) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Bounds& b : bounds_) {
    const Eigen::Vector3d gap = (b.lo - hi_w).cwiseMax(lo_w - b.hi).cwiseMax(0.0);
    best = std::min(best, gap.norm());
  }
  return best;
}

}  // namespace winta::sim

#include "sim/world/dynamic_objects.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace winta::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool finite2(const Eigen::Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

double wrap_pi(double a) { return std::remainder(a, 2.0 * kPi); }

}  // namespace

std::vector<std::string> DynamicObjectOptions::validate(const std::string& at) const {
  std::vector<std::string> bad;
  auto need = [&](bool ok, const std::string& what) {
    if (!ok) bad.push_back(at + what);
  };
  need(kind == "box" || kind == "cylinder", ".kind must be box|cylinder (got '" + kind + "')");
  need(size_m.allFinite() && size_m.x() > 0.0 && size_m.z() > 0.0 && (kind != "box" || size_m.y() > 0.0),
       ".size_m must be > 0 (box: length, width, height; cylinder: diameter, -, height)");
  need(size_m.maxCoeff() <= 100.0, ".size_m must be <= 100 m");
  need(!waypoints.empty(), ".waypoints needs at least one [x_east, y_north] point");
  need(std::all_of(waypoints.begin(), waypoints.end(), finite2), ".waypoints must be finite");
  need(std::isfinite(speed_mps) && speed_mps >= 0.0 && speed_mps <= 60.0, ".speed_mps must be in [0, 60]");
  need(std::isfinite(start_offset_m) && start_offset_m >= 0.0, ".start_offset_m must be >= 0");
  need(mode == "ping_pong" || mode == "loop", ".mode must be ping_pong|loop (got '" + mode + "')");
  need(std::isfinite(yaw_deg) && std::abs(yaw_deg) <= 360.0, ".yaw_deg must be in [-360, 360]");
  need(std::isfinite(z_m) && std::abs(z_m) <= 1000.0, ".z_m must be in [-1000, 1000]");
  bool has_length = false;
  for (std::size_t i = 1; i < waypoints.size(); ++i) has_length |= waypoints[i] != waypoints[0];
  need(speed_mps == 0.0 || has_length, ".speed_mps > 0 needs a path of at least two distinct waypoints");
  return bad;
}

std::vector<std::string> DynamicCrowdOptions::validate() const {
  std::vector<std::string> bad;
  const std::string at = "world.dynamic_objects_random.";
  auto need = [&](bool ok, const std::string& what) {
    if (!ok) bad.push_back(at + what);
  };
  need(count >= 0 && count <= 1000, "count must be in [0, 1000]");
  need(pedestrian_fraction >= 0.0 && pedestrian_fraction <= 1.0, "pedestrian_fraction must be in [0, 1]");
  need(truck_fraction >= 0.0 && truck_fraction <= 1.0, "truck_fraction must be in [0, 1]");
  need(vehicle_speed_min_mps >= 0.0 && vehicle_speed_max_mps >= vehicle_speed_min_mps && vehicle_speed_max_mps <= 60.0,
       "vehicle_speed_min_mps/max_mps must satisfy 0 <= min <= max <= 60");
  need(pedestrian_speed_min_mps >= 0.0 && pedestrian_speed_max_mps >= pedestrian_speed_min_mps &&
           pedestrian_speed_max_mps <= 10.0,
       "pedestrian_speed_min_mps/max_mps must satisfy 0 <= min <= max <= 10");
  return bad;
}

DynamicObject::DynamicObject(const DynamicObjectOptions& options) : options_(options) {
  if (const auto bad = options.validate("dynamic object"); !bad.empty()) throw std::invalid_argument(bad.front());
  shape_ = options.kind == "box" ? Shape::Box : Shape::Cylinder;
  half_size_ = 0.5 * options.size_m;
  if (shape_ == Shape::Cylinder) half_size_.y() = half_size_.x();
  loop_ = options.mode == "loop";
  // repeated consecutive waypoints carry no length and no direction
  for (const auto& w : options.waypoints)
    if (corners_.empty() || w != corners_.back()) corners_.push_back(w);
  if (loop_ && corners_.size() > 1 && corners_.back() != corners_.front()) corners_.push_back(corners_.front());
  cum_m_.assign(1, 0.0);
  for (std::size_t k = 1; k < corners_.size(); ++k) cum_m_.push_back(cum_m_.back() + (corners_[k] - corners_[k - 1]).norm());
  length_ = cum_m_.back();
}

DynamicObject::PathPoint DynamicObject::at_unfolded(double u) const {
  if (!(length_ > 0.0)) return {corners_.front(), 0.0, Eigen::Vector2d::Zero()};
  double s = 0.0;
  bool backward = false;
  if (loop_) {
    s = u - length_ * std::floor(u / length_);
  } else {
    const double w = u - 2.0 * length_ * std::floor(u / (2.0 * length_));
    backward = w > length_;
    s = backward ? 2.0 * length_ - w : w;
  }
  s = std::clamp(s, 0.0, length_);
  const std::size_t n = corners_.size();
  const std::size_t k =
      std::min<std::size_t>(static_cast<std::size_t>(std::upper_bound(cum_m_.begin(), cum_m_.end(), s) - cum_m_.begin()),
                            n - 1) - 1;
  const Eigen::Vector2d seg = corners_[k + 1] - corners_[k];
  const Eigen::Vector2d dir = seg / seg.norm();
  const Eigen::Vector2d p = corners_[k] + (s - cum_m_[k]) * dir;
  const double heading = std::atan2(dir.y(), dir.x());
  return backward ? PathPoint{p, heading + kPi, -dir} : PathPoint{p, heading, dir};
}

double DynamicObject::next_vertex_after(double u) const {
  const double inf = std::numeric_limits<double>::infinity();
  if (!(length_ > 0.0) || options_.speed_mps == 0.0) return inf;
  const double period = loop_ ? length_ : 2.0 * length_;
  // corners closer than the rounding of u - base are the one we stand on, not the next
  const double eps = 1e-9 * std::max(1.0, period + std::abs(u));
  const auto next = [&](double x) {
    const double base = period * std::floor(x / period);
    const double w = x - base;
    if (w < length_ - eps) {  // forward (always in a loop): the first corner beyond w
      for (double c : cum_m_)
        if (c > w + eps) return base + c;
      return base + length_;
    }
    // ping-pong, backward (from the turn at w = L on): s = 2L - w falls; the first corner below s
    const double s = period - w;
    for (std::size_t k = cum_m_.size(); k-- > 0;)
      if (cum_m_[k] < s - eps) return base + period - cum_m_[k];
    return base + period;
  };
  const double r = next(u);
  return r > u + eps ? r : next(u + 2.0 * eps);  // u just short of a cycle's start
}

DynamicObjectPose DynamicObject::pose_at(double t_s) const {
  const PathPoint pp = at_unfolded(unfolded_arc(t_s));
  DynamicObjectPose pose;
  pose.p_w_m = Eigen::Vector3d(pp.p.x(), pp.p.y(), options_.z_m + half_size_.z());
  pose.yaw_rad = wrap_pi(pp.heading_rad + options_.yaw_deg * kPi / 180.0);
  pose.v_w_mps = options_.speed_mps * pp.dir;
  return pose;
}

bool DynamicObject::moves_linearly(double t0_s, double t1_s) const {
  if (!(length_ > 0.0) || options_.speed_mps == 0.0) return true;
  const double u0 = unfolded_arc(std::min(t0_s, t1_s)), u1 = unfolded_arc(std::max(t0_s, t1_s));
  return next_vertex_after(u0) > u1;
}

void DynamicObject::add_box(const Eigen::Vector2d& p, double heading_rad, Eigen::Vector3d& lo, Eigen::Vector3d& hi) const {
  const double yaw = heading_rad + options_.yaw_deg * kPi / 180.0;
  const double c = std::abs(std::cos(yaw)), s = std::abs(std::sin(yaw));
  const double ex = shape_ == Shape::Box ? c * half_size_.x() + s * half_size_.y() : half_size_.x();
  const double ey = shape_ == Shape::Box ? s * half_size_.x() + c * half_size_.y() : half_size_.x();
  lo = lo.cwiseMin(Eigen::Vector3d(p.x() - ex, p.y() - ey, options_.z_m));
  hi = hi.cwiseMax(Eigen::Vector3d(p.x() + ex, p.y() + ey, options_.z_m + 2.0 * half_size_.z()));
}

void DynamicObject::bounds(double t0_s, double t1_s, Eigen::Vector3d& lo_w, Eigen::Vector3d& hi_w) const {
  lo_w = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  hi_w = -lo_w;
  const double u0 = unfolded_arc(std::min(t0_s, t1_s)), u1 = unfolded_arc(std::max(t0_s, t1_s));
  const double period = loop_ ? length_ : 2.0 * length_;
  if (length_ > 0.0 && options_.speed_mps > 0.0 && u1 - u0 >= period) {
    // a whole cycle or more: every segment at both ends (a box's bounds do not change under yaw + pi)
    for (std::size_t k = 0; k + 1 < corners_.size(); ++k) {
      const Eigen::Vector2d seg = corners_[k + 1] - corners_[k];
      const double heading = std::atan2(seg.y(), seg.x());
      add_box(corners_[k], heading, lo_w, hi_w);
      add_box(corners_[k + 1], heading, lo_w, hi_w);
    }
  } else {
    // piece by piece between the waypoints passed: a translation at the piece's heading, whose
    // swept box is the union of the boxes at its two ends
    double a = u0;
    for (std::size_t guard = 0; guard < 2 * corners_.size() + 4; ++guard) {
      const double b = std::min(next_vertex_after(a), u1);
      const double heading = at_unfolded(0.5 * (a + b)).heading_rad;
      add_box(at_unfolded(a).p, heading, lo_w, hi_w);
      add_box(at_unfolded(b).p, heading, lo_w, hi_w);
      if (!(b < u1)) break;
      a = b;
    }
  }
  // the intersection is exact; the bounds only cull, so a margin for the rounding of the ends
  const Eigen::Vector3d pad = Eigen::Vector3d::Constant(1e-3) + 1e-6 * hi_w.cwiseAbs().cwiseMax(lo_w.cwiseAbs());
  lo_w -= pad;
  hi_w += pad;
}

std::vector<DynamicObject> make_dynamic_objects(const std::vector<DynamicObjectOptions>& options) {
  std::vector<DynamicObject> out;
  out.reserve(options.size());
  for (const auto& o : options) out.emplace_back(o);
  return out;
}

std::string dynamic_objects_csv(const std::vector<DynamicObject>& objects, double t_begin_s, double t_end_s,
                                double rate_hz) {
  std::string out = "t_s,id,kind,label,x_m,y_m,z_m,yaw_deg,vx_mps,vy_mps,size_x_m,size_y_m,size_z_m\n";
  char buf[384];
  const long n = static_cast<long>(std::floor((t_end_s - t_begin_s) * rate_hz + 1e-9));
  for (long k = 0; k <= n; ++k) {
    const double t = t_begin_s + static_cast<double>(k) / rate_hz;
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const DynamicObject& o = objects[i];
      const DynamicObjectPose p = o.pose_at(t);
      const Eigen::Vector3d& sz = o.options().size_m;
      std::string label = o.options().label;  // free text: keep the columns
      std::replace(label.begin(), label.end(), ',', ';');
      std::snprintf(buf, sizeof buf, "%.4f,%zu,%s,%s,%.4f,%.4f,%.4f,%.3f,%.4f,%.4f,%.3f,%.3f,%.3f\n", t, i,
                    o.options().kind.c_str(), label.c_str(), p.p_w_m.x(), p.p_w_m.y(), p.p_w_m.z(),
                    p.yaw_rad * 180.0 / kPi, p.v_w_mps.x(), p.v_w_mps.y(), sz.x(),
                    o.shape() == DynamicObject::Shape::Box ? sz.y() : sz.x(), sz.z());
      out += buf;
    }
  }
  return out;
}

}  // namespace winta::sim

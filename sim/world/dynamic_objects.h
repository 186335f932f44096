#pragma once
// Moving objects of the world (issue 18 part 5): cars and trucks (boxes) and pedestrians
// (vertical cylinders) travelling a piecewise-linear path at constant speed, back and forth or
// round a closed loop, in the world frame w (ENU) the route uses.
//
// Only the sensors see them: they are not part of the MuJoCo physics, so they never collide with
// the ego vehicle, with each other or with static geometry, and nothing makes them stop. Between
// two waypoints an object translates with its yaw fixed along the segment (+ yaw_deg); at a
// waypoint (and at a ping-pong turn) the yaw changes instantly.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace winta::sim {

struct DynamicObjectOptions {
  std::string kind = "box";  // "box" (car, truck) | "cylinder" (pedestrian), default box
  // box: length (along its x = direction of travel), width, height; cylinder: diameter, unused,
  // height [m]; default a car 4.5 x 1.8 x 1.5
  Eigen::Vector3d size_m = Eigen::Vector3d(4.5, 1.8, 1.5);
  std::vector<Eigen::Vector2d> waypoints;  // path corners, x east, y north [m]; one = parked there
  double speed_mps = 0.0;       // constant speed along the path [m/s], default 0 (stands at start_offset_m)
  double start_offset_m = 0.0;  // arc length along the path at t = 0 [m], default 0
  std::string mode = "ping_pong";  // "ping_pong": there and back along the open polyline;
                                   // "loop": round the closed polygon (last waypoint back to the first)
  double yaw_deg = 0.0;  // body yaw relative to the direction of travel (one waypoint: CCW from east) [deg]
  double z_m = 0.0;      // height of the object's bottom above z = 0 [m], default 0 (on the ground)
  std::string label;     // free text ("car", "truck", "pedestrian", ...)

  // Every bad field, each message starting with `at` (e.g. "world.dynamic_objects[3]").
  std::vector<std::string> validate(const std::string& at) const;
};

// world.dynamic_objects_random: a crowd generated per run (sim/world/dynamic_crowd.h).
struct DynamicCrowdOptions {
  int count = 0;                          // objects drawn per run, default 0 (none)
  double pedestrian_fraction = 0.3;       // probability that an object is a pedestrian [-], default 0.3
  double truck_fraction = 0.1;            // probability that a vehicle is a truck [-], default 0.1
  double vehicle_speed_min_mps = 2.0;     // vehicle speed drawn uniformly in [min, max] [m/s], default 2..10
  double vehicle_speed_max_mps = 10.0;
  double pedestrian_speed_min_mps = 0.8;  // pedestrian speed drawn uniformly in [min, max] [m/s], default 0.8..1.6
  double pedestrian_speed_max_mps = 1.6;

  std::vector<std::string> validate() const;  // names every bad field ("world.dynamic_objects_random.count ...")
};

// Where an object is at one time.
struct DynamicObjectPose {
  Eigen::Vector3d p_w_m = Eigen::Vector3d::Zero();  // centre of the object in w [m]
  double yaw_rad = 0.0;                             // its x axis, CCW from east [rad]
  Eigen::Vector2d v_w_mps = Eigen::Vector2d::Zero();  // horizontal velocity in w [m/s]
};

class DynamicObject {
 public:
  enum class Shape { Box, Cylinder };

  // Throws std::invalid_argument when options.validate() is not empty.
  explicit DynamicObject(const DynamicObjectOptions& options);

  // Pose at time t_s (the run's clock, the truth's t) [s].
  DynamicObjectPose pose_at(double t_s) const;
  // Axis-aligned box in w holding the object at every time of [t0_s, t1_s]: the union of its
  // boxes at t0, t1 and at every waypoint passed in between (with the yaw before and after), which
  // holds the whole sweep because between waypoints the object only translates.
  void bounds(double t0_s, double t1_s, Eigen::Vector3d& lo_w, Eigen::Vector3d& hi_w) const;
  // True when the object passes no waypoint or turn during [t0_s, t1_s]: then, for t and t_ref in
  // there, its pose at t is pose_at(t_ref) moved by v_w_mps (t - t_ref) at the same yaw (up to
  // rounding), which a sweep caster uses to spare a path lookup per ray.
  bool moves_linearly(double t0_s, double t1_s) const;

  Shape shape() const { return shape_; }
  const Eigen::Vector3d& half_size_m() const { return half_size_; }  // box half extents; cylinder (r, r, h/2)
  const DynamicObjectOptions& options() const { return options_; }
  double path_length_m() const { return length_; }  // loop: including the closing segment

 private:
  struct PathPoint {
    Eigen::Vector2d p;
    double heading_rad;  // direction of travel
    Eigen::Vector2d dir;  // unit direction of travel (zero when parked)
  };
  double unfolded_arc(double t_s) const { return options_.start_offset_m + options_.speed_mps * t_s; }
  PathPoint at_unfolded(double u) const;      // position and travel direction at unfolded arc length u
  double next_vertex_after(double u) const;   // the next unfolded arc length > u at a waypoint or turn
  void add_box(const Eigen::Vector2d& p, double heading_rad, Eigen::Vector3d& lo, Eigen::Vector3d& hi) const;

  DynamicObjectOptions options_;
  Shape shape_ = Shape::Box;
  Eigen::Vector3d half_size_ = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector2d> corners_;  // loop: the first waypoint repeated at the end
  std::vector<double> cum_m_;             // arc length at each corner, cum_m_[0] = 0
  double length_ = 0.0;
  bool loop_ = false;
};

std::vector<DynamicObject> make_dynamic_objects(const std::vector<DynamicObjectOptions>& options);

// The objects' truth as CSV, one row per object and time t_begin_s + k / rate_hz up to t_end_s:
// t_s,id,kind,label,x_m,y_m,z_m,yaw_deg,vx_mps,vy_mps,size_x_m,size_y_m,size_z_m (centre in w, ENU).
std::string dynamic_objects_csv(const std::vector<DynamicObject>& objects, double t_begin_s, double t_end_s,
                                double rate_hz);

}  // namespace winta::sim

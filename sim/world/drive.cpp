#include "sim/world/drive.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "core/rotation.h"

namespace winta::sim {
namespace {

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// Pose of the vehicle body (FLU) in the MuJoCo world (ENU), read from the free joint's qpos:
// after mj_step, qpos is the new state (xpos/xquat still describe the previous one).
struct BodyPose {
  Eigen::Vector3d p_w_m;
  Eigen::Matrix3d R_w_v;
};

BodyPose body_pose(const mjData* d, int qadr) {
  const mjtNum* q = d->qpos + qadr;
  BodyPose b;
  b.p_w_m = Eigen::Vector3d(q[0], q[1], q[2]);
  b.R_w_v = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  return b;
}

VehiclePlanarState planar_state(const mjData* d, const VehicleIds& ids) {
  const BodyPose b = body_pose(d, ids.root_qpos_adr);
  const mjtNum* v = d->qvel + ids.root_dof_adr;
  const Eigen::Vector3d v_w(v[0], v[1], v[2]);
  const Eigen::Vector3d w_v(v[3], v[4], v[5]);  // free-joint angular velocity is in the body frame
  VehiclePlanarState s;
  s.p_w_m = b.p_w_m.head<2>();
  s.yaw_rad = std::atan2(b.R_w_v(1, 0), b.R_w_v(0, 0));
  s.speed_mps = (b.R_w_v.transpose() * v_w).x();
  s.yaw_rate_rad_s = (b.R_w_v * w_v).z();
  s.wheel_rate_left_rad_s = d->qvel[ids.dof_wheel_left];
  s.wheel_rate_right_rad_s = d->qvel[ids.dof_wheel_right];
  return s;
}

void apply(mjData* d, const VehicleIds& ids, const ActuatorCommand& c) {
  if (ids.act_steer_left >= 0) d->ctrl[ids.act_steer_left] = c.steer_left_rad;
  if (ids.act_steer_right >= 0) d->ctrl[ids.act_steer_right] = c.steer_right_rad;
  d->ctrl[ids.act_drive_left] = c.torque_left_nm;
  d->ctrl[ids.act_drive_right] = c.torque_right_nm;
}

double max_vehicle_rate(const mjModel* m, const mjData* d) {
  double r = 0.0;
  for (int i = 0; i < m->nv; ++i) r = std::max(r, std::abs(d->qvel[i]));
  return r;
}

}  // namespace

DriveResult drive(const SimModel& sim, const RouteOptions& route_options, double duration_s,
                  std::uint64_t run_seed, const DriveOptions& options) {
  (void)run_seed;  // reserved for randomised vehicle parameters (RandomStream::Vehicle)
  if (!(duration_s > 0.0)) throw std::runtime_error("drive: duration_s must be > 0");
  const std::vector<std::string> problems = sim.check_route(route_options);
  if (!problems.empty()) {
    std::string all = "route cannot be driven:";
    for (const std::string& p : problems) all += " " + p + ";";
    throw std::runtime_error(all);
  }
  const mjModel* m = sim.physics_model();
  const VehicleIds& ids = sim.ids();
  const double dt = m->opt.timestep;
  DriveResult out;
  out.mounting = sim.mounting();
  out.route = make_route(sim.layout(), route_options);
  const ControllerOptions copt =
      options.use_default_controller ? default_controller_options(sim.vehicle().type) : options.controller;
  RouteController controller(out.route, route_options, sim.geometry(), copt);

  std::unique_ptr<mjData, DataDeleter> data(mj_makeData(m));
  mjData* d = data.get();
  // start pose: vehicle origin on the first route point, heading along the route, dropped from
  // the model's initial height (wheels 2 cm above the ground)
  const Eigen::Vector2d p0 = out.route.points_w_m.front();
  const double yaw0 = out.route.start_heading_rad;
  mjtNum* q = d->qpos + ids.root_qpos_adr;
  q[0] = p0.x();
  q[1] = p0.y();
  q[3] = std::cos(0.5 * yaw0);
  q[4] = 0.0;
  q[5] = 0.0;
  q[6] = std::sin(0.5 * yaw0);
  mj_forward(m, d);

  // settle on the wheels with the brake on until every DOF is at rest
  int settle_steps = 0;
  const int settle_min = static_cast<int>(std::ceil(options.settle_min_s / dt));
  const int settle_max = static_cast<int>(std::ceil(options.settle_max_s / dt));
  while (settle_steps < settle_max) {
    ActuatorCommand c;
    const VehiclePlanarState st = planar_state(d, ids);
    c.torque_left_nm = -copt.brake_gain_nms * st.wheel_rate_left_rad_s;
    c.torque_right_nm = -copt.brake_gain_nms * st.wheel_rate_right_rad_s;
    apply(d, ids, c);
    mj_step(m, d);
    ++settle_steps;
    if (settle_steps >= settle_min && max_vehicle_rate(m, d) < options.settle_rest_mps) break;
  }
  out.settle_time_s = settle_steps * dt;

  // IMU pose from the body pose: p_w_imu = p_w_v + R_w_v p_v_imu, R_n_b = C R_w_v C' R_v_b
  const Eigen::Vector3d p_vflu_imu = flu_from_frd(sim.vehicle().p_v_imu_m);
  const Eigen::Matrix3d R_vfrd_b = R_v_b(sim.vehicle());
  const long n_steps = std::lround(duration_s / dt);
  std::vector<Eigen::Vector3d> p_n;   // index i holds step k = i - 1 (k = -1 .. N+2)
  std::vector<Eigen::Quaterniond> q_nb;
  p_n.reserve(static_cast<std::size_t>(n_steps) + 4);
  q_nb.reserve(static_cast<std::size_t>(n_steps) + 4);
  auto record = [&]() {
    const BodyPose b = body_pose(d, ids.root_qpos_adr);
    p_n.push_back(ned_from_enu(b.p_w_m + b.R_w_v * p_vflu_imu));
    Eigen::Quaterniond qq(R_ned_frd_from_R_enu_flu(b.R_w_v) * R_vfrd_b);
    qq.normalize();
    // keep the quaternion hemisphere continuous (no sign flips in the stored truth)
    if (!q_nb.empty() && q_nb.back().coeffs().dot(qq.coeffs()) < 0.0) qq.coeffs() = -qq.coeffs();
    q_nb.push_back(qq);
  };

  // the step just before the clock start provides p_{-1} for the central difference
  record();
  {
    const VehiclePlanarState st = planar_state(d, ids);
    ActuatorCommand c;
    c.torque_left_nm = -copt.brake_gain_nms * st.wheel_rate_left_rad_s;
    c.torque_right_nm = -copt.brake_gain_nms * st.wheel_rate_right_rad_s;
    apply(d, ids, c);
    mj_step(m, d);
  }
  double xt_sum2 = 0.0, xt_max = 0.0;
  long xt_count = 0;
  for (long k = 0; k <= n_steps + 2; ++k) {
    const double t = k * dt;
    record();  // state at t_k
    const VehiclePlanarState st = planar_state(d, ids);
    const ActuatorCommand c = controller.update(t, dt, st);
    if (k <= n_steps && t >= route_options.static_start_s && !out.route.is_static && !controller.finished()) {
      const double e = std::abs(controller.tracker().cross_track_m());
      xt_max = std::max(xt_max, e);
      xt_sum2 += e * e;
      ++xt_count;
    }
    apply(d, ids, c);
    mj_step(m, d);
    if (!std::isfinite(d->qpos[ids.root_qpos_adr]) || d->warning[mjWARN_BADQACC].number > 0)
      throw std::runtime_error("drive: MuJoCo simulation became unstable at t = " + std::to_string(t) + " s");
  }
  out.route_finished = controller.finished();
  out.cross_track_max_m = xt_max;
  out.cross_track_rms_m = xt_count > 0 ? std::sqrt(xt_sum2 / xt_count) : 0.0;

  // derived quantities with the documented time semantics; index i = k + 1
  const auto N = static_cast<std::size_t>(n_steps);
  std::vector<Eigen::Vector3d> v(N + 2);
  for (std::size_t k = 0; k <= N + 1; ++k) v[k] = (p_n[k + 2] - p_n[k]) / (2.0 * dt);
  out.truth.samples.resize(N + 1);
  for (std::size_t k = 0; k <= N; ++k) {
    winta::TruthSample& s = out.truth.samples[k];
    s.t_s = static_cast<double>(k) * dt;
    s.p_n_m = p_n[k + 1];
    s.q_n_b = q_nb[k + 1];
    s.v_n_mps = v[k];
    s.a_n_mps2 = (v[k + 1] - v[k]) / dt;
    s.omega_nb_b_rad_s = so3_log(q_nb[k + 1].conjugate() * q_nb[k + 2]) / dt;
    if (out.motion_onset_s < 0.0 && s.v_n_mps.norm() > 0.05) out.motion_onset_s = s.t_s;
    if (k > 0) out.distance_m += (s.p_n_m - out.truth.samples[k - 1].p_n_m).norm();
  }
  return out;
}

}  // namespace winta::sim

#include "estimator/lio/lidar_inertial_odometry.h"
#include "estimator/lio/thread_cpu_clock.h"

#include <chrono>
#include <stdexcept>
#include <string>

#include "estimator/lio/scan_deskew.h"

namespace winta::est {

namespace {
using Clock = ThreadCpuClock;  // CPU time of this thread (see thread_cpu_clock.h)
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

const LioOptions& checked(const LioOptions& o) {
  const auto bad = o.validate();
  if (!bad.empty()) {
    std::string msg = "LioOptions invalid:";
    for (const auto& b : bad) msg += " " + b + ";";
    throw std::runtime_error(msg);
  }
  return o;
}

VoxelMapOptions map_options(const LioOptions& o) {
  VoxelMapOptions m;
  m.voxel_m = o.map_voxel_m;
  m.max_points_per_voxel = o.map_max_points_per_voxel;
  m.min_point_spacing_m = o.map_min_point_spacing_m;
  m.neighbours = o.neighbour_voxels;
  m.plane_min_points = o.voxel_plane_min_points;
  m.plane_threshold_m = o.voxel_plane_threshold_m;
  m.plane_min_extent_m = o.plane_min_extent_m;
  return m;
}
}  // namespace

LidarInertialOdometry::LidarInertialOdometry(const LioOptions& options, const Mounting& mounting)
    : opt_(checked(options)), mounting_(mounting), init_(opt_), map_(map_options(opt_)) {}

void LidarInertialOdometry::add_imu(const ImuSample& s) {
  if (!(s.t_s > t_last_imu_s_) || !(s.dt_s > 0) || !s.dtheta_b_rad.allFinite() || !s.dvel_b_mps.allFinite()) return;
  t_last_imu_s_ = s.t_s;
  if (!initialized_) {
    if (const auto r = init_.add(s)) {
      initialize(*r);
      // The sample that revealed motion (if any) lies after the static window: keep it.
      if (s.t_s > x_.t_s) imu_.push_back(s);
    }
    return;
  }
  imu_.push_back(s);
}

void LidarInertialOdometry::initialize(const StaticInitResult& r) {
  x_ = LioState{};
  x_.t_s = r.t_s;
  x_.R_l_b = r.R_l_b;
  x_.bg_rad_s = r.gyro_bias_rad_s;
  x_.g_l_mps2 = Eigen::Vector3d(0.0, 0.0, r.gravity_mps2);
  x_.P.setZero();
  // Yaw and position are 0 by definition of l; a tiny variance keeps P invertible.
  x_.P.diagonal().segment<3>(kRot) << opt_.init_sigma_rot_rad * opt_.init_sigma_rot_rad,
      opt_.init_sigma_rot_rad * opt_.init_sigma_rot_rad, 1e-8;
  x_.P.diagonal().segment<3>(kPos).setConstant(1e-8);
  x_.P.diagonal().segment<3>(kVel).setConstant(opt_.init_sigma_vel_mps * opt_.init_sigma_vel_mps);
  x_.P.diagonal().segment<3>(kBg).setConstant(opt_.init_sigma_gyro_bias_rad_s * opt_.init_sigma_gyro_bias_rad_s);
  x_.P.diagonal().segment<3>(kBa).setConstant(opt_.init_sigma_accel_bias_mps2 * opt_.init_sigma_accel_bias_mps2);
  last_imu_used_ = ImuSample{};
  last_imu_used_.t_s = r.t_s;
  last_imu_used_.dt_s = 0.01;
  // A static sample (bias only, zero motion) bridges any gap before the next measured sample.
  last_imu_used_.dtheta_b_rad = r.gyro_bias_rad_s * last_imu_used_.dt_s;
  last_imu_used_.dvel_b_mps = -r.R_l_b.transpose() * x_.g_l_mps2 * last_imu_used_.dt_s;
  p_last_prune_l_m_.setZero();
  initialized_ = true;
}

std::optional<OdometrySample> LidarInertialOdometry::add_scan(const LidarScan& scan) {
  if (!initialized_ || !(scan.t_end_s > x_.t_s)) return std::nullopt;

  auto t0 = Clock::now();
  nodes_.clear();
  propagate_to(opt_, scan.t_end_s, &imu_, &x_, &nodes_, &last_imu_used_);
  timings_.propagate_s += seconds_since(t0);

  t0 = Clock::now();
  DeskewInput din;
  din.min_range_m = opt_.min_range_m;
  din.max_range_m = opt_.max_range_m;
  din.point_stride = opt_.point_stride;
  const std::vector<Eigen::Vector3f> deskewed = deskew_scan(scan, mounting_, nodes_, x_.R_l_b, x_.p_l_m, din);
  timings_.deskew_s += seconds_since(t0);

  t0 = Clock::now();
  downsampler_.run(deskewed, static_cast<float>(opt_.scan_voxel_m), opt_.downsample_mode, &points_b_);
  const std::vector<Eigen::Vector3f>& points_b = points_b_;
  timings_.downsample_s += seconds_since(t0);
  timings_.raw_points += deskewed.size();
  timings_.used_points += points_b.size();

  UpdateReport rep;
  if (map_.empty()) {
    // First scan: it becomes the map; the pose stays the levelled start pose.
    rep.degenerate = false;
  } else {
    // Thin evenly (the downsampled order is spatially mixed) to bound the registration cost.
    const std::size_t cap = static_cast<std::size_t>(opt_.max_registration_points);
    if (cap > 0 && points_b.size() > cap) {
      std::vector<Eigen::Vector3f> thin;
      thin.reserve(cap);
      for (std::size_t i = 0; i < cap; ++i) thin.push_back(points_b[i * points_b.size() / cap]);
      rep = iterated_update(opt_, map_, thin, &x_, &timings_);
    } else {
      rep = iterated_update(opt_, map_, points_b, &x_, &timings_);
    }
  }
  last_update_ = rep;

  t0 = Clock::now();
  std::vector<Eigen::Vector3f> points_l(points_b.size());
  const Eigen::Matrix3f R = x_.R_l_b.cast<float>();
  const Eigen::Vector3f p = x_.p_l_m.cast<float>();
  for (std::size_t i = 0; i < points_b.size(); ++i) points_l[i] = R * points_b[i] + p;
  map_.insert(points_l);
  if ((x_.p_l_m - p_last_prune_l_m_).norm() > opt_.map_prune_travel_m) {
    map_.remove_far(p, static_cast<float>(opt_.map_radius_m));
    p_last_prune_l_m_ = x_.p_l_m;
  }
  timings_.map_update_s += seconds_since(t0);
  ++timings_.scans;
  return make_output(rep);
}

OdometrySample LidarInertialOdometry::make_output(const UpdateReport& rep) const {
  OdometrySample o;
  o.t_s = x_.t_s;
  o.p_l_m = x_.p_l_m;
  o.q_l_b = Eigen::Quaterniond(x_.R_l_b).normalized();
  o.v_l_mps = x_.v_l_mps;
  // Rotation error is a body-frame perturbation in the filter; report it as a small angle in l.
  Eigen::Matrix<double, 6, 6> J = Eigen::Matrix<double, 6, 6>::Identity();
  J.topLeftCorner<3, 3>() = x_.R_l_b;
  o.cov_pose = J * x_.P.topLeftCorner<6, 6>() * J.transpose();
  o.cov_vel_l = x_.P.block<3, 3>(kVel, kVel);  // dv is already in l
  o.degeneracy_min_eig = rep.min_eig_translation;
  o.degenerate = rep.degenerate;
  return o;
}

}  // namespace winta::est

#include "estimator/lio/lidar_inertial_odometry.h"
#include "estimator/lio/thread_cpu_clock.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "estimator/lio/gravity_levelling.h"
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

// Upper quantile of chi-square(k) at tail probability alpha, Wilson-Hilferty (within ~1 % for k >= 3).
double chi_square_quantile(int k, double alpha) {
  // z of the standard normal at 1 - alpha, by bisection on the complementary error function
  double lo = 0.0, hi = 10.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(mid / std::sqrt(2.0)) > alpha ? lo : hi) = mid;
  }
  const double z = 0.5 * (lo + hi), a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + z * std::sqrt(a), 3);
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
  // At an assumed standstill the velocity is 0 and the levelling errs only by the accelerometer
  // bias (tilt ~ b_a / g, which the b_a prior already carries): the gravity direction is given the
  // same sigma. After motion was seen, velocity and levelling are guesses (static_initializer.h).
  const double s_ba = opt_.init_sigma_accel_bias_mps2;
  x_.P.diagonal().segment<3>(kBg).setConstant(opt_.init_sigma_gyro_bias_rad_s * opt_.init_sigma_gyro_bias_rad_s);
  x_.P.diagonal().segment<3>(kBa).setConstant(s_ba * s_ba);
  set_motion_priors(r.standstill_assumed ? opt_.init_sigma_vel_mps : opt_.init_moving_sigma_vel_mps,
                    r.standstill_assumed ? s_ba : r.gravity_mps2 * std::tan(opt_.init_moving_sigma_gravity_tilt_rad));
  standstill_checks_left_ = r.standstill_assumed ? opt_.standstill_check_scans : 0;
  hypothesis_p_l_m_ = x_.p_l_m;
  hypothesis_v_l_mps_.setZero();
  hypothesis_t0_s_ = r.t_s;
  settling_ = !r.standstill_assumed && opt_.settle_scans > 0;
  settled_scans_ = 0;
  last_imu_used_ = ImuSample{};
  last_imu_used_.t_s = r.t_s;
  last_imu_used_.dt_s = 0.01;
  // A static sample (bias only, zero motion) bridges any gap before the next measured sample.
  last_imu_used_.dtheta_b_rad = r.gyro_bias_rad_s * last_imu_used_.dt_s;
  last_imu_used_.dvel_b_mps = -r.R_l_b.transpose() * x_.g_l_mps2 * last_imu_used_.dt_s;
  p_last_prune_l_m_.setZero();
  initialized_ = true;
}

void LidarInertialOdometry::set_motion_priors(double sigma_vel_mps, double sigma_gravity_horizontal_mps2) {
  // Velocity and gravity made independent of the rest with these sigmas; gravity's norm keeps the
  // accelerometer bias's sigma.
  const int blocks[] = {kVel, kGrav};
  for (int b : blocks) {
    x_.P.block<3, kStateDim>(b, 0).setZero();
    x_.P.block<kStateDim, 3>(0, b).setZero();
  }
  const double s_ba = opt_.init_sigma_accel_bias_mps2;
  x_.P.diagonal().segment<3>(kVel).setConstant(sigma_vel_mps * sigma_vel_mps);
  x_.P.diagonal().segment<3>(kGrav) << sigma_gravity_horizontal_mps2 * sigma_gravity_horizontal_mps2,
      sigma_gravity_horizontal_mps2 * sigma_gravity_horizontal_mps2, s_ba * s_ba;
}

// The first registrations after an assumed standstill test it. Under the hypothesis the vehicle was
// at rest at the initialization, so its position since then is what the IMU alone predicts from
// v = 0 (the standstill hypothesis, advanced by the IMU part of every prediction and never
// corrected); a vehicle that was already moving at a constant velocity or acceleration the IMU could
// not see is displaced from it by v0 t + a t^2 / 2. Each check compares the registered position with
// the hypothesis: chi-square with 3 dof under the registration's covariance plus the hypothesis's own
// (the initial velocity sigma times t, the accelerometer bias sigma times t^2 / 2); beyond its
// (1 - standstill_check_alpha / checks) quantile (Bonferroni over the checks) and 2 cm, the
// standstill is refuted. Not the correction against the filter's prediction: each update teaches the
// filter some of the velocity, so those corrections shrink while the vehicle keeps moving (street02
// moving run 58: 4.0, 3.4, 2.7, 3.0, 2.2 cm whose summed NIS stayed just below the quantile at every
// check, 43.3 < 44.6 at the fifth, while the robot had moved 0.3 m; the standstill stood, and the LIO
// kept half the 2.8 deg tilt of the levelling over the start's 0.48 m/s^2, 2.5 % vertical drift).
// Not the displacement from the map origin either: a true standstill that ends within the checks
// moves, and the IMU sees it.
void LidarInertialOdometry::advance_standstill_hypothesis(const LioState& before, const LioState& predicted) {
  const double dt = predicted.t_s - before.t_s;
  const Eigen::Vector3d dv_imu = predicted.v_l_mps - before.v_l_mps;
  const Eigen::Vector3d dp_imu = predicted.p_l_m - before.p_l_m - before.v_l_mps * dt;
  hypothesis_p_l_m_ += hypothesis_v_l_mps_ * dt + dp_imu;
  hypothesis_v_l_mps_ += dv_imu;
}

bool LidarInertialOdometry::check_standstill() {
  if (standstill_checks_left_ <= 0) return false;
  --standstill_checks_left_;
  const Eigen::Vector3d d = x_.p_l_m - hypothesis_p_l_m_;
  const double t = x_.t_s - hypothesis_t0_s_;
  const double s_v = opt_.init_sigma_vel_mps * t, s_a = 0.5 * opt_.init_sigma_accel_bias_mps2 * t * t;
  const Eigen::Matrix3d S = x_.P.block<3, 3>(kPos, kPos) + (s_v * s_v + s_a * s_a) * Eigen::Matrix3d::Identity();
  const double nis = d.dot(S.ldlt().solve(d));
  const double alpha = opt_.standstill_check_alpha / std::max(1, opt_.standstill_check_scans);
  if (d.norm() < 0.02 || nis < chi_square_quantile(3, alpha)) return false;
  standstill_checks_left_ = 0;
  standstill_refuted_ = true;
  settling_ = opt_.settle_scans > 0;
  settled_scans_ = 0;
  return true;
}

// While settling, a registration whose pose correction (rotation and position) is consistent with
// the prior's covariance counts towards settle_scans; an inconsistent one starts the count again. Degenerate
// scans neither count nor reset (their correction says little either way).
void LidarInertialOdometry::update_settling(const LioState& prior) {
  if (!settling_) return;
  const Eigen::Matrix<double, 6, 1> d = boxminus(x_, prior).head<6>();
  const double nis = d.dot(prior.P.topLeftCorner<6, 6>().ldlt().solve(d));
  settled_scans_ = nis < chi_square_quantile(6, opt_.settle_alpha) ? settled_scans_ + 1 : 0;
  if (settled_scans_ >= opt_.settle_scans) settling_ = false;
}

const std::vector<Eigen::Vector3f>& LidarInertialOdometry::deskew_and_downsample(const LidarScan& scan,
                                                                                 const NodeEndState& end) {
  auto t0 = Clock::now();
  DeskewInput din;
  din.min_range_m = opt_.min_range_m;
  din.max_range_m = opt_.max_range_m;
  din.point_stride = opt_.point_stride;
  const std::vector<Eigen::Vector3f> deskewed = deskew_scan(scan, mounting_, nodes_, end.R_l_b, end.p_l_m, din);
  timings_.deskew_s += seconds_since(t0);

  t0 = Clock::now();
  downsampler_.run(deskewed, static_cast<float>(opt_.scan_voxel_m), opt_.downsample_mode, &points_b_);
  timings_.downsample_s += seconds_since(t0);
  timings_.raw_points += deskewed.size();
  timings_.used_points += points_b_.size();
  return points_b_;
}

// x_ = prior updated with the scan, deskewed again while the update moves the velocity enough to
// matter (lio_options.h, deskew_max_passes). nodes_ end up describing the final deskew.
UpdateReport LidarInertialOdometry::register_scan(const LidarScan& scan, const LioState& prior) {
  NodeEndState end{prior.R_l_b, prior.p_l_m, prior.v_l_mps};
  for (int pass = 1;; ++pass) {
    const std::vector<Eigen::Vector3f>& points_b = deskew_and_downsample(scan, end);
    x_ = prior;
    UpdateReport rep;
    if (map_.empty()) return rep;  // first scan: it becomes the map; the pose stays the start pose
    // Thin evenly (the downsampled order is spatially mixed) to bound the registration cost.
    const std::size_t cap = static_cast<std::size_t>(opt_.max_registration_points);
    if (cap > 0 && points_b.size() > cap) {
      thinned_.resize(cap);
      for (std::size_t i = 0; i < cap; ++i) thinned_[i] = points_b[i * points_b.size() / cap];
      rep = iterated_update(opt_, map_, thinned_, &x_, &timings_);
    } else {
      rep = iterated_update(opt_, map_, points_b, &x_, &timings_);
    }
    const NodeEndState post{x_.R_l_b, x_.p_l_m, x_.v_l_mps};
    const Eigen::Vector3d dv = post.v_l_mps - post.R_l_b * end.R_l_b.transpose() * end.v_l_mps;
    if (pass >= opt_.deskew_max_passes || dv.norm() * (scan.t_end_s - scan.t_start_s) < opt_.redeskew_min_shift_m)
      return rep;
    correct_nodes(&nodes_, scan.t_end_s, end, post);
    end = post;
  }
}

std::optional<OdometrySample> LidarInertialOdometry::add_scan(const LidarScan& scan) {
  if (!initialized_ || !(scan.t_end_s > x_.t_s)) return std::nullopt;

  auto t0 = Clock::now();
  nodes_.clear();
  const LioState before = x_;
  propagate_to(opt_, scan.t_end_s, &imu_, &x_, &nodes_, &last_imu_used_);
  timings_.propagate_s += seconds_since(t0);

  const LioState predicted = x_;
  if (standstill_checks_left_ > 0) advance_standstill_hypothesis(before, predicted);
  UpdateReport rep = register_scan(scan, predicted);
  const bool registered = !rep.degenerate && rep.iterations > 0;
  LioState prior_used = predicted;
  if (registered && check_standstill()) {
    // The scans so far were deskewed and registered at zero velocity while the vehicle moved. This
    // scan is registered again from its prediction redone with the velocity the registrations imply
    // since the last scan that fixed the position (degenerate scans between were left to the zero
    // velocity), with that velocity's sigma and the moving-start prior on gravity. The map keeps
    // the earlier sweeps (smeared by at most one sweep's travel at the start speed): rebuilt from
    // this scan alone, a narrow-FOV map left the next registrations degenerate, and letting the
    // registration find the velocity itself (a wide prior correlated with the position) let the
    // smeared map's errors through as velocity and lost more runs (results/moving_start/README.md).
    const Eigen::Vector3d p_registered = x_.p_l_m;
    x_ = predicted;
    x_.v_l_mps = (p_registered - p_last_position_fix_l_m_) / (x_.t_s - t_last_position_fix_s_);
    x_.p_l_m = p_registered;
    set_motion_priors(opt_.refuted_standstill_sigma_vel_mps,
                      x_.g_l_mps2.norm() * std::tan(opt_.init_moving_sigma_gravity_tilt_rad));
    prior_used = x_;
    rep = register_scan(scan, prior_used);
  } else if (registered) {
    update_settling(prior_used);
  }
  if (registered || map_.empty()) {  // the first scan defines the origin
    t_last_position_fix_s_ = x_.t_s;
    p_last_position_fix_l_m_ = x_.p_l_m;
  }
  last_update_ = rep;

  t0 = Clock::now();
  const std::vector<Eigen::Vector3f>& points_b = points_b_;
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
  // Reported in the level frame l' that the gravity estimate gives (gravity_levelling.h).
  const LevelledOutput lv = levelled_output(x_);
  OdometrySample o;
  o.t_s = x_.t_s;
  o.p_l_m = lv.p_lp_m;
  o.q_l_b = Eigen::Quaterniond(lv.R_lp_b).normalized();
  o.v_l_mps = lv.v_lp_mps;
  const Eigen::Matrix<double, 9, 9> cov = lv.J * x_.P * lv.J.transpose();
  o.cov_pose = cov.topLeftCorner<6, 6>();
  o.cov_vel_l = cov.bottomRightCorner<3, 3>();
  o.degeneracy_min_eig = rep.min_eig_translation;
  o.degenerate = rep.degenerate;
  o.settling = settling_;
  return o;
}

}  // namespace winta::est

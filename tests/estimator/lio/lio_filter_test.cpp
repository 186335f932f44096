// Static initialization, IMU propagation, deskew and the iterated point-to-plane update on the
// analytic worlds of synthetic_scene.h (known answers).
#include <gtest/gtest.h>

#include <deque>

#include "core/rotation.h"
#include "estimator/lio/imu_propagator.h"
#include "estimator/lio/iterated_update.h"
#include "estimator/lio/scan_deskew.h"
#include "estimator/lio/static_initializer.h"
#include "estimator/lio/voxel_downsample.h"
#include "synthetic_scene.h"

namespace winta::est {
namespace {

using winta::test::PlanarMotion;

TEST(StaticInitializer, LevelsTiltedBodyWithYawZeroAndTakesGyroBias) {
  const double roll = 3.0 * kDegToRad, pitch = -2.0 * kDegToRad, yaw = 40.0 * kDegToRad, g = 9.8;
  const Eigen::Matrix3d R_n_b = quat_from_euler(roll, pitch, yaw).toRotationMatrix();
  const Eigen::Vector3d bias(1e-3, -2e-3, 5e-4);
  LioOptions opt;
  StaticInitializer init(opt);
  std::optional<StaticInitResult> r;
  const double dt = 0.005;
  const Eigen::Vector3d f_b = -R_n_b.transpose() * Eigen::Vector3d(0, 0, g);
  for (int k = 1; k <= 400 && !r; ++k) {
    ImuSample s;
    s.t_s = k * dt;
    s.dt_s = dt;
    s.dtheta_b_rad = bias * dt;
    s.dvel_b_mps = f_b * dt;
    r = init.add(s);
  }
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->t_s, opt.init_static_duration_s, 1e-9);
  const Eigen::Vector3d e = euler_from_quat(Eigen::Quaterniond(r->R_l_b));
  EXPECT_NEAR(e(0), roll, 1e-9);
  EXPECT_NEAR(e(1), pitch, 1e-9);
  EXPECT_NEAR(e(2), 0.0, 1e-12);
  EXPECT_NEAR((r->gyro_bias_rad_s - bias).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r->gravity_mps2, g, 1e-9);
  // Specific force rotated into l is straight up (gravity straight down): l is level.
  EXPECT_NEAR((r->R_l_b * f_b - Eigen::Vector3d(0, 0, -g)).norm(), 0.0, 1e-9);
}

TEST(StaticInitializer, MotionBeforeMinimumRestartsThenShortWindowIsAccepted) {
  LioOptions opt;  // min 0.3 s, full 1.0 s
  StaticInitializer init(opt);
  const double dt = 0.01;
  auto still = [&](int k) {
    ImuSample s;
    s.t_s = k * dt;
    s.dt_s = dt;
    s.dvel_b_mps = Eigen::Vector3d(0, 0, -9.81 * dt);
    return s;
  };
  int k = 1;
  for (; k <= 10; ++k) EXPECT_FALSE(init.add(still(k)));  // 0.1 s still
  ImuSample turn = still(k++);
  turn.dtheta_b_rad = Eigen::Vector3d(0, 0, 0.2 * dt);     // 0.2 rad/s: motion
  EXPECT_FALSE(init.add(turn));                            // too short: window restarts
  for (int j = 0; j < 50; ++j, ++k) EXPECT_FALSE(init.add(still(k)));  // 0.5 s still
  ImuSample go = still(k);
  go.dvel_b_mps.x() = 3.0 * dt;                            // 3 m/s^2 forward
  const auto r = init.add(go);
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->duration_s, 0.5, 1e-9);
  EXPECT_NEAR(r->t_s, (k - 1) * dt, 1e-9);
}

// A start that accelerates from the first sample, so slowly (0.4 m/s^2 per second) that no single
// sample leaves the per-sample bound: the trend test sees it, and the start is not a standstill.
// A true standstill (same noise-free data without the ramp) is.
TEST(StaticInitializer, SlowRampFromTheFirstSampleIsNotTakenForAStandstill) {
  LioOptions opt;  // trend window 0.2 s: 4 sigma = 4 * sqrt(2 / 0.2) * 0.02 = 0.25 m/s^2
  const double dt = 0.005, jerk = 0.4;
  auto run = [&](double j) {
    StaticInitializer init(opt);
    for (int k = 1; k <= 400; ++k) {
      ImuSample s;
      s.t_s = k * dt;
      s.dt_s = dt;
      s.dvel_b_mps = Eigen::Vector3d(j * s.t_s, 0, -9.81) * dt;
      if (auto r = init.add(s)) return r;
    }
    return std::optional<StaticInitResult>{};
  };
  const auto ramp = run(jerk);
  ASSERT_TRUE(ramp.has_value());
  EXPECT_FALSE(ramp->standstill_assumed);
  // the per-sample test alone would pass it: f stays within j t / 2 = 0.2 m/s^2 of the mean for 1 s
  EXPECT_LT(0.5 * jerk * opt.init_static_duration_s, opt.init_accel_motion_mps2);
  const auto still = run(0.0);
  ASSERT_TRUE(still.has_value());
  EXPECT_TRUE(still->standstill_assumed);
  EXPECT_NEAR(still->duration_s, opt.init_static_duration_s, 1e-9);
}

// Truth at time t as a filter state (zero biases, exact gravity).
LioState truth_state(const PlanarMotion& m, double t) {
  LioState x;
  x.t_s = t;
  x.R_l_b = m.R_l_b(t);
  x.p_l_m = m.p_l_m(t);
  x.v_l_mps = m.v_l_mps(t);
  x.g_l_mps2 = Eigen::Vector3d(0, 0, 9.81);
  return x;
}

PlanarMotion turning_motion() {
  PlanarMotion m;
  m.t_move_s = 0.5;
  m.t_ramp_s = 2.0;
  m.v_max_mps = 8.0;
  m.curvature_1pm = 0.08;  // 0.64 rad/s at full speed
  m.t_table_end_s = 10.0;
  m.build_table();
  return m;
}

TEST(ImuPropagation, FollowsAnalyticMotionWithExactIncrements) {
  const PlanarMotion m = turning_motion();
  LioOptions opt;
  LioState x = truth_state(m, 0.0);
  std::deque<ImuSample> buf;
  for (const auto& s : winta::test::imu_stream(m, 6.0, 200.0)) buf.push_back(s);
  ImuSample last;
  propagate_to(opt, 5.0025, &buf, &x, nullptr, &last);  // ends inside a sample: split
  EXPECT_NEAR(x.t_s, 5.0025, 1e-9);
  EXPECT_LT((x.p_l_m - m.p_l_m(5.0025)).norm(), 0.02);  // 26 m travelled, second-order integration
  EXPECT_LT(so3_log(Eigen::Quaterniond(m.R_l_b(5.0025).transpose() * x.R_l_b)).norm(), 1e-9);
  EXPECT_LT((x.v_l_mps - m.v_l_mps(5.0025)).norm(), 5e-3);
  EXPECT_TRUE(x.P.allFinite());
}

// One sweep of the room at t0 of the turning drive and its IMU propagation from the truth at t0.
struct PropagatedSweep {
  LidarScan scan;
  LioState x;  // at the scan end
  std::vector<ImuPoseNode> nodes;
};
PropagatedSweep propagated_sweep(const PlanarMotion& m, const winta::test::BoxWorld& world, const Mounting& mt,
                                 double t0) {
  PropagatedSweep p;
  p.scan = winta::test::synth_scan(world, winta::test::SpinningLidar{}, mt, m, t0, 1);
  p.x = truth_state(m, t0);
  std::deque<ImuSample> buf;
  for (const auto& s : winta::test::imu_stream(m, 4.0, 200.0)) buf.push_back(s);
  ImuSample last;
  propagate_to(LioOptions{}, p.scan.t_end_s, &buf, &p.x, &p.nodes, &last);
  return p;
}

TEST(ScanDeskew, RestoresStaticGeometryOfMovingTurningScan) {
  const PlanarMotion m = turning_motion();
  const auto world = winta::test::structured_room();
  const Mounting mt = winta::test::test_mounting();
  const double t0 = 3.0;  // full speed 8 m/s, 0.64 rad/s: 0.8 m and 3.7 deg within the sweep
  const PropagatedSweep sw = propagated_sweep(m, world, mt, t0);
  const LidarScan& scan = sw.scan;
  const LioState& x = sw.x;
  const auto hits = winta::test::synth_scan_hits_l(world, winta::test::SpinningLidar{}, mt, m, t0);
  ASSERT_EQ(scan.points.size(), hits.size());
  ASSERT_GT(hits.size(), 5000u);
  ASSERT_GE(sw.nodes.size(), 20u);
  DeskewInput din;
  din.min_range_m = 0.0;
  const auto q_end = deskew_scan(scan, mt, sw.nodes, x.R_l_b, x.p_l_m, din);
  ASSERT_EQ(q_end.size(), hits.size());
  double max_err = 0, max_raw = 0;
  const Eigen::Matrix3d R_b_L = mt.q_b_lidar.toRotationMatrix();
  for (std::size_t i = 0; i < hits.size(); ++i) {
    const Eigen::Vector3d p = x.R_l_b * q_end[i].cast<double>() + x.p_l_m;
    max_err = std::max(max_err, (p - hits[i]).norm());
    // Without deskew: the raw point taken as if measured at the scan end.
    const Eigen::Vector3d raw(scan.points[i].x_m, scan.points[i].y_m, scan.points[i].z_m);
    const Eigen::Vector3d p_raw = x.R_l_b * (R_b_L * raw + mt.p_b_lidar_m) + x.p_l_m;
    max_raw = std::max(max_raw, (p_raw - hits[i]).norm());
  }
  EXPECT_LT(max_err, 3e-3);  // float arithmetic at ranges up to 60 m + position integration
  EXPECT_GT(max_raw, 0.8);   // the distortion the deskew removed
}

// A second deskew after an update (LidarInertialOdometry::register_scan): nodes moved onto a
// corrected end state. A rigid correction of the end pose leaves the deskewed points where they
// were; a velocity correction dv moves the point measured at t by -R_end^T dv (t_end - t).
TEST(ScanDeskew, CorrectedNodesMoveEachPointByTheVelocityCorrectionTimesItsAge) {
  const Mounting mt = winta::test::test_mounting();
  const PropagatedSweep sw = propagated_sweep(turning_motion(), winta::test::structured_room(), mt, 3.0);
  const LidarScan& scan = sw.scan;
  const LioState& x = sw.x;
  const std::vector<ImuPoseNode>& nodes = sw.nodes;
  DeskewInput din;
  din.min_range_m = 0.0;
  const auto q_ref = deskew_scan(scan, mt, nodes, x.R_l_b, x.p_l_m, din);

  const NodeEndState prior{x.R_l_b, x.p_l_m, x.v_l_mps};
  NodeEndState rigid = prior;
  rigid.R_l_b = so3_exp(Eigen::Vector3d(0.02, -0.01, 0.3)).toRotationMatrix() * prior.R_l_b;
  rigid.p_l_m += Eigen::Vector3d(1.0, -2.0, 0.5);
  rigid.v_l_mps = rigid.R_l_b * prior.R_l_b.transpose() * prior.v_l_mps;  // the velocity turns with the pose
  std::vector<ImuPoseNode> moved = nodes;
  correct_nodes(&moved, scan.t_end_s, prior, rigid);
  const auto q_rigid = deskew_scan(scan, mt, moved, rigid.R_l_b, rigid.p_l_m, din);
  ASSERT_EQ(q_rigid.size(), q_ref.size());
  double max_rigid = 0.0;
  for (std::size_t i = 0; i < q_ref.size(); ++i) max_rigid = std::max(max_rigid, static_cast<double>((q_rigid[i] - q_ref[i]).norm()));
  EXPECT_LT(max_rigid, 1e-4);  // float arithmetic only

  NodeEndState faster = rigid;
  const Eigen::Vector3d dv(2.0, -1.0, 0.5);
  faster.v_l_mps += dv;
  moved = nodes;
  correct_nodes(&moved, scan.t_end_s, prior, faster);
  const auto q_fast = deskew_scan(scan, mt, moved, faster.R_l_b, faster.p_l_m, din);
  ASSERT_EQ(q_fast.size(), q_ref.size());
  double max_dev = 0.0, max_shift = 0.0;
  for (std::size_t i = 0; i < q_ref.size(); ++i) {
    const double age = scan.t_end_s - (scan.t_start_s + scan.points[i].t_offset_s);
    const Eigen::Vector3d expected = q_ref[i].cast<double>() - faster.R_l_b.transpose() * dv * age;
    max_dev = std::max(max_dev, (q_fast[i].cast<double>() - expected).norm());
    max_shift = std::max(max_shift, static_cast<double>((q_fast[i] - q_ref[i]).norm()));
  }
  EXPECT_LT(max_dev, 1e-4);
  EXPECT_GT(max_shift, 0.2);  // |dv| = 2.3 m/s over a 0.1 s sweep: the test sees the correction
}

// A map of the true world points seen along the first seconds of the route.
VoxelHashMap truth_map(const LioOptions& opt, const PlanarMotion& m, const winta::test::BoxWorld& world,
                       const winta::test::SpinningLidar& lidar, const Mounting& mt, double t_until) {
  VoxelMapOptions mo;
  mo.voxel_m = opt.map_voxel_m;
  mo.max_points_per_voxel = opt.map_max_points_per_voxel;
  mo.min_point_spacing_m = opt.map_min_point_spacing_m;
  mo.neighbours = opt.neighbour_voxels;
  VoxelHashMap map(mo);
  for (double t = 0.0; t <= t_until; t += 0.5) {
    std::vector<Eigen::Vector3f> pts;
    for (const auto& h : winta::test::synth_scan_hits_l(world, lidar, mt, m, t)) pts.push_back(h.cast<float>());
    map.insert(voxel_downsample(pts, static_cast<float>(opt.scan_voxel_m)));
  }
  return map;
}

TEST(IteratedUpdate, RecoversPlantedPoseOffsetInRoom) {
  const PlanarMotion m = turning_motion();
  const auto world = winta::test::structured_room();
  winta::test::SpinningLidar lidar;
  lidar.range_sigma_m = 0.02;
  const Mounting mt = winta::test::test_mounting();
  LioOptions opt;
  const VoxelHashMap map = truth_map(opt, m, world, lidar, mt, 3.0);
  const double t0 = 3.2;
  const LidarScan scan = winta::test::synth_scan(world, lidar, mt, m, t0, 5);
  LioState x = truth_state(m, t0);
  std::deque<ImuSample> buf;
  for (const auto& s : winta::test::imu_stream(m, 4.0, 200.0)) buf.push_back(s);
  ImuSample last;
  std::vector<ImuPoseNode> nodes;
  propagate_to(opt, scan.t_end_s, &buf, &x, &nodes, &last);
  DeskewInput din;
  const auto pts = voxel_downsample(deskew_scan(scan, mt, nodes, x.R_l_b, x.p_l_m, din), 0.5f);
  const LioState truth = x;

  // Planted offset: 0.3 m / -0.2 m / 0.1 m and 2 deg yaw, 0.5 deg roll; the prior admits it.
  LioErrorVector off = LioErrorVector::Zero();
  off.segment<3>(kRot) << 0.5 * kDegToRad, 0.0, 2.0 * kDegToRad;
  off.segment<3>(kPos) << 0.3, -0.2, 0.1;
  x = boxplus(truth, off);
  x.P = LioCovariance::Identity() * 1e-4;
  x.P.diagonal().segment<3>(kRot).setConstant(std::pow(3.0 * kDegToRad, 2));
  x.P.diagonal().segment<3>(kPos).setConstant(0.25);
  opt.max_iterations = 10;
  const UpdateReport rep = iterated_update(opt, map, pts, &x, nullptr);
  const LioErrorVector err = boxminus(x, truth);
  EXPECT_LT(err.segment<3>(kPos).norm(), 0.01);
  EXPECT_LT(err.segment<3>(kRot).norm(), 0.05 * kDegToRad);
  EXPECT_GT(rep.correspondences, 500);
  EXPECT_FALSE(rep.degenerate);
  EXPECT_GT(rep.min_eig_translation, opt.degeneracy_min_eig);
  // The posterior is tighter than the prior and stays symmetric positive definite.
  EXPECT_LT(x.P(kPos, kPos), 0.25 * 1e-2);
  EXPECT_GT(x.P.llt().matrixL()(0, 0), 0.0);
}

TEST(IteratedUpdate, OpenFieldIsFlaggedDegenerateAndKeepsPriorInPlane) {
  PlanarMotion m = turning_motion();
  const auto world = winta::test::open_field();
  winta::test::SpinningLidar lidar;
  lidar.range_sigma_m = 0.02;
  const Mounting mt = winta::test::test_mounting();
  LioOptions opt;
  const VoxelHashMap map = truth_map(opt, m, world, lidar, mt, 3.0);
  const double t0 = 3.2;
  const LidarScan scan = winta::test::synth_scan(world, lidar, mt, m, t0, 5);
  LioState x = truth_state(m, t0);
  std::deque<ImuSample> buf;
  for (const auto& s : winta::test::imu_stream(m, 4.0, 200.0)) buf.push_back(s);
  ImuSample last;
  std::vector<ImuPoseNode> nodes;
  propagate_to(opt, scan.t_end_s, &buf, &x, &nodes, &last);
  const auto pts = voxel_downsample(deskew_scan(scan, mt, nodes, x.R_l_b, x.p_l_m, DeskewInput{}), 0.5f);
  const LioState truth = x;
  LioErrorVector off = LioErrorVector::Zero();
  off.segment<3>(kPos) << 0.2, -0.1, 0.1;  // along-ground offset is unobservable, height is not
  x = boxplus(truth, off);
  x.P = LioCovariance::Identity() * 1e-4;
  x.P.diagonal().segment<3>(kPos).setConstant(0.25);
  const UpdateReport rep = iterated_update(opt, map, pts, &x, nullptr);
  EXPECT_TRUE(rep.degenerate);
  EXPECT_LT(rep.min_eig_translation, 1.0);
  EXPECT_TRUE(x.P.allFinite());
  EXPECT_TRUE(x.p_l_m.allFinite());
  const LioErrorVector err = boxminus(x, truth);
  EXPECT_NEAR(err(kPos + 0), 0.2, 0.02);   // horizontal: the prior's value is kept
  EXPECT_NEAR(err(kPos + 1), -0.1, 0.02);
  EXPECT_LT(std::abs(err(kPos + 2)), 0.01);  // vertical: the ground fixes it
}

}  // namespace
}  // namespace winta::est

// Calibration and clock errors seen from inside a run (scenario keys calibration_error.* and
// timing.*): a planted LiDAR yaw error e makes the LIO's heading disagree with the direction of
// its own trajectory by e (closed form below), and the streams the estimator gets carry the
// planted stamps and the nominal mounting while the simulator keeps the true ones.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "app/run_pipeline.h"
#include "app/scenario.h"
#include "app/world_assets.h"
#include "core/rotation.h"

namespace winta::app {
namespace {

// scenarios/default.json (robot around a city block) for `duration_s`, without its outage and
// Monte-Carlo draws, plus `extra` overrides.
Scenario default_scenario(const char* duration_s, const std::vector<const char*>& extra = {}) {
  std::vector<SetOverride> o = {parse_set_override(std::string("duration_s=") + duration_s),
                                parse_set_override("gnss.outages=[]"), parse_set_override("monte_carlo.vary={}")};
  for (const char* e : extra) o.push_back(parse_set_override(e));
  return load_scenario(std::string(WINTA_SOURCE_DIR) + "/scenarios/default.json", o);
}

RunOptions sensors_only(bool lidar) {
  RunOptions o;
  o.run_estimators = false;
  o.run_lidar = lidar;
  return o;
}

// Heading minus trajectory direction of the LIO, against the truth [deg]:
//   theta_pos: the rotation about down that best maps the truth's horizontal displacements since
//              the first LIO output onto the LIO's (least squares, atan2 of summed cross/dot);
//   theta_att: the mean of yaw_lio - yaw_truth.
// A LIO that registers scans through a LiDAR rotation R_b_L E (true R_b_L, error E = yaw e about
// the LiDAR's up axis) has the consistent solution R_l_b = G R_n_b Rz_b(e), p_l = G p_n (G the
// constant frame offset, Rz_b(e) a turn by e about the body's down axis; sign from
// R_b_L E R_b_L^T = Rz_b(-e) for an up axis = -z_b), so theta_att - theta_pos = e.
double heading_minus_course_deg(const RunResult& r) {
  const TruthSample t0 = r.sim.drive.truth.interpolate(r.sim.streams.lio.front().t_s);
  double cross = 0, dot = 0, att = 0;
  for (const OdometrySample& o : r.sim.streams.lio) {
    const TruthSample t = r.sim.drive.truth.interpolate(o.t_s);
    const Eigen::Vector2d a = (t.p_n_m - t0.p_n_m).head<2>(), b = (o.p_l_m - r.sim.streams.lio.front().p_l_m).head<2>();
    cross += a.x() * b.y() - a.y() * b.x();
    dot += a.dot(b);
    att += wrap_pi(yaw_from_quat(o.q_l_b) - yaw_from_quat(t.q_n_b));
  }
  const double theta_pos = std::atan2(cross, dot), theta_att = att / static_cast<double>(r.sim.streams.lio.size());
  return wrap_pi(theta_att - theta_pos) * kRadToDeg;
}

TEST(Realism, LidarYawErrorTurnsTheLioHeadingAgainstItsTrajectory) {
  const Scenario ideal = default_scenario("40");
  const Scenario planted = default_scenario("40", {"calibration_error.lidar_rpy_deg=[0,0,2]"});
  const auto world = build_world_assets(ideal);
  const RunResult a = execute_run(ideal, *world, ideal.seed, sensors_only(true));
  const RunResult b = execute_run(planted, *world, ideal.seed, sensors_only(true));
  ASSERT_FALSE(a.failed) << a.failure_reason;
  ASSERT_FALSE(b.failed) << b.failure_reason;
  ASSERT_GT(a.sim.streams.lio.size(), 100u);
  ASSERT_EQ(a.sim.streams.lio.size(), b.sim.streams.lio.size());
  const double misfit_ideal = heading_minus_course_deg(a), misfit_planted = heading_minus_course_deg(b);
  std::printf("LIO heading minus course: %.3f deg with the true mounting, %.3f deg with a 2 deg LiDAR yaw error\n",
              misfit_ideal, misfit_planted);
  EXPECT_LT(std::fabs(misfit_ideal), 0.2);
  EXPECT_NEAR(misfit_planted - misfit_ideal, 2.0, 0.3);
  // the simulator kept the true mounting: the sensor streams are the same
  ASSERT_EQ(a.sim.streams.gnss.size(), b.sim.streams.gnss.size());
  EXPECT_EQ(a.sim.streams.gnss.back().p_n_m, b.sim.streams.gnss.back().p_n_m);
}

TEST(Realism, StreamsCarryThePlantedStampsAndTheNominalMounting) {
  const Scenario ideal = default_scenario("20");
  const Scenario planted = default_scenario("20", {"timing.gnss_latency_s=0.1", "timing.gnss_stamp=arrival",
                                                   "timing.imu_jitter_s=0.0001",
                                                   "calibration_error.gnss_lever_arm_m=[0.05,0,0]"});
  const auto world = build_world_assets(ideal);
  const RunResult a = execute_run(ideal, *world, 3, sensors_only(false));
  const RunResult b = execute_run(planted, *world, 3, sensors_only(false));
  ASSERT_FALSE(a.failed || b.failed);
  // off: the estimator's mounting is the simulator's, bit for bit
  EXPECT_EQ(std::memcmp(a.sim.streams.mounting.p_b_antenna_m.data(), a.sim.drive.mounting.p_b_antenna_m.data(), 24), 0);
  EXPECT_EQ(std::memcmp(a.sim.streams.mounting.q_b_lidar.coeffs().data(), a.sim.drive.mounting.q_b_lidar.coeffs().data(), 32), 0);
  // on: the antenna is believed 5 cm further forward (robot: IMU axes = vehicle axes)
  EXPECT_LT((b.sim.streams.mounting.p_b_antenna_m - b.sim.drive.mounting.p_b_antenna_m - Eigen::Vector3d(0.05, 0, 0)).norm(), 1e-12);
  // GNSS stamped at arrival: late by exactly the latency, positions those of the measurement time
  ASSERT_GE(a.sim.streams.gnss.size(), b.sim.streams.gnss.size());
  ASSERT_GT(b.sim.streams.gnss.size(), 10u);
  for (std::size_t i = 0; i < b.sim.streams.gnss.size(); ++i) {
    EXPECT_EQ(b.sim.streams.gnss[i].t_s, a.sim.streams.gnss[i].t_s + 0.1);
    EXPECT_EQ(b.sim.streams.gnss[i].p_n_m, a.sim.streams.gnss[i].p_n_m);
  }
  // IMU: same increments, jittered stamps
  ASSERT_EQ(a.sim.streams.imu.size(), b.sim.streams.imu.size());
  double worst = 0;
  for (std::size_t i = 0; i < a.sim.streams.imu.size(); ++i) {
    EXPECT_EQ(a.sim.streams.imu[i].dtheta_b_rad, b.sim.streams.imu[i].dtheta_b_rad);
    worst = std::max(worst, std::fabs(b.sim.streams.imu[i].t_s - a.sim.streams.imu[i].t_s));
  }
  EXPECT_GT(worst, 1e-4);
  EXPECT_LT(worst, 0.45 / planted.imu.rate_hz + 1e-12);
}

TEST(Realism, LidarOffsetMovesTheLioStampsByExactlyTheOffset) {
  const Scenario ideal = default_scenario("12");
  const Scenario planted = default_scenario("12", {"timing.lidar_offset_s=-0.01"});
  const auto world = build_world_assets(ideal);
  const RunResult a = execute_run(ideal, *world, 5, sensors_only(true));
  const RunResult b = execute_run(planted, *world, 5, sensors_only(true));
  ASSERT_FALSE(a.failed || b.failed);
  ASSERT_GT(b.sim.streams.lio.size(), 50u);
  // the first sweep (IMU time 0) would be stamped -0.01 s, before the log, and is left out; the LIO
  // outputs only after its static start, so every output has its counterpart 10 ms earlier
  ASSERT_EQ(b.sim.streams.lio.size(), a.sim.streams.lio.size());
  for (std::size_t i = 0; i < b.sim.streams.lio.size(); ++i) EXPECT_NEAR(b.sim.streams.lio[i].t_s, a.sim.streams.lio[i].t_s - 0.01, 1e-12);
  // ... and the same pose: the sweep of true time t, under the stamp t - 10 ms. Against the truth
  // at its stamp it is therefore off by v * 10 ms along the path (both LIO frames are the body at
  // the same true time, their first output, so their positions compare directly).
  double pose_diff2 = 0, v_dt2 = 0;
  for (std::size_t i = 0; i < b.sim.streams.lio.size(); ++i) {
    pose_diff2 += (b.sim.streams.lio[i].p_l_m - a.sim.streams.lio[i].p_l_m).squaredNorm();
    const TruthSample at_stamp = b.sim.drive.truth.interpolate(b.sim.streams.lio[i].t_s), at_true = b.sim.drive.truth.interpolate(a.sim.streams.lio[i].t_s);
    v_dt2 += (at_true.p_n_m - at_stamp.p_n_m).squaredNorm();
    EXPECT_NEAR((at_true.p_n_m - at_stamp.p_n_m).norm(), at_true.v_n_mps.norm() * 0.01, 2e-4);
  }
  const double n = static_cast<double>(b.sim.streams.lio.size());
  std::printf("LiDAR clock 10 ms early: LIO poses differ by %.2f mm RMS from the ideal LIO's, v * 10 ms is %.2f mm RMS\n",
              1e3 * std::sqrt(pose_diff2 / n), 1e3 * std::sqrt(v_dt2 / n));
  // closer to the pose of the true time than to that of the stamp (which would differ by v * dt);
  // not equal to it, as the LIO also integrates the IMU 10 ms off the sweep (3.7 vs 10 mm measured)
  EXPECT_LT(std::sqrt(pose_diff2 / n), 0.5 * std::sqrt(v_dt2 / n));
  EXPECT_GT(std::sqrt(v_dt2 / n), 5e-3) << "the vehicle moves (> 0.5 m/s RMS)";
}

}  // namespace
}  // namespace winta::app

// Method runner on a synthetic drive (truth = strapdown of clean increments, test_drive.h):
// every method runs without NaN; gnss_only equals the GNSS input minus the lever arm;
// lio_only with an exact prior and perfect LIO reproduces the truth; the fused methods track
// the truth; bad input becomes a recorded failure.
#include "estimator/methods/run_method.h"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <limits>

#include "core/random.h"
#include "core/rotation.h"
#include "estimator/ins/test_drive.h"

namespace winta::est {
namespace {

struct Fixture {
  test::SyntheticDrive drive;
  EstimatorInput input;
};

Fixture make_fixture(bool gnss_noise, double turn_rate_rad_s = test::DriveProfile{}.turn_rate_rad_s) {
  test::DriveProfile prof;
  prof.static_s = 5.0;
  prof.total_s = 60.0;
  prof.yaw0_rad = 0.4;
  prof.turn_rate_rad_s = turn_rate_rad_s;
  Fixture f;
  f.drive = test::make_drive(prof);
  f.input.origin = f.drive.origin;
  f.input.imu = f.drive.imu;
  f.input.mounting.p_b_antenna_m = Eigen::Vector3d(0.8, -0.3, -1.2);
  Rng rng(99, RandomStream::Gnss);
  f.input.gnss = test::make_gnss(f.drive, f.input.mounting.p_b_antenna_m, 1.0, Eigen::Vector3d(0.01, 0.01, 0.02),
                                 gnss_noise ? &rng : nullptr);
  f.input.lio = test::make_lio(f.drive, 10.0);
  f.input.heading_prior = {prof.yaw0_rad, 0.5 * kDegToRad, std::nullopt};
  return f;
}

const NavState& truth_at(const test::SyntheticDrive& d, double t) {
  const std::size_t k = static_cast<std::size_t>(std::lround(t / d.imu.front().dt_s));
  return d.truth.at(k);
}

TEST(Methods, NamesAreFixedAndRoundTrip) {
  const std::vector<std::string> expect{"gnss_only",   "lio_only",          "gnss_ins",    "baseline",
                                        "winta_gil",   "winta_gil_consistent", "no_imu_comp", "no_quality_filter",
                                        "half_weight"};
  EXPECT_EQ(method_names(), expect);
  for (const auto& n : expect) {
    const auto id = method_from_name(n);
    ASSERT_TRUE(id.has_value());
    EXPECT_EQ(to_string(*id), n);
  }
  EXPECT_FALSE(method_from_name("kf_gins").has_value());
}

TEST(Methods, EveryMethodRunsWithoutNaN) {
  const Fixture f = make_fixture(true);
  for (const auto& name : method_names()) {
    const MethodResult r = run_method(*method_from_name(name), f.input, EstimatorOptions{});
    EXPECT_FALSE(r.failed) << name << ": " << r.failure_reason;
    EXPECT_EQ(r.trajectory.method, name);
    ASSERT_GT(r.trajectory.samples.size(), 50u) << name;
    for (std::size_t i = 0; i < r.trajectory.samples.size(); ++i) {
      const PoseSample& p = r.trajectory.samples[i];
      ASSERT_TRUE(p.p_n_m.allFinite() && p.q_n_b.coeffs().allFinite()) << name << " at " << p.t_s;
      if (i > 0) {
        ASSERT_GT(p.t_s, r.trajectory.samples[i - 1].t_s) << name;
      }
    }
  }
}

TEST(Methods, GnssOnlyEqualsGnssMinusLeverArm) {
  const Fixture f = make_fixture(false);
  const Eigen::Vector3d l = f.input.mounting.p_b_antenna_m;
  const MethodResult r = run_method(MethodId::GnssOnly, f.input, EstimatorOptions{});
  ASSERT_FALSE(r.failed) << r.failure_reason;
  ASSERT_EQ(r.trajectory.samples.size(), f.input.gnss.size());
  double worst = 0.0, worst_t = 0.0;
  for (std::size_t i = 0; i < f.input.gnss.size(); ++i) {
    const PoseSample& p = r.trajectory.samples[i];
    EXPECT_FALSE(p.has_attitude);
    EXPECT_NEAR(p.cov_position_m2(0, 0), 1e-4, 1e-12);
    // the identity itself: p = p_G - C(course attitude) l
    ASSERT_LT((p.p_n_m + p.q_n_b * l - f.input.gnss[i].p_n_m).norm(), 1e-12);
    const double err = (p.p_n_m - truth_at(f.drive, p.t_s).p_n_m).norm();
    // static (prior yaw exact) and the straight acceleration (course = yaw): exact
    if (p.t_s <= 9.0) {
      EXPECT_LT(err, 1e-6) << p.t_s;
    }
    if (err > worst) { worst = err; worst_t = p.t_s; }
  }
  // in the turns the ANTENNA's course differs from the body yaw by atan(r l_x / v) (the antenna
  // moves sideways by omega x l): 0.19 * 0.8 / 5 = 0.03 rad, times the 0.85 m horizontal lever
  // arm = 2.6 cm; plus the chord error of the central difference (< 0.01 rad)
  std::printf("gnss_only: worst lever-arm error vs truth %.4f m at t = %.1f s\n", worst, worst_t);
  EXPECT_LT(worst, 0.05);
}

TEST(Methods, LioOnlyWithExactPriorAndPerfectLioReproducesTruth) {
  Fixture f = make_fixture(false);
  f.input.heading_prior.sigma_rad = 0.0;
  const MethodResult r = run_method(MethodId::LioOnly, f.input, EstimatorOptions{});
  ASSERT_FALSE(r.failed) << r.failure_reason;
  ASSERT_EQ(r.trajectory.samples.size(), f.input.lio.size());
  for (const PoseSample& p : r.trajectory.samples) {
    const NavState& x = truth_at(f.drive, p.t_s);
    ASSERT_LT((p.p_n_m - x.p_n_m).norm(), 1e-6) << p.t_s;
    ASSERT_LT(so3_log(p.q_n_b * x.q_n_b.conjugate()).norm(), 1e-9) << p.t_s;
  }
}

TEST(Methods, LioOnlyIsAlignedAfterTheLioSettled) {
  // A start in motion: the LIO's outputs until 12 s are flagged settling and carry a 4 deg yaw
  // error (the transient), the later ones are perfect. lio_only must align at the first GNSS epoch
  // after the LIO settled, with the prior (a yaw at the start epoch) carried there by the gyro
  // through the turns after 5 s: from 12 s on it reproduces the truth (up to the transport rate). Aligned at the start
  // epoch instead (lio_skip_settling off), the transient's 4 deg stay in the whole trajectory.
  Fixture f = make_fixture(false);
  f.input.heading_prior.sigma_rad = 0.0;
  const Eigen::Quaterniond planted(Eigen::AngleAxisd(4.0 * kDegToRad, Eigen::Vector3d::UnitZ()));
  for (auto& l : f.input.lio)
    if (l.t_s < 12.0) {
      l.settling = true;
      l.q_l_b = planted * l.q_l_b;
    }
  auto worst_yaw_after = [&](const MethodResult& r, double t_from) {
    double worst = 0.0;
    for (const PoseSample& p : r.trajectory.samples)
      if (p.t_s >= t_from)
        worst = std::max(worst, std::abs(wrap_pi(yaw_from_quat(p.q_n_b) - yaw_from_quat(truth_at(f.drive, p.t_s).q_n_b))));
    return worst * kRadToDeg;
  };
  const MethodResult aligned = run_method(MethodId::LioOnly, f.input, EstimatorOptions{});
  ASSERT_FALSE(aligned.failed) << aligned.failure_reason;
  EstimatorOptions early;
  early.lio_skip_settling = false;
  const MethodResult at_start = run_method(MethodId::LioOnly, f.input, early);
  ASSERT_FALSE(at_start.failed) << at_start.failure_reason;
  std::printf("lio_only yaw error after 12 s: aligned after settling %.2e deg, at the start epoch %.3f deg\n",
              worst_yaw_after(aligned, 12.0), worst_yaw_after(at_start, 12.0));
  // the carry-forward ignores the transport rate (v tan(lat) / R ~ 2e-6 rad/s: 7e-4 deg over 7 s)
  EXPECT_LT(worst_yaw_after(aligned, 12.0), 1e-3);
  EXPECT_NEAR(worst_yaw_after(at_start, 12.0), 4.0, 1e-6);
  // the residual yaw turns the trajectory about the alignment point: the position error is that yaw
  // times the distance from it (plus the fix's rounding), nothing more
  const double residual_yaw_rad = worst_yaw_after(aligned, 12.0) * kDegToRad;
  const PoseSample* anchor = nullptr;
  for (const PoseSample& p : aligned.trajectory.samples) {
    if (p.t_s < 12.0) continue;
    if (!anchor) anchor = &p;
    const double lever_m = (p.p_n_m - anchor->p_n_m).norm();
    ASSERT_LT((p.p_n_m - truth_at(f.drive, p.t_s).p_n_m).norm(), 1e-6 + 1.01 * residual_yaw_rad * lever_m) << p.t_s;
  }
  // A transient that tilts the LIO as a moving start's does (seq003 moving run 15: 57 deg pitch at
  // 2 s): the carry-forward must take roll and pitch from the settled end, not from the transient.
  Fixture tilted = make_fixture(false);
  tilted.input.heading_prior.sigma_rad = 0.0;
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(30.0 * kDegToRad, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(15.0 * kDegToRad, Eigen::Vector3d::UnitX()));
  for (auto& l : tilted.input.lio)
    if (l.t_s < 12.0) {
      l.settling = true;
      l.q_l_b = tilt * l.q_l_b;
    }
  const MethodResult carried = run_method(MethodId::LioOnly, tilted.input, EstimatorOptions{});
  ASSERT_FALSE(carried.failed) << carried.failure_reason;
  double worst_tilted = 0.0;
  for (const PoseSample& p : carried.trajectory.samples)
    if (p.t_s >= 12.0)
      worst_tilted = std::max(worst_tilted, std::abs(wrap_pi(yaw_from_quat(p.q_n_b) -
                                                             yaw_from_quat(truth_at(tilted.drive, p.t_s).q_n_b))));
  std::printf("lio_only yaw error after 12 s with a 30 deg pitch, 15 deg roll transient: %.2e deg\n",
              worst_tilted * kRadToDeg);
  EXPECT_LT(worst_tilted * kRadToDeg, 1e-3);
}

TEST(Methods, LioOnlyCovarianceOnAStraightDriveIsTheDriftModelClosedForm) {
  // no turns: after the static start the drive is a straight line at yaw0; exact prior (sigma 0),
  // perfect LIO with cov_pose = 1e-6 I; GNSS sigma (1, 1, 2) cm at the start epoch
  Fixture f = make_fixture(false, 0.0);
  f.input.heading_prior.sigma_rad = 0.0;
  EstimatorOptions o;
  o.lio_drift_yaw_rad2_per_m = 4e-8;
  o.lio_drift_pos_h_m2_per_m = 3e-6;
  o.lio_drift_pos_v_m2_per_m = 2e-5;
  const MethodResult r = run_method(MethodId::LioOnly, f.input, o);
  ASSERT_FALSE(r.failed) << r.failure_reason;
  const PoseSample& first = r.trajectory.samples.front();
  const PoseSample& last = r.trajectory.samples.back();
  const Eigen::Vector3d dp = last.p_n_m - first.p_n_m;  // static until the start epoch: the drift starts here
  const double d = dp.norm();
  ASSERT_GT(d, 200.0);
  const Eigen::Vector3d ez = Eigen::Vector3d::UnitZ(), u = dp / d, lat = ez.cross(u);
  ASSERT_LT(std::abs(u.z()), 1e-9);
  const Eigen::Matrix3d expect = 1e-6 * Eigen::Matrix3d::Identity() + Eigen::Vector3d(1e-4, 1e-4, 4e-4).asDiagonal().toDenseMatrix() +
                                 o.lio_drift_pos_h_m2_per_m * d * (Eigen::Matrix3d::Identity() - ez * ez.transpose()) +
                                 o.lio_drift_pos_v_m2_per_m * d * ez * ez.transpose() +
                                 o.lio_drift_yaw_rad2_per_m * d * d * d / 3.0 * lat * lat.transpose();
  EXPECT_LT((last.cov_position_m2 - expect).norm(), 1e-9 * expect.norm()) << last.cov_position_m2 << "\n" << expect;
  EXPECT_NEAR(last.cov_attitude_rad2(2, 2), 1e-6 + o.lio_drift_yaw_rad2_per_m * d, 1e-12);
  // with the densities at 0 the covariance is the local one again (the session-2 behaviour)
  EstimatorOptions off = o;
  off.lio_drift_yaw_rad2_per_m = off.lio_drift_pos_h_m2_per_m = off.lio_drift_pos_v_m2_per_m = 0.0;
  const MethodResult r0 = run_method(MethodId::LioOnly, f.input, off);
  EXPECT_LT((r0.trajectory.samples.back().cov_position_m2 - 1e-6 * Eigen::Matrix3d::Identity() -
             Eigen::Vector3d(1e-4, 1e-4, 4e-4).asDiagonal().toDenseMatrix()).norm(), 1e-12);
}

TEST(Methods, FusedLioVelocityUpdateIsWeightedByTheLioVelocityCovariance) {
  // A LIO velocity with a 0.3 m/s sideways error: with its true (huge) covariance reported the
  // baseline must ignore it (equal to gnss_ins); with no covariance reported (floor 0.05 m/s
  // alone) the same error pulls the baseline off. The NIS gate is off: at the floor the 0.3 m/s error
  // is 6 sigma, which the gate rejects (LioVelocityGateRejectsALostLio); this test is the weighting.
  Fixture f = make_fixture(true);
  for (auto& l : f.input.lio) l.v_l_mps += l.q_l_b * Eigen::Vector3d(0.0, 0.3, 0.0);
  EstimatorOptions o;
  o.lio_velocity_nis_gate = 0.0;
  const MethodResult ins = run_method(MethodId::GnssIns, f.input, EstimatorOptions{});
  ASSERT_FALSE(ins.failed);
  auto max_diff = [&](const MethodResult& r) {
    double worst = 0.0;
    for (std::size_t i = 0; i < std::min(r.trajectory.samples.size(), ins.trajectory.samples.size()); ++i)
      worst = std::max(worst, (r.trajectory.samples[i].p_n_m - ins.trajectory.samples[i].p_n_m).norm());
    return worst;
  };
  Fixture big = f;
  for (auto& l : big.input.lio) l.cov_vel_l = Eigen::Matrix3d::Identity() * 1e8;
  const MethodResult r_big = run_method(MethodId::Baseline, big.input, o);
  const MethodResult r_floor = run_method(MethodId::Baseline, f.input, o);
  ASSERT_FALSE(r_big.failed || r_floor.failed);
  ASSERT_EQ(r_big.trajectory.samples.size(), ins.trajectory.samples.size());
  std::printf("baseline vs gnss_ins, max position difference: LIO cov 1e8 %.2e m, floor only %.3f m\n", max_diff(r_big),
              max_diff(r_floor));
  EXPECT_LT(max_diff(r_big), 1e-4);
  EXPECT_GT(max_diff(r_floor), 100.0 * max_diff(r_big));
}

TEST(Methods, FusedMethodsTrackTheTruth) {
  // noise-free IMU, 1 cm GNSS, heading prior 0.5 deg off: every fused method stays within a
  // few cm and converges its heading while turning
  Fixture f = make_fixture(true);
  f.input.heading_prior.yaw_rad += 0.5 * kDegToRad;
  for (MethodId id : {MethodId::GnssIns, MethodId::Baseline, MethodId::WintaGil}) {
    const MethodResult r = run_method(id, f.input, EstimatorOptions{});
    ASSERT_FALSE(r.failed) << to_string(id) << ": " << r.failure_reason;
    double worst_p = 0.0;
    for (const PoseSample& p : r.trajectory.samples) {
      EXPECT_TRUE(p.has_covariance);
      worst_p = std::max(worst_p, (p.p_n_m - truth_at(f.drive, p.t_s).p_n_m).norm());
    }
    const PoseSample& last = r.trajectory.samples.back();
    const double yaw_err = wrap_pi(yaw_from_quat(last.q_n_b) - yaw_from_quat(truth_at(f.drive, last.t_s).q_n_b));
    int heading_updates = 0;
    for (const Event& ev : r.events) heading_updates += ev.kind == "heading_update";
    std::printf("%s: worst position error %.4f m, final yaw error %.4f deg, %d heading updates\n",
                to_string(id).c_str(), worst_p, yaw_err * kRadToDeg, heading_updates);
    if (id == MethodId::WintaGil) {
      // the startup window after motion onset is evaluated; with the default re-used-GNSS rule it
      // is injected only if it is more informative than the (here already converged) filter
      int not_informative = 0;
      for (const Event& ev : r.events) not_informative += ev.kind == "reject" && ev.note == "not_informative";
      EXPECT_GE(heading_updates + not_informative, 1);
    } else {
      EXPECT_EQ(heading_updates, 0);
    }
    EXPECT_LT(worst_p, 0.1) << to_string(id);
    EXPECT_LT(std::abs(yaw_err), 0.2 * kDegToRad) << to_string(id);
    // output grid: 10 Hz plus GNSS epochs (which fall on the grid here): 0.0, 0.1, ...
    EXPECT_NEAR(r.trajectory.samples[1].t_s - r.trajectory.samples[0].t_s, 0.1, 1e-9);
  }
}


TEST(Methods, PaperBehaviourInjectsTheStartupWindow) {
  // paper behaviour (independent Eq. 12 observation, no informativeness gate): the startup window
  // is injected into the EKF at least once and the heading stays converged
  Fixture f = make_fixture(true);
  f.input.heading_prior.yaw_rad += 0.5 * kDegToRad;
  const MethodResult r = run_method(MethodId::WintaGil, f.input, EstimatorOptions{});
  ASSERT_FALSE(r.failed) << r.failure_reason;
  int heading_updates = 0;
  for (const Event& ev : r.events) heading_updates += ev.kind == "heading_update";
  EXPECT_GE(heading_updates, 1);
  const PoseSample& last = r.trajectory.samples.back();
  EXPECT_LT(std::abs(wrap_pi(yaw_from_quat(last.q_n_b) - yaw_from_quat(truth_at(f.drive, last.t_s).q_n_b))),
            0.2 * kDegToRad);
}
TEST(Methods, BaselineUsesLioPositionDifferencesWhenNoVelocityIsGiven) {
  // a replayed TUM trajectory has no velocity: the runner differences the LIO positions, so
  // the body-velocity updates still hold the truth (zero velocities would drag it to a stop)
  Fixture f = make_fixture(true);
  for (auto& l : f.input.lio) l.v_l_mps.setZero();
  const MethodResult r = run_method(MethodId::Baseline, f.input, EstimatorOptions{});
  ASSERT_FALSE(r.failed) << r.failure_reason;
  double worst_v = 0.0;
  for (const PoseSample& p : r.trajectory.samples)
    worst_v = std::max(worst_v, (p.v_n_mps - truth_at(f.drive, p.t_s).v_n_mps).norm());
  EXPECT_LT(worst_v, 0.1);
}

double summary_value(const MethodResult& r, const std::string& key) {
  for (const Event& e : r.events)
    if (e.kind == "summary") return e.values.at(key);
  ADD_FAILURE() << "no summary event";
  return std::nan("");
}

double worst_position_error(const MethodResult& r, const test::SyntheticDrive& d) {
  double worst = 0.0;
  for (const PoseSample& p : r.trajectory.samples) worst = std::max(worst, (p.p_n_m - truth_at(d, p.t_s).p_n_m).norm());
  return worst;
}

TEST(Methods, SettlingLioSamplesAreNoMeasurement) {
  // The LIO flags its outputs `settling` after a start in motion: the fused methods must use none of
  // them. Planted: a 3 m/s sideways velocity error on every settling sample (t < 20 s). With the
  // default the Baseline equals the run on the LIO without those samples; told to use them, it is
  // pulled off.
  Fixture f = make_fixture(true);
  Fixture cut = f;
  cut.input.lio.clear();
  int n_settling = 0;
  for (auto& l : f.input.lio) {
    if (l.t_s >= 20.0) {
      cut.input.lio.push_back(l);
      continue;
    }
    l.settling = true;
    l.v_l_mps += l.q_l_b * Eigen::Vector3d(0.0, 3.0, 0.0);
    ++n_settling;
  }
  const MethodResult skipped = run_method(MethodId::Baseline, f.input, EstimatorOptions{});
  const MethodResult without = run_method(MethodId::Baseline, cut.input, EstimatorOptions{});
  ASSERT_FALSE(skipped.failed || without.failed);
  ASSERT_EQ(skipped.trajectory.samples.size(), without.trajectory.samples.size());
  double diff = 0.0;
  for (std::size_t i = 0; i < skipped.trajectory.samples.size(); ++i)
    diff = std::max(diff, (skipped.trajectory.samples[i].p_n_m - without.trajectory.samples[i].p_n_m).norm());
  EXPECT_LT(diff, 1e-9);
  EXPECT_EQ(summary_value(skipped, "lio_settling_skipped"), n_settling);
  EstimatorOptions use;
  use.lio_skip_settling = false;
  use.lio_velocity_nis_gate = 0.0;
  const MethodResult used = run_method(MethodId::Baseline, f.input, use);
  ASSERT_FALSE(used.failed);
  std::printf("settling samples: worst position error skipped %.4f m, used %.4f m\n",
              worst_position_error(skipped, f.drive), worst_position_error(used, f.drive));
  EXPECT_GT(worst_position_error(used, f.drive), 10.0 * worst_position_error(skipped, f.drive));
}

TEST(Methods, LioVelocityGateRejectsALostLio) {
  // From 30 s on the LIO reports a velocity 3 m/s sideways with its usual (floored, 5 cm/s) sigma, as a
  // LIO that lost its map does. GNSS (1 cm, 1 Hz) holds the filter, so the NIS gate must reject those
  // updates and keep the Baseline near the truth; without the gate they pull it off.
  Fixture f = make_fixture(true);
  int n_lost = 0;
  for (auto& l : f.input.lio)
    if (l.t_s >= 30.0) {
      l.v_l_mps += l.q_l_b * Eigen::Vector3d(0.0, 3.0, 0.0);
      ++n_lost;
    }
  const MethodResult gated = run_method(MethodId::Baseline, f.input, EstimatorOptions{});
  EstimatorOptions off;
  off.lio_velocity_nis_gate = 0.0;
  const MethodResult ungated = run_method(MethodId::Baseline, f.input, off);
  ASSERT_FALSE(gated.failed || ungated.failed);
  const double e_gated = worst_position_error(gated, f.drive), e_ungated = worst_position_error(ungated, f.drive);
  std::printf("lost LIO: %d samples; rejected %.0f; worst position error gated %.4f m, ungated %.4f m\n", n_lost,
              summary_value(gated, "lio_rejected"), e_gated, e_ungated);
  EXPECT_GE(summary_value(gated, "lio_rejected"), 0.95 * n_lost);
  EXPECT_EQ(summary_value(ungated, "lio_rejected"), 0.0);
  EXPECT_LT(e_gated, 0.1);
  EXPECT_GT(e_ungated, 5.0 * e_gated);
}

TEST(Methods, NanInputIsReportedAsFailureNotCrash) {
  Fixture f = make_fixture(false);
  f.input.imu[3000].dvel_b_mps.x() = std::numeric_limits<double>::quiet_NaN();
  const MethodResult r = run_method(MethodId::GnssIns, f.input, EstimatorOptions{});
  EXPECT_TRUE(r.failed);
  EXPECT_FALSE(r.failure_reason.empty());
  ASSERT_FALSE(r.events.empty());
  EXPECT_EQ(r.events.back().kind, "failure");
  const MethodResult none = run_method(MethodId::LioOnly, EstimatorInput{}, EstimatorOptions{});
  EXPECT_TRUE(none.failed);
}

TEST(Methods, InvalidOptionsThrowNamingTheField) {
  EstimatorOptions o;
  o.output_rate_hz = 0.0;
  o.ekf.accel_vrw_mps_sqrt_h = -1.0;
  const auto bad = o.validate();
  ASSERT_GE(bad.size(), 2u);
  EXPECT_THROW(run_method(MethodId::GnssIns, EstimatorInput{}, o), std::runtime_error);
}

}  // namespace
}  // namespace winta::est

namespace winta::est {
namespace {

// The ablation flags reach their code paths: each ablation differs from winta_gil in exactly the
// way its name says, on the same input (the paper's ablation study needs nothing else to differ).
TEST(Methods, AblationsAndTheConsistentVariantReachTheirCodePaths) {
  Fixture f = make_fixture(true);
  f.input.heading_prior = {f.input.heading_prior.yaw_rad + 20.0 * kDegToRad, 30.0 * kDegToRad, std::nullopt};
  // two FLOAT epochs inside the startup window: the quality filter drops them (a window restart),
  // no_quality_filter keeps them
  for (auto& g : f.input.gnss)
    if (g.t_s == 8.0 || g.t_s == 9.0) g.status = GnssStatus::Float;
  const EstimatorOptions o;
  auto run = [&](MethodId id) {
    const MethodResult r = run_method(id, f.input, o);
    EXPECT_FALSE(r.failed) << to_string(id) << ": " << r.failure_reason;
    EXPECT_TRUE(r.winta.has_value()) << to_string(id);
    return r;
  };
  auto first_obs = [](const MethodResult& r) {
    for (const Event& e : r.events)
      if (e.kind == "heading_obs") return e;
    ADD_FAILURE() << "no heading_obs";
    return Event{};
  };
  const MethodResult full = run(MethodId::WintaGil);
  ASSERT_GE(full.winta->injections, 1);  // the paper's method injects its startup window
  const Event full_obs = first_obs(full);
  // half_weight: the same window, sigma x sqrt(2)
  const Event half_obs = first_obs(run(MethodId::HalfWeight));
  EXPECT_DOUBLE_EQ(half_obs.t_s, full_obs.t_s);
  EXPECT_NEAR(half_obs.values.at("sigma_deg"), full_obs.values.at("sigma_deg") * std::sqrt(2.0), 1e-9);
  EXPECT_DOUBLE_EQ(half_obs.values.at("psi_deg"), full_obs.values.at("psi_deg"));
  // no_quality_filter: the FLOAT epochs do not restart the window, so its first window is earlier
  const Event nqf_obs = first_obs(run(MethodId::NoQualityFilter));
  EXPECT_LT(nqf_obs.t_s, full_obs.t_s);
  // no_imu_comp: same window, different (uncompensated) pairs, so a different psi
  const Event nic_obs = first_obs(run(MethodId::NoImuComp));
  EXPECT_DOUBLE_EQ(nic_obs.t_s, full_obs.t_s);
  EXPECT_NE(nic_obs.values.at("psi_deg"), full_obs.values.at("psi_deg"));
  // winta_gil_consistent: the geometric floor and the discount make its sigma at least the paper's
  const MethodResult cons = run(MethodId::WintaGilConsistent);
  if (cons.winta->injections > 0) {
    EXPECT_GE(first_obs(cons).values.at("sigma_deg"), full_obs.values.at("sigma_deg") - 1e-12);
  } else {
    EXPECT_GE(cons.winta->rejections.at("not_informative"), 1);
  }
  // decisions are counted consistently with the events
  int obs_events = 0;
  for (const Event& e : full.events) obs_events += e.kind == "heading_obs";
  EXPECT_EQ(full.winta->injections, obs_events);
  EXPECT_EQ(static_cast<int>(full.winta->injected.size()), obs_events);
  int rejected = 0;
  for (const auto& [reason, n] : full.winta->rejections) rejected += n;
  EXPECT_EQ(full.winta->windows, full.winta->injections + rejected);
}

}  // namespace
}  // namespace winta::est

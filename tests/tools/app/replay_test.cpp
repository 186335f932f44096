// Replay of real logs (issue 6): description validation, and the bundled real car log when the
// data are present in ../shared (skipped with a message otherwise).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

#include "app/replay.h"
#include "app/replay_description.h"
#include "app/scenario_error.h"
#include "support/real_data.h"

namespace winta::app {
namespace {

const std::string kCar = std::string(WINTA_SOURCE_DIR) + "/scenarios/replay/rtklibexplorer_car.json";

std::string write_temp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "winta_replay_test";
  std::filesystem::create_directories(dir);
  const auto p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

TEST(ReplayDescription, BundledCarParsesAndPathsResolveAgainstTheFile) {
  const ReplayDescription d = load_replay_description(kCar);
  EXPECT_EQ(d.source.format, "rtklibexplorer");
  // ../../../shared from scenarios/replay is the shared folder next to the project.
  const auto expect = (std::filesystem::path(WINTA_SOURCE_DIR) / "../shared/data/real/rtklibexplorer-gnss-imu/drive_0708/imu_1934.csv")
                          .lexically_normal();
  EXPECT_EQ(std::filesystem::path(d.source.imu), expect);
  ASSERT_EQ(d.outages.size(), 1u);
  EXPECT_DOUBLE_EQ(d.outages[0].duration_s, 30.0);
  EXPECT_TRUE(d.estimator.options.ekf.estimate_scale_factors);
  EXPECT_DOUBLE_EQ(d.mounting.p_b_antenna_m.y(), -0.05);
}

TEST(ReplayDescription, UnknownKeyWrongTypeAndRangeAreScenarioErrors) {
  auto expect_error = [](const std::vector<SetOverride>& sets, const std::string& pointer) {
    try {
      load_replay_description(kCar, sets);
      ADD_FAILURE() << "no error for " << pointer;
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find(pointer), std::string::npos) << e.what();
    }
  };
  expect_error({parse_set_override("source.bogus=1")}, "/source/bogus");
  expect_error({parse_set_override("estimator.ekf.gyro_arw_deg_sqrt_h=-1")}, "/estimator/ekf/gyro_arw_deg_sqrt_h");
  expect_error({parse_set_override("estimator.ekf.nope=1")}, "/estimator/ekf/nope");
  expect_error({parse_set_override("initial_heading.source=\"magic\"")}, "/initial_heading/source");
  expect_error({parse_set_override("gnss.outages.0.duration_s=\"long\"")}, "/gnss/outages/0/duration_s");
}

TEST(ReplayDescription, ExtendsAndRelativePathsOfTheParent) {
  const std::string child = write_temp("child.json", "{\"extends\": \"" + kCar + "\", \"name\": \"child\"}");
  const ReplayDescription d = load_replay_description(child);
  EXPECT_EQ(d.name, "child");
  // The paths were set by the parent, so they resolve against the parent's folder.
  EXPECT_NE(d.source.imu.find("drive_0708/imu_1934.csv"), std::string::npos);
  EXPECT_EQ(d.source.imu.find("winta_replay_test"), std::string::npos);
}

TEST(ReplayDescription, RoundTripThroughResolvedJson) {
  const ReplayDescription d = load_replay_description(kCar);
  const nlohmann::json j = replay_to_json(d);
  EXPECT_EQ(j["estimator"]["ekf"]["estimate_scale_factors"], true);
  EXPECT_EQ(j["gnss"]["outages"][0]["start_s"], 100.0);
  const std::string again = write_temp("resolved.json", j.dump());
  const ReplayDescription d2 = load_replay_description(again);  // a resolved file is itself valid
  EXPECT_EQ(d2.outages.size(), 1u);
}

// Bounds from the real log (scenarios/replay/README.md, tools/app/replay_notes.md): gnss_ins over
// the 30 s outage at t = 100-130 s (braking + two 90 deg turns) with the bundled tuning (consistent
// noise, NHC 0.1 m/s) measured 2.55 m max / 1.04 m rms drift, and body yaw minus GNSS course
// 0.17 deg rms over 1559 fast epochs. Without the NHC it is 61 m / 1.3 deg.
// The bounds catch regressions: a lost NHC, a wrong IMU mounting (yaw off by 180 deg: 280 m) or
// clock (1.24 s off: 167 m).
constexpr double kMaxOutageDriftM = 10.0;
constexpr double kMaxHeadingRmsDeg = 1.0;

TEST(ReplayRealCar, GnssInsThirtySecondOutageAndHeadingAgreement) {
  ReplayDescription d = load_replay_description(kCar);
  WINTA_REQUIRE_REAL_DATA(std::filesystem::exists(d.source.imu) && std::filesystem::exists(d.source.gnss_pos),
                          "real log not present (" << d.source.imu << "): ../shared/data/real is not available here");
  d.estimator.methods = {"gnss_only", "gnss_ins", "baseline"};
  const ReplayResult r = execute_replay(d);
  EXPECT_GT(r.input.streams.imu.size(), 50000u);
  EXPECT_EQ(r.input.reference.all_gnss.size(), 2197u);
  EXPECT_EQ(r.input.reference.held_back.size(), 120u);  // 30 s at 4 Hz, all fixed there
  ASSERT_EQ(r.methods.size(), 3u);
  const MethodRun* ins = nullptr;
  for (const auto& m : r.methods) {
    if (m.name == "baseline") {
      EXPECT_FALSE(m.applicable);  // no LiDAR in this log: reported, not faked
      continue;
    }
    ASSERT_TRUE(m.applicable);
    EXPECT_FALSE(m.result.failed) << m.name << ": " << m.result.failure_reason;
    for (const auto& s : m.result.trajectory.samples) {
      ASSERT_TRUE(s.p_n_m.allFinite()) << m.name << " t=" << s.t_s;
      ASSERT_TRUE(s.q_n_b.coeffs().allFinite()) << m.name << " t=" << s.t_s;
    }
    if (m.name == "gnss_ins") ins = &m;
  }
  ASSERT_NE(ins, nullptr);
  const double drift = ins->fix_metrics.outage_max_drift_m;
  const double rms = ins->fix_metrics.outage_rms_drift_m;
  const double hdg = ins->fix_metrics.heading_vs_course_rms_deg;
  std::cout << "gnss_ins: outage max drift " << drift << " m, rms " << rms << " m; heading vs course rms " << hdg
            << " deg, median " << ins->fix_metrics.heading_vs_course_median_deg << " deg over "
            << ins->fix_metrics.heading_vs_course_count << " epochs\n";
  EXPECT_LT(drift, kMaxOutageDriftM);
  EXPECT_LE(rms, drift);
  EXPECT_GT(drift, 0.05);  // 30 s of free inertial drift on a MEMS IMU is never centimetres
  EXPECT_LT(hdg, kMaxHeadingRmsDeg);
  EXPECT_GT(ins->fix_metrics.heading_vs_course_count, 500u);
}

// The NHC is what bounds the drift on this log (replay_notes.md): without it the same outage
// drifts tens of metres (measured ~90 m with the consistent noise model).
TEST(ReplayRealCar, WithoutNhcTheOutageDriftIsTiltDominated) {
  ReplayDescription d = load_replay_description(kCar);
  WINTA_REQUIRE_REAL_DATA(std::filesystem::exists(d.source.imu) && std::filesystem::exists(d.source.gnss_pos),
                          "real log not present (" << d.source.imu << "): ../shared/data/real is not available here");
  d.estimator.methods = {"gnss_ins"};
  d.estimator.options.nhc_sigma_mps = 0.0;
  const ReplayResult r = execute_replay(d);
  ASSERT_EQ(r.methods.size(), 1u);
  const double drift = r.methods[0].fix_metrics.outage_max_drift_m;
  std::cout << "gnss_ins without NHC: outage max drift " << drift << " m\n";
  EXPECT_GT(drift, 30.0);
}

}  // namespace
}  // namespace winta::app

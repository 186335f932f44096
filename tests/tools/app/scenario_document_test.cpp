// Loading scenario documents: extends chains, deep merge, --set parsing and provenance.
#include "app/scenario_document.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/scenario_error.h"

namespace winta::app {
namespace {
namespace fs = std::filesystem;

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("winta_doc_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
  fs::path dir_;
};

TEST_F(TempDir, ExtendsDeepMergesChildOverParent) {
  write("base/parent.json", R"({"name":"p","gnss":{"rate_hz":1,"outages":[{"start_s":1,"duration_s":2}]},"imu":{"preset":"hg4930"}})");
  const std::string child = write("child.json", R"({"extends":"base/parent.json","gnss":{"rate_hz":5}})");
  const ScenarioDocument d = load_scenario_document(child);
  EXPECT_EQ(d.resolved["gnss"]["rate_hz"], 5);
  EXPECT_EQ(d.resolved["gnss"]["outages"].size(), 1u);  // kept from the parent
  EXPECT_EQ(d.resolved["imu"]["preset"], "hg4930");
  EXPECT_FALSE(d.resolved.contains("extends"));
  // Errors name the file that set the value.
  EXPECT_NE(d.source_of("/gnss/rate_hz").find("child.json"), std::string::npos);
  EXPECT_NE(d.source_of("/imu/preset").find("parent.json"), std::string::npos);
}

TEST_F(TempDir, ArraysReplaceInsteadOfMerging) {
  write("p.json", R"({"gnss":{"outages":[{"start_s":1,"duration_s":2},{"start_s":5,"duration_s":2}]}})");
  const std::string c = write("c.json", R"({"extends":"p.json","gnss":{"outages":[{"start_s":9,"duration_s":1}]}})");
  EXPECT_EQ(load_scenario_document(c).resolved["gnss"]["outages"].size(), 1u);
}

TEST_F(TempDir, ExtendsCycleIsRefusedNamingExtends) {
  write("a.json", R"({"extends":"b.json"})");
  const std::string b = write("b.json", R"({"extends":"a.json"})");
  try {
    load_scenario_document(b);
    FAIL() << "cycle accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.pointer(), "/extends");
    EXPECT_NE(std::string(e.what()).find("cycle"), std::string::npos);
  }
}

TEST_F(TempDir, MissingParentNamesTheReferringFile) {
  const std::string c = write("c.json", R"({"extends":"nope.json"})");
  try {
    load_scenario_document(c);
    FAIL() << "missing parent accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.pointer(), "/extends");
    EXPECT_NE(e.file().find("c.json"), std::string::npos);
  }
}

TEST_F(TempDir, SyntaxErrorGivesLineAndColumn) {
  const std::string c = write("c.json", "{\n  \"name\": \"x\",\n  \"duration_s\": ,\n}\n");
  try {
    load_scenario_document(c);
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
}

TEST_F(TempDir, NonFiniteNumbersAreRefused) {
  const std::string c = write("c.json", R"({"name":"x","duration_s":1e999})");
  try {
    load_scenario_document(c);
    FAIL();
  } catch (const ScenarioError& e) {
    // The JSON parser stops before a pointer exists; the message names the token and its line.
    EXPECT_NE(std::string(e.what()).find("1e999"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("line 1"), std::string::npos) << e.what();
  }
}

TEST(SetOverride, ParsesJsonLiteralsAndStrings) {
  const SetOverride a = parse_set_override("gnss.outages=[{\"start_s\":30,\"duration_s\":20}]");
  EXPECT_EQ(a.pointer, "/gnss/outages");
  ASSERT_TRUE(a.value.is_array());
  EXPECT_EQ(a.value[0]["start_s"], 30);
  const SetOverride b = parse_set_override("imu.preset=hg4930");
  EXPECT_EQ(b.value, "hg4930");
  const SetOverride c = parse_set_override("gnss.outages.0.start_s=12.5");
  EXPECT_EQ(c.pointer, "/gnss/outages/0/start_s");
  EXPECT_DOUBLE_EQ(c.value.get<double>(), 12.5);
  EXPECT_THROW(parse_set_override("no_equals_sign"), ScenarioError);
}

TEST_F(TempDir, SetOverridesApplyAfterExtendsAndAreNamedInErrors) {
  const std::string c = write("c.json", R"({"name":"x","duration_s":10})");
  const ScenarioDocument d = load_scenario_document(c, {parse_set_override("duration_s=20")});
  EXPECT_EQ(d.resolved["duration_s"], 20);
  EXPECT_NE(d.source_of("/duration_s").find("--set duration_s=20"), std::string::npos);
}

TEST(SetOverride, AnElementOfAnAbsentArrayNeedsTheWholeArrayFirst) {
  ScenarioDocument d;
  d.file = "s.json";
  d.resolved = nlohmann::json::parse(R"({"name":"x","duration_s":10,"gnss":{"outages":[{"start_s":1,"duration_s":2}]}})");
  try {
    apply_overrides(d, {parse_set_override("calibration_error.lidar_rpy_deg.2=0.5")});
    ADD_FAILURE() << "created [null, null, 0.5]";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.pointer(), "/calibration_error/lidar_rpy_deg") << e.what();
    EXPECT_NE(std::string(e.what()).find("whole array"), std::string::npos) << e.what();
  }
  const ScenarioDocument whole = apply_overrides(d, {parse_set_override("calibration_error.lidar_rpy_deg=[0,0,0]"),
                                                     parse_set_override("calibration_error.lidar_rpy_deg.2=0.5")});
  EXPECT_EQ(whole.resolved["calibration_error"]["lidar_rpy_deg"], nlohmann::json::parse("[0,0,0.5]"));
  // existing arrays keep taking an element, or one appended
  const ScenarioDocument appended = apply_overrides(d, {parse_set_override("gnss.outages.1.start_s=5")});
  EXPECT_EQ(appended.resolved["gnss"]["outages"][1]["start_s"], 5);
}

}  // namespace
}  // namespace winta::app

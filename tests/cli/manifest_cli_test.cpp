#include "safepath/app/manifest.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>

#include "safepath/core/unit_store.hpp"
#include "safepath/scenario/scenario.hpp"
#include "support/temp_dir.hpp"

namespace safepath::app {
namespace {

TEST(ManifestDriver, RecordsCodeSettingsTruthHashesAndUnits) {
  safepath::testing::TempDir dir;
  const std::string out = dir.file("manifest.json");
  ASSERT_EQ(std::system((std::string(SAFEPATH_BINARY_DIR) + "/bench/manifest --out " + out + " --since 0 2>/dev/null").c_str()), 0);
  std::ifstream in(out);
  const nlohmann::json m = nlohmann::json::parse(in);
  const auto& code = m["code_settings"];
  // From the describe() lists: the code's defaults nested as the structs nest.
  const auto& defaults = code["study::CodeDefaults"];
  for (const char* key : {"connectivity", "goal_radius", "range", "rewire_factor"})
    EXPECT_TRUE(defaults["planner"][key].is_number()) << key;
  EXPECT_TRUE(defaults["obstacle_threshold"].is_number());
  EXPECT_TRUE(defaults["follow"]["lookahead_m"].is_number());
  EXPECT_TRUE(defaults["follow"]["goal_capture"].is_boolean());
  EXPECT_TRUE(defaults["queries"]["count"].is_number());
  EXPECT_TRUE(code["study::KernelStudyConfig"]["survey"]["max_range_m"].is_number());
  EXPECT_TRUE(code["study::KernelStudyConfig"]["regret"]["turns"].is_array());
  EXPECT_EQ(code["study::KernelStudyConfig"]["inference"], "exact");
  EXPECT_TRUE(code["study::PathStudyConfig"]["dilation_m"].is_number());
  EXPECT_FALSE(code["study::PathStudyConfig"].contains("out_dir")) << "a place field is the machine's, not the code's";
  EXPECT_TRUE(code["study::SurveyStudyConfig"]["rule"]["epsilon"].is_number());
  EXPECT_TRUE(code["results_versions"]["paths"].is_number());
  ASSERT_EQ(m["scenarios"].size(), 6u);
  EXPECT_EQ(m["scenarios"]["c"]["truth_hash"], scenario::load_scenario("c", SAFEPATH_SCENARIO_DIR).truth.content_hash());
  EXPECT_TRUE(m["units"].is_array());
  // Byte-identical for the same inputs.
  const std::string again = dir.file("again.json");
  ASSERT_EQ(std::system((std::string(SAFEPATH_BINARY_DIR) + "/bench/manifest --out " + again + " --since 0 2>/dev/null").c_str()), 0);
  EXPECT_EQ(safepath::testing::slurp(out), safepath::testing::slurp(again));
}

}  // namespace
}  // namespace safepath::app

#include "safepath/scenario/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "safepath/field/esri_ascii.hpp"
#include "safepath/core/atomic_file.hpp"
#include "safepath/core/error.hpp"
#include "safepath/scenario/generator.hpp"
#include "support/temp_dir.hpp"

namespace safepath::scenario {
namespace {

using safepath::testing::TempDir;

TEST(MakeScenariosTool, CheckPassesOnTheCommittedFilesAndFailsOnAChangedOne) {
  TempDir dir;
  auto r = safepath::testing::run_tool("make_scenarios", "--check", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = safepath::testing::run_tool("make_scenarios", "--out " + dir.path().string() + " --scenarios e --size 32", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  dir.write("e.json", "{}");
  r = safepath::testing::run_tool("make_scenarios", "--check --out " + dir.path().string() + " --scenarios e --size 32", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("e.json"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace safepath::scenario

#include "safepath/survey/lawnmower.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "safepath/core/error.hpp"
#include "safepath/scenario/generator.hpp"
#include "support/temp_dir.hpp"

namespace safepath::survey {
namespace {

TEST(SurveyTool, WritesObservationsAndIsDeterministic) {
  safepath::testing::TempDir dir;
  const std::string out = dir.path().string();
  auto r = safepath::testing::run_tool("survey", "--scenarios c --turns 3 --out " + out + "/1", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = safepath::testing::run_tool("survey", "--scenarios c --turns 3 --out " + out + "/2", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto one = safepath::testing::slurp(out + "/1/survey_c_observations.csv");
  EXPECT_EQ(one.rfind("x_m,y_m,value,n_samples\n", 0), 0u);
  EXPECT_EQ(one, safepath::testing::slurp(out + "/2/survey_c_observations.csv"));
  r = safepath::testing::run_tool("survey", "--scenarios nowhere.asc --out " + out, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nowhere.asc"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace safepath::survey

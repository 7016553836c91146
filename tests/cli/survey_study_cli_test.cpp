// The online survey study's driver and summary (docs/design.md §4.11):
// determinism of its CSVs, its resume and unit check, and the readings of a
// trace (the stop, the safety-first order, the state at a distance).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "safepath/study/analysis/survey_summary.hpp"
#include "support/temp_dir.hpp"

namespace safepath::study {
namespace {

namespace fs = std::filesystem;
using safepath::testing::run_tool;
using safepath::testing::TempDir;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kSmall = "--scenarios b --seeds 2 --strategies lawnmower,path_aware --bin 10 --draws 16 --jobs 1 "
                           "--budget-fraction 0.15 ";

TEST(SurveyStudy, TheSameSeedWritesTheSameCsvsAndARerunResumesEveryUnit) {
  TempDir d;
  const std::string one = d.path().string() + "/one", two = d.path().string() + "/two";
  auto r = run_tool("survey_study", kSmall + "--out " + one + " --tables " + one + "/t", d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_tool("survey_study", kSmall + "--out " + two + " --tables " + two + "/t", d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"survey_study.csv", "survey_tracks.csv", "survey_plans.csv", "survey_curves.csv", "t/survey_study.md"})
    EXPECT_EQ(slurp(one + "/" + f), slurp(two + "/" + f)) << f;
  const std::string csv = slurp(one + "/survey_study.csv");
  EXPECT_NE(csv.find(",b#2,2,matern3,path_aware,"), std::string::npos);  // seed 2 runs on realisation 2
  // A rerun computes nothing and writes the same bytes.
  r = run_tool("survey_study", kSmall + "--out " + one + " --tables " + one + "/t", d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("0 units computed"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(one + "/survey_study.csv"), csv);
  // The unit check passes for these settings and fails for others.
  r = run_tool("survey_study", kSmall + "--out " + one + " --tables " + one + "/t --check-units", d);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = run_tool("survey_study", kSmall + "--out " + one + " --tables " + one + "/t --check-units --epsilon 0.2", d);
  EXPECT_EQ(r.exit_code, 1) << r.err;
}

}  // namespace
}  // namespace safepath::study

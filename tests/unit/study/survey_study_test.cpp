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
using safepath::testing::TempDir;

const std::string kSmall = "--scenarios b --seeds 2 --strategies lawnmower,path_aware --bin 10 --draws 16 --jobs 1 "
                           "--budget-fraction 0.15 ";

SurveyRow row(const std::string& safety, double regret, double cp, double spread, double distance = 0) {
  SurveyRow r;
  r.safety = safety, r.relative_regret = regret, r.crossing_probability = cp, r.path_crossing_probability = cp;
  r.relative_spread = spread, r.planned = safety != "unsolved", r.distance_m = distance;
  r.unsafe_m = safety == "unsafe" ? 3 : 0, r.margin_m = safety == "margin" ? 2 : 0;
  return r;
}

TEST(SurveySummary, TheStopIsTheFirstLegTheRuleHoldsForAsManyLegsAsAsked) {
  const std::vector<SurveyRow> t{row("safe", 0, 0.5, 0.1), row("safe", 0, 0.01, 0.01), row("safe", 0, 0.2, 0.01),
                                 row("safe", 0, 0.01, 0.01), row("safe", 0, 0.01, 0.01)};
  EXPECT_EQ(stop_index(t, {{0.05, 0.02}, 1, false}), 1);
  EXPECT_EQ(stop_index(t, {{0.05, 0.02}, 2, false}), 4);
  EXPECT_EQ(stop_index(t, {{0.3, 0.02}, 3, false}), 3);
  EXPECT_EQ(stop_index(t, {{0.005, 0.02}, 1, false}), -1);
}

TEST(SurveySummary, OutcomesCompareSafetyFirstAndAFailedPlanNeverBeatsASafeOne) {
  EXPECT_LT(compare_outcomes(row("safe", 0.5, 0, 0), row("margin", 0, 0, 0)), 0);
  EXPECT_LT(compare_outcomes(row("margin", 0, 0, 0), row("unsafe", 0, 0, 0)), 0);
  EXPECT_LT(compare_outcomes(row("unsafe", 0, 0, 0), row("unsolved", 0, 0, 0)), 0);
  EXPECT_LT(compare_outcomes(row("safe", 0.01, 0, 0), row("safe", 0.02, 0, 0)), 0);
  EXPECT_EQ(compare_outcomes(row("safe", 0.01, 0, 0), row("safe", 0.01 + 1e-12, 0, 0)), 0);
  EXPECT_TRUE(good_plan(row("safe", 0.02, 0, 0)));
  EXPECT_FALSE(good_plan(row("safe", 0.021, 0, 0)));
  EXPECT_FALSE(good_plan(row("margin", 0, 0, 0)));
}

TEST(SurveySummary, TheStateAtADistanceIsTheLastLegWithinIt) {
  const std::vector<SurveyRow> t{row("unsafe", 0, 1, 1, 100), row("safe", 0.1, 1, 1, 250), row("safe", 0, 0, 0, 400)};
  EXPECT_EQ(at_distance(t, 50), nullptr);
  EXPECT_EQ(at_distance(t, 100), &t[0]);
  EXPECT_EQ(at_distance(t, 399), &t[1]);
  EXPECT_EQ(at_distance(t, 1e9), &t[2]);
}

}  // namespace
}  // namespace safepath::study

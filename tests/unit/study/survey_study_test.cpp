// The online survey study's driver and summary (docs/design.md §4.11):
// determinism of its CSVs, its resume and unit check, and the readings of a
// trace (the stop, the safety-first order, the state at a distance).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "safepath/study/analysis/survey_summary.hpp"
#include "safepath/study/report/survey_tables.hpp"
#include "safepath/study/schema/survey_study.hpp"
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
  r.corridor_sensed = 1;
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

// path_aware stops after one leg of 100 m; variance's first leg ends at 200 m,
// so at path_aware's stop variance has no plan to compare with. That field is
// no comparator, not a win (the paired table once counted it as better).
TEST(SurveySummary, AMissingComparatorRowIsNotAWin) {
  TempDir dir;
  const std::string header = schema::survey_study::schema().header() + "\n";
  const auto line = [](const std::string& strategy, int legs, double distance, const std::string& safety) {
    std::ostringstream o;
    o << "c,c#1,1,matern3," << strategy << "," << legs << "," << distance << ",0," << distance / 1000 << ",0.1,1,"
      << "0,0,0,1," << safety << ",100,100,0,0,0,1\n";
    return o.str();
  };
  dir.write("survey_study.csv", header + line("lawnmower", 1, 150, "unsafe") + line("lawnmower", 2, 1000, "safe") +
                                    line("path_aware", 1, 100, "safe") + line("variance", 1, 200, "safe"));
  fs::create_directories(dir.file("tables"));
  write_survey_tables(dir.path().string(), dir.file("tables"), {});
  const std::string md = safepath::testing::slurp(dir.file("tables/survey_study.md"));
  EXPECT_NE(md.find("| no comparator |"), std::string::npos) << md;
  // fields 1: better 0, equal 0, worse 0, no comparator 1.
  EXPECT_NE(md.find("| matern3 | path_aware | variance (equal distance) | 1 | 0 | 0 | 0 | 1 |"), std::string::npos) << md;
  // Against lawnmower_stop at its own stop (the lawnmower's first leg, unsafe): path_aware's safe plan is better.
  EXPECT_NE(md.find("| matern3 | path_aware | lawnmower_stop (own stop) | 1 | 1 | 0 | 0 | 0 |"), std::string::npos) << md;
  EXPECT_EQ(paired_outcome(row("safe", 0, 0, 0), nullptr), PairOutcome::Missing);
  EXPECT_EQ(paired_outcome(row("unsafe", 0, 0, 0), nullptr), PairOutcome::Missing);
  const SurveyRow other = row("margin", 0, 0, 0);
  EXPECT_EQ(paired_outcome(row("safe", 0, 0, 0), &other), PairOutcome::Better);
}

// One survey_study.csv row: one leg of 100 m on `field` (a family's "c#3",
// whose scenario is before the '#', or a fixed field, its own scenario)
// ending in `safety`.
std::string one_leg_row(const std::string& field, const std::string& strategy, const std::string& safety) {
  std::ostringstream o;
  o << field.substr(0, field.find('#')) << "," << field << ",1,matern3," << strategy << ",1,100,0,0.1,0.1,1,0,0,0,1,"
    << safety << ",100,100,0,0,0,1\n";
  return o.str();
}

// The survey tables' markdown from these rows (survey_study.csv's header added).
std::string survey_markdown(const TempDir& dir, const std::string& rows) {
  dir.write("survey_study.csv", schema::survey_study::schema().header() + "\n" + rows);
  fs::create_directories(dir.file("tables"));
  write_survey_tables(dir.path().string(), dir.file("tables"), {});
  return safepath::testing::slurp(dir.file("tables/survey_study.md"));
}

// Fields of one family are one cluster's evidence: path_aware wins on five
// fields of c and loses on one field each of two other families. Over fields
// that is 5 to 2; by cluster 1 to 2, and the table gives both.
TEST(SurveySummary, ThePairedTestByClusterGivesAFamilyOneVote) {
  TempDir dir;
  std::string rows;
  for (int k = 1; k <= 5; ++k)
    rows += one_leg_row("c#" + std::to_string(k), "path_aware", "safe") +
            one_leg_row("c#" + std::to_string(k), "variance", "unsafe");
  for (const char* f : {"a#1", "b#1"}) rows += one_leg_row(f, "path_aware", "unsafe") + one_leg_row(f, "variance", "safe");
  const std::string md = survey_markdown(dir, rows);
  // p over fields P(X >= 5 | 7, 1/2) = 0.2266; by cluster P(X >= 1 | 3, 1/2) = 0.875.
  EXPECT_NE(md.find("| matern3 | path_aware | variance (equal distance) | 7 | 5 | 0 | 2 | 0 | 0.2266 | 0.8750 (1 / 2 of 3) |"),
            std::string::npos)
      << md;
}

// Windows of one raster are one cluster (scenario::cluster_of), against the
// other strategies and against the straight line alike: three ETOPO5 windows
// where path_aware wins and one other real field where it loses are 3 to 1
// over fields, 1 to 1 by cluster.
TEST(SurveySummary, WindowsOfOneRasterVoteAsOneCluster) {
  TempDir dir;
  std::string rows;
  for (const char* f : {"etopo_hawaii", "etopo_azores", "etopo_atlantic"})
    rows += one_leg_row(f, "path_aware", "safe") + one_leg_row(f, "variance", "unsafe") + one_leg_row(f, "straight", "unsafe");
  rows += one_leg_row("vancouver", "path_aware", "unsafe") + one_leg_row("vancouver", "variance", "safe") +
          one_leg_row("vancouver", "straight", "safe");
  const std::string md = survey_markdown(dir, rows);
  EXPECT_NE(md.find("| matern3 | path_aware | variance (equal distance) | 4 | 3 | 0 | 1 | 0 | 0.3125 | 0.7500 (1 / 1 of 2) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| matern3 | path_aware | straight line (no survey) | 4 | 3 | 0 | 1 | 0 | 0.3125 | 0.7500 (1 / 1 of 2) |"),
            std::string::npos)
      << md;
}

// The curves over distance from traces that start at leg 0 (distance 0): the
// state at each share is the last leg within it, so a lawnmower whose plan is
// unsafe at its first leg (10 % of the distance) and good from its second (60 %)
// is good at the shares from 60 % on and not before; the straight baseline
// (no survey) has no curve and no point in survey_saved.csv.
TEST(SurveySummary, CurvesReadEachShareFromTheLastLegWithinIt) {
  TempDir dir;
  const std::string header = schema::survey_study::schema().header() + "\n";
  const auto line = [](const std::string& strategy, int legs, double distance, const std::string& safety) {
    std::ostringstream o;
    o << "c,c#1,1,matern3," << strategy << "," << legs << "," << distance << ",0," << distance / 1000 << ",0.1,1,"
      << (legs ? "0.5,0.5,0.5" : "nan,nan,nan") << ",0," << safety << ",100,100,0," << (safety == "safe" ? 0 : 3)
      << ",0,1\n";
    return o.str();
  };
  dir.write("survey_study.csv", header + line("lawnmower", 0, 0, "unsafe") + line("lawnmower", 1, 100, "unsafe") +
                                    line("lawnmower", 2, 600, "safe") + line("lawnmower", 3, 1000, "safe") +
                                    line("straight", 0, 0, "safe"));
  fs::create_directories(dir.file("tables"));
  write_survey_tables(dir.path().string(), dir.file("tables"), {});
  const std::string curves = safepath::testing::slurp(dir.file("survey_curves.csv"));
  std::istringstream in(curves);
  std::string row;
  std::getline(in, row);  // header: kernel,strategy,fraction,fields,regret_q25,regret_median,regret_q75,good_rate,unsafe_rate
  int points = 0;
  while (std::getline(in, row)) {
    ++points;
    std::vector<std::string> c;
    std::stringstream cells(row);
    for (std::string x; std::getline(cells, x, ',');) c.push_back(x);
    ASSERT_EQ(c.size(), 9u) << row;
    EXPECT_EQ(c[1], "lawnmower") << row;
    const double share = std::stod(c[2]);
    EXPECT_EQ(std::stod(c[7]), share + 1e-9 >= 0.6 ? 1.0 : 0.0) << row;
    EXPECT_EQ(std::stod(c[8]), share + 1e-9 >= 0.6 ? 0.0 : 1.0) << row;
  }
  EXPECT_EQ(points, 50);
  EXPECT_EQ(safepath::testing::slurp(dir.file("survey_saved.csv")).find("straight"), std::string::npos);
}

// Calibration on constructed plans with known outcomes: four stated at 0.02
// of which one entered the dilated truth (and it crossed the truth too), two
// stated at 0.3 of which both entered (one only the margin), one at 1 (the
// top bin is closed), and rows with no plan or no stated probability left out.
TEST(SurveySummary, CalibrationBinsTheStatedProbabilityAgainstWhatThePlansDid) {
  std::vector<SurveyRow> rows;
  const auto add = [&](double cp, double margin_m, double unsafe_m, bool planned = true) {
    SurveyRow r = row("safe", 0, cp, 0);
    r.margin_m = margin_m, r.unsafe_m = unsafe_m, r.planned = planned;
    rows.push_back(r);
  };
  for (int i = 0; i < 3; ++i) add(0.02, 0, 0);
  add(0.02, 4, 1);
  add(0.3, 2, 0);
  add(0.3, 6, 3);
  add(1.0, 0, 0);
  add(kNaN, 5, 5);             // leg 0 or the straight line: no stated probability
  add(0.001, 5, 5, false);     // no plan
  std::vector<const SurveyRow*> ptrs;
  for (const auto& r : rows) ptrs.push_back(&r);
  const std::vector<CalibrationBin> bins = calibration(ptrs);
  ASSERT_EQ(bins.size(), 6u);
  EXPECT_EQ(bins[0].n, 0);
  EXPECT_EQ(bins[1].n, 4);  // [0.01, 0.05)
  EXPECT_EQ(bins[1].entered, 1);
  EXPECT_EQ(bins[1].unsafe, 1);
  EXPECT_DOUBLE_EQ(bins[1].mean_stated, 0.02);
  EXPECT_EQ(bins[4].n, 2);  // [0.2, 0.5)
  EXPECT_EQ(bins[4].entered, 2);
  EXPECT_EQ(bins[4].unsafe, 1);
  EXPECT_EQ(bins[5].n, 1);  // [0.5, 1]
  EXPECT_EQ(bins[5].entered, 0);
  int total = 0;
  for (const auto& b : bins) total += b.n;
  EXPECT_EQ(total, 7);
}

}  // namespace
}  // namespace safepath::study

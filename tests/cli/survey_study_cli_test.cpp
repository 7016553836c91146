// The online survey study's driver and summary (docs/design.md §4.11):
// determinism of its CSVs, its resume and unit check, and the readings of a
// trace (the stop, the safety-first order, the state at a distance).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "safepath/io/csv.hpp"
#include "safepath/plan/astar.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/problem/queries.hpp"
#include "safepath/scenario/scenario.hpp"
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
  for (const char* f : {"survey_study.csv", "survey_tracks.csv", "survey_plans.csv", "survey_risk.csv", "survey_curves.csv",
                        "t/survey_study.md"})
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

// The risk-aware plans: at each unit's end a row per kappa (0, the plan on
// the mean, and the study's), the kappa-0 row scored exactly as the trace's
// last leg, and the summary's table beside the others.
TEST(SurveyStudy, RiskAwarePlansStandBesideTheFinalPlanOnTheMean) {
  TempDir d;
  const std::string out = d.path().string() + "/out";
  const auto r = run_tool("survey_study", kSmall + "--kappas 1.5,3 --out " + out + " --tables " + out + "/t", d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::TextTable risk = io::read_text_csv(out + "/survey_risk.csv");
  const io::TextTable trace = io::read_text_csv(out + "/survey_study.csv");
  const auto at = [](const io::TextTable& t, std::size_t row, const char* c) { return t.rows[row][t.column_index(c)]; };
  int finals = 0;
  for (std::size_t i = 0; i < risk.rows.size(); ++i) {
    if (at(risk, i, "plan") != "final" || at(risk, i, "kappa") != "0") continue;
    ++finals;
    // The kappa 1.5 and 3 rows follow it.
    ASSERT_LT(i + 2, risk.rows.size());
    EXPECT_EQ(at(risk, i + 1, "kappa"), "1.5");
    EXPECT_EQ(at(risk, i + 2, "kappa"), "3");
    // The trace's last leg of the same unit.
    std::size_t last = trace.rows.size();
    for (std::size_t j = 0; j < trace.rows.size(); ++j)
      if (at(trace, j, "strategy") == at(risk, i, "strategy") && at(trace, j, "field") == at(risk, i, "field"))
        last = j;
    ASSERT_LT(last, trace.rows.size());
    EXPECT_EQ(at(trace, last, "legs"), at(risk, i, "legs"));
    for (const char* c : {"safety", "cost", "oracle_cost", "relative_regret", "unsafe_m", "margin_m"})
      EXPECT_EQ(at(trace, last, c), at(risk, i, c)) << c << " of " << at(risk, i, "strategy");
  }
  EXPECT_EQ(finals, 2);  // lawnmower and path_aware on b#2; the straight line has no model
  EXPECT_NE(slurp(out + "/t/survey_study.md").find("### Risk-aware plans"), std::string::npos);
  const auto bad = run_tool("survey_study", kSmall + "--kappas -1 --out " + out, d);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("--kappas"), std::string::npos) << bad.err;
}

// Every trace starts at leg 0 with the prior plan (A* on the GP before any
// data: mean 0, every cell free), scored on the truth like every other plan,
// with the rule not read; and the straight baseline has its one row, rated as
// the field's query 0 is.
TEST(SurveyStudy, EachTraceStartsWithThePriorPlanAndTheStraightLineStandsBeside) {
  TempDir d;
  const std::string out = d.path().string() + "/out";
  const auto r = run_tool("survey_study", kSmall + "--out " + out + " --tables " + out + "/t", d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::TextTable t = io::read_text_csv(out + "/survey_study.csv");
  const std::size_t strategy = t.column_index("strategy"), legs = t.column_index("legs"),
                    distance = t.column_index("distance_m"), cp = t.column_index("crossing_probability"),
                    rule = t.column_index("rule_met"), cost = t.column_index("cost"), regret = t.column_index("relative_regret"),
                    safety = t.column_index("safety");
  // The prior plan's cost on the truth, by hand: A* on an all-zero field, held to A*'s own cost on the dilated truth.
  const scenario::Scenario b = scenario::load_study_field("b", 2, SAFEPATH_SCENARIO_DIR);
  field::Field zero = b.truth;
  for (double& v : zero.values()) v = 0.0;
  const plan::AStarOptions astar{0.75, 8};
  const plan::PlanResult prior = plan::plan_astar(plan::cost_field(zero), b.start, b.goal, astar);
  ASSERT_EQ(prior.status, plan::PlanStatus::Solved);
  const double prior_cost = plan::astar_path_cost(plan::cost_field(b.truth), prior.path, astar);
  std::string previous;
  int traces = 0, straight = 0;
  for (const auto& row : t.rows) {
    if (row[strategy] == "straight") {
      ++straight;
      EXPECT_EQ(row[legs], "0");
      const problem::Difficulty diff = problem::rate_query(b, plan::cost_field(b.truth), {0, b.start, b.goal});
      EXPECT_EQ(row[safety], diff.straight_safety);
      EXPECT_EQ(row[regret], io::format_number(diff.straight_relative_regret));
      continue;
    }
    if (row[strategy] != previous) {  // a trace's first row
      ++traces;
      previous = row[strategy];
      EXPECT_EQ(row[legs], "0") << row[strategy];
      EXPECT_EQ(row[distance], "0") << row[strategy];
      EXPECT_EQ(row[cp], "nan") << row[strategy];
      EXPECT_EQ(row[rule], "0") << row[strategy];
      EXPECT_EQ(row[cost], io::format_number(prior_cost)) << row[strategy];
    } else {
      EXPECT_NE(row[legs], "0") << row[strategy];
    }
  }
  EXPECT_EQ(traces, 2);    // lawnmower, path_aware
  EXPECT_EQ(straight, 1);  // one field, one kernel
}

}  // namespace
}  // namespace safepath::study

// A field's start-goal queries (problem/queries.hpp): drawn deterministically
// from the field's seed, query 0 the scenario's own, every endpoint free
// beyond the dilation and joined on the truth, rated by the one truth scorer,
// and the committed files what a fresh draw writes.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "safepath/core/error.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/problem/queries.hpp"
#include "safepath/scenario/generator.hpp"
#include "safepath/scenario/scenario.hpp"
#include "support/temp_dir.hpp"

using namespace safepath;
using namespace safepath::problem;

namespace {

// A user's field: `cols` x `rows` 1 m cells of value `level`, corner-to-corner query 0.
scenario::Scenario flat_field(int cols, int rows, double level) {
  scenario::Scenario s;
  s.id = "flat";
  s.truth = field::Field(cols, rows, 1.0);
  for (double& v : s.truth.values()) v = level;
  scenario::set_default_start_goal(s);
  return s;
}

}  // namespace

TEST(Queries, SameFieldSameQueriesAndQueryZeroIsTheScenarios) {
  const scenario::Scenario c = scenario::load_scenario("c", SAFEPATH_SCENARIO_DIR);
  const std::vector<RatedQuery> a = draw_queries(c), b = draw_queries(c);
  ASSERT_EQ(a.size(), 16u);
  EXPECT_EQ(queries_csv(a), queries_csv(b));
  EXPECT_EQ(a[0].query.start.x, c.start.x);
  EXPECT_EQ(a[0].query.start.y, c.start.y);
  EXPECT_EQ(a[0].query.goal.x, c.goal.x);
  EXPECT_EQ(a[0].query.goal.y, c.goal.y);
  EXPECT_EQ(a[0].query.start.heading, c.start.heading);
  // Another realisation of the family draws other queries.
  const scenario::Scenario c2 = scenario::realisation_of(c, 2);
  EXPECT_NE(queries_csv(draw_queries(c2)), queries_csv(a));
}

TEST(Queries, EndpointsAreFreeBeyondTheDilationSeparatedAndJoined) {
  const QueryRules rules;
  for (const std::string id : {"a", "c", "e"}) {
    const scenario::Scenario s = scenario::load_scenario(id, SAFEPATH_SCENARIO_DIR);
    const plan::CostField truth_cost = plan::cost_field(s.truth);
    const std::vector<RatedQuery> qs = draw_queries(s, rules);
    ASSERT_EQ(qs.size(), static_cast<std::size_t>(rules.count)) << id;
    for (const RatedQuery& r : qs) {
      const Query& q = r.query;
      SCOPED_TRACE(id + " query " + std::to_string(q.index));
      EXPECT_FALSE(truth_cost.is_blocked(q.start.x, q.start.y));
      EXPECT_FALSE(truth_cost.is_blocked(q.goal.x, q.goal.y));
      // Free beyond the dilation: no truth cell at or above the threshold within 5 m.
      for (const field::Pose& p : {q.start, q.goal})
        for (int dr = -5; dr <= 5; ++dr)
          for (int dc = -5; dc <= 5; ++dc) {
            const double x = p.x + dc, y = p.y + dr;
            if (std::hypot(dc, dr) > 4.5 || !s.truth.contains(x, y)) continue;
            EXPECT_LT(s.truth.sample(x, y), plan::kObstacleThreshold + 1e-12);
          }
      if (q.index > 0) {
        EXPECT_GE(std::hypot(q.goal.x - q.start.x, q.goal.y - q.start.y), 128.0);
        for (double v : {q.start.x, q.start.y, q.goal.x, q.goal.y}) EXPECT_TRUE(v >= 10 && v <= 246) << v;
      }
      EXPECT_TRUE(std::isfinite(r.difficulty.oracle_cost));  // joined on the truth
      EXPECT_GE(r.difficulty.oracle_detour, 1.0 - 1e-12);
    }
  }
}

TEST(Queries, AtLeastHalfAreHardWhereTheFieldHasObstaclesAndEveryPrefixKeepsTheShare) {
  for (const std::string id : {"a", "b", "c", "g", "h"}) {
    const std::vector<RatedQuery> qs = draw_queries(scenario::load_scenario(id, SAFEPATH_SCENARIO_DIR));
    const double share = hard_share(qs);
    if (id != "b") {
      EXPECT_GE(share, 0.5) << id;  // b has no obstacle: its hard queries are the costly detours
    }
    // A study taking the first k queries gets at least its share of the hard
    // ones (up to the one query of rounding), whatever k.
    int hard = 0;
    for (std::size_t k = 0; k < qs.size(); ++k) {
      hard += qs[k].difficulty.hard();
      EXPECT_GE(hard + 1, static_cast<int>(std::floor(share * static_cast<double>(k + 1))))
          << id << " first " << k + 1;
      EXPECT_EQ(qs[k].query.index, static_cast<int>(k));
    }
  }
}

TEST(Queries, AFieldWithoutObstaclesHasNoUnsafeOrHardStraightLine) {
  // On a flat field the straight line is the cheapest path there is: it can
  // undercut the oracle's grid path but never lose to it.
  const scenario::Scenario s = flat_field(96, 96, 0.3);
  const std::vector<RatedQuery> qs = draw_queries(s, {8, 10.0, 0.5, 0.5, 20, 0.75});
  ASSERT_EQ(qs.size(), 8u);
  for (const RatedQuery& r : qs) {
    EXPECT_EQ(r.difficulty.straight_safety, "safe");
    EXPECT_LE(r.difficulty.straight_relative_regret, 1e-12);
    EXPECT_FALSE(r.difficulty.hard());
  }
}

TEST(Queries, TheStraightLineIsScoredAsByHand) {
  // 64 x 64 cells of 0.2 with a wall of complexity 1 on columns 30-33 from
  // row 20 up. Query A runs along row y = 10.5, under the wall: its cost is
  // l (1 + alpha c) = 44 x (1 + 0.75 x 0.2) = 50.6 and it is safe. Query B
  // runs along y = 40.5 through the wall: 4 m inside the truth's obstacle,
  // 4 + 2 x 5 = 14 m inside the dilated truth's, cost infinite: unsafe, hard.
  scenario::Scenario s = flat_field(64, 64, 0.2);
  for (int r = 20; r < 64; ++r)
    for (int c = 30; c < 34; ++c) s.truth.at(c, r) = 1.0;
  const plan::CostField truth_cost = plan::cost_field(s.truth);
  const Query a{1, {10.5, 10.5, 0.0}, {54.5, 10.5, 0.0}}, b{2, {10.5, 40.5, 0.0}, {54.5, 40.5, 0.0}};
  const Difficulty da = rate_query(s, truth_cost, a);
  EXPECT_EQ(da.straight_safety, "safe");
  EXPECT_NEAR(da.straight_cost, 44 * (1 + 0.75 * 0.2), 1e-9);
  EXPECT_NEAR(da.oracle_detour, 1.0, 1e-12);
  EXPECT_FALSE(da.hard());
  const Difficulty db = rate_query(s, truth_cost, b);
  EXPECT_EQ(db.straight_safety, "unsafe");
  EXPECT_TRUE(std::isinf(db.straight_cost));
  EXPECT_TRUE(std::isinf(db.straight_relative_regret));
  EXPECT_GT(db.oracle_detour, 1.0);
  EXPECT_TRUE(db.hard());
  const TruthScore score = score_on_truth({b.start.position(), b.goal.position()}, s.truth, truth_cost, db.straight_cost);
  EXPECT_NEAR(score.unsafe_m, 4.0, 0.26);  // steps of at most 0.25 m
  EXPECT_NEAR(score.margin_m, 14.0, 0.51);
}

TEST(Queries, AGoalInAnObstacleOrCutOffIsRefusedNamingFieldAndQuery) {
  scenario::Scenario s = flat_field(64, 64, 0.2);
  s.grid_path = "walled.asc";
  for (int r = 0; r < 64; ++r)
    for (int c = 30; c < 34; ++c) s.truth.at(c, r) = 1.0;  // a wall from edge to edge
  const plan::CostField truth_cost = plan::cost_field(s.truth);
  try {
    rate_query(s, truth_cost, {3, {10.5, 10.5, 0.0}, {31.5, 40.5, 0.0}});
    FAIL() << "a goal inside the wall was accepted";
  } catch (const core::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("walled.asc"), std::string::npos) << m;
    EXPECT_NE(m.find("query 3"), std::string::npos) << m;
    EXPECT_NE(m.find("goal"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  try {
    draw_queries(s);  // query 0 runs corner to corner, across the wall
    FAIL() << "a field with no safe path was accepted";
  } catch (const core::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("query 0"), std::string::npos) << m;
    EXPECT_NE(m.find("no safe path"), std::string::npos) << m;
  }
}

TEST(Queries, FileRoundTripsAndBadFilesNameTheLine) {
  const scenario::Scenario s = scenario::load_scenario("a", SAFEPATH_SCENARIO_DIR);
  const std::vector<RatedQuery> qs = draw_queries(s);
  const std::vector<Query> back = parse_queries(queries_csv(qs), "a.queries.csv");
  ASSERT_EQ(back.size(), qs.size());
  for (std::size_t i = 0; i < qs.size(); ++i) {
    EXPECT_EQ(back[i].start.x, qs[i].query.start.x);
    EXPECT_EQ(back[i].goal.y, qs[i].query.goal.y);
    EXPECT_NEAR(back[i].start.heading, qs[i].query.start.heading, 1e-7);
  }
  const std::string header =
      "query,start_x,start_y,start_heading_deg,goal_x,goal_y,goal_heading_deg,straight_safety,"
      "straight_relative_regret,oracle_detour,hard\n";
  EXPECT_THROW(parse_queries(header, "empty.csv"), core::InputError);
  try {
    parse_queries(header + "0,10,10,45,246,246,45,safe,0,1,0\n2,10,10,45,246,246,45,safe,0,1,0\n", "gap.csv");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gap.csv: line 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_queries(header + "0,ten,10,45,246,246,45,safe,0,1,0\n", "bad.csv"), core::InputError);
}

TEST(Queries, CommittedFilesAreWhatAFreshDrawWrites) {
  for (const auto& info : scenario::builtin_scenarios()) {
    const scenario::Scenario s = scenario::load_scenario(std::string(1, info.id), SAFEPATH_SCENARIO_DIR);
    ASSERT_EQ(queries_path(s), std::string(SAFEPATH_SCENARIO_DIR) + "/" + info.id + ".queries.csv");
    EXPECT_EQ(safepath::testing::slurp(queries_path(s)), queries_csv(draw_queries(s))) << info.id;
  }
  // A generated realisation has no file: its queries are drawn.
  const scenario::Scenario a = scenario::load_study_field("a", 2, SAFEPATH_SCENARIO_DIR);
  EXPECT_EQ(queries_path(a), "");
}

TEST(Queries, AHandWrittenFileBesideAUsersGridIsRead) {
  safepath::testing::TempDir dir;
  scenario::Scenario s = flat_field(64, 64, 0.2);
  s.grid_path = dir.file("mine.asc");
  ASSERT_EQ(queries_path(s), dir.file("mine.queries.csv"));
  dir.write("mine.queries.csv",
                          "query,start_x,start_y,start_heading_deg,goal_x,goal_y,goal_heading_deg,straight_safety,"
                          "straight_relative_regret,oracle_detour,hard\n"
                          "0,10,10,45,54,54,45,,,,\n1,12.5,50.5,0,50.5,12.5,-45,,,,\n");
  const std::vector<RatedQuery> qs = field_queries(s);
  ASSERT_EQ(qs.size(), 2u);
  EXPECT_EQ(qs[1].query.start.x, 12.5);
  EXPECT_EQ(qs[1].difficulty.straight_safety, "safe");  // rated anew
}

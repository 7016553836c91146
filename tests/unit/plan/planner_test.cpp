// The planner registry and properties every registered planner must have,
// run over planner_names() so a planner added by a planners.def line is
// covered without editing this file; then Informed RRT* in particular.
#include "safepath/plan/planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>

#include "safepath/core/error.hpp"
#include "safepath/plan/path_objective.hpp"
#include "safepath/plan/rrtstar.hpp"
#include "support/plan_fixtures.hpp"

namespace safepath::plan {
namespace {

const Pose kStart{10, 50, 0};
const Pose kGoal{90, 50, 0};

PlannerSettings small_settings(std::uint64_t seed = 7) {
  PlannerSettings s;
  s.turning_radius = 8.0;
  s.iterations = 1200;
  s.seed = seed;
  s.range = 30;
  return s;
}

TEST(PlannerRegistry, ListsThePlannersDefLinesInOrderWithTheirTitles) {
  const auto names = planner_names();
  ASSERT_GE(names.size(), 3u);
  EXPECT_EQ(names[0], "astar");
  EXPECT_EQ(names[1], "rrtstar");
  EXPECT_EQ(names[2], "informed_rrtstar");
  EXPECT_EQ(planner_title("astar"), "A*");
  EXPECT_EQ(planner_title("rrtstar"), "RRT*");
  EXPECT_EQ(planner_title("informed_rrtstar"), "Informed RRT*");
  EXPECT_EQ(planner_title("not_a_planner"), "not_a_planner");
  for (const auto& n : names) EXPECT_FALSE(planner_description(n).empty()) << n;
}

TEST(PlannerRegistry, AnUnknownNameIsAnInputErrorListingTheRegisteredOnes) {
  try {
    check_planners({"astar", "dijkstra"}, "--planners");
    ADD_FAILURE() << "no error";
  } catch (const core::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--planners"), std::string::npos) << m;
    EXPECT_NE(m.find("'dijkstra'"), std::string::npos) << m;
    for (const auto& n : planner_names()) EXPECT_NE(m.find(n), std::string::npos) << m;
  }
  EXPECT_THROW(make_planner("prm"), core::InputError);
  EXPECT_THROW(plan_path("", CostField(test::bump_field(20)), {2, 2, 0}, {18, 18, 0}, 1.0, {}), core::InputError);
  EXPECT_NO_THROW(check_planners(planner_names(), "--planners"));
}

TEST(PlannerRegistry, RefusesTakenOrBadNames) {
  const PlannerFactory factory = [] { return make_planner("astar"); };
  EXPECT_THROW(register_planner("astar", "A*", "shadow", factory), std::invalid_argument);
  EXPECT_THROW(register_planner("Has Space", "x", "bad", factory), std::invalid_argument);
  EXPECT_THROW(register_planner("a,b", "x", "bad", factory), std::invalid_argument);
  EXPECT_THROW(register_planner("", "x", "bad", factory), std::invalid_argument);
  EXPECT_THROW(register_planner("no_factory", "x", "bad", nullptr), std::invalid_argument);
}

class EveryPlanner : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPlanner, SolvedPathIsCollisionFreeFromStartToGoal) {
  const CostField cf(test::block_field(100), 5.0, 0.9);
  const PlanResult r = plan_path(GetParam(), cf, kStart, kGoal, 0.75, small_settings());
  ASSERT_EQ(r.status, PlanStatus::Solved);
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_EQ(r.path.front().x, kStart.x);
  EXPECT_EQ(r.path.front().y, kStart.y);
  EXPECT_LE(std::hypot(r.path.back().x - kGoal.x, r.path.back().y - kGoal.y), 1e-9);
  for (std::size_t i = 1; i < r.path.size(); ++i)
    for (int k = 0; k <= 8; ++k) {
      const double x = r.path[i - 1].x + (r.path[i].x - r.path[i - 1].x) * k / 8.0;
      const double y = r.path[i - 1].y + (r.path[i].y - r.path[i - 1].y) * k / 8.0;
      ASSERT_FALSE(cf.is_blocked(x, y)) << GetParam() << " at " << x << "," << y;
    }
  EXPECT_TRUE(std::isfinite(r.cost));
  EXPECT_GE(r.cost, std::hypot(kGoal.x - kStart.x, kGoal.y - kStart.y));  // never below the chord
}

TEST_P(EveryPlanner, SameSeedGivesTheIdenticalPathAlsoInParallel) {
  // Two threads plan at once, each with other runs before it: OMPL's global
  // seeding would make the second run differ; every RNG is seeded per run.
  const CostField cf(test::block_field(100), 5.0, 0.9);
  const PlanResult reference = plan_path(GetParam(), cf, kStart, kGoal, 0.75, small_settings(3));
  ASSERT_EQ(reference.status, PlanStatus::Solved);
  PlanResult in_thread[2];
  std::thread workers[2];
  for (int t = 0; t < 2; ++t)
    workers[t] = std::thread([&, t] {
      plan_path(GetParam(), cf, kStart, kGoal, 0.75, small_settings(10 + t));
      in_thread[t] = plan_path(GetParam(), cf, kStart, kGoal, 0.75, small_settings(3));
    });
  for (auto& w : workers) w.join();
  for (const PlanResult& r : in_thread) {
    ASSERT_EQ(r.path.size(), reference.path.size()) << GetParam();
    for (std::size_t i = 0; i < r.path.size(); ++i) {
      EXPECT_EQ(r.path[i].x, reference.path[i].x);
      EXPECT_EQ(r.path[i].y, reference.path[i].y);
    }
    EXPECT_EQ(r.cost, reference.cost);
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryPlanner, ::testing::ValuesIn(planner_names()),
                         [](const auto& info) { return info.param; });

TEST(InformedRrtStar, CostIsThePathObjectiveOfItsPolylineAndSeedsDiffer) {
  const CostField cf(test::block_field(100), 5.0, 0.9);
  double first = 0;
  for (std::uint64_t seed : {1, 2, 3, 4}) {
    const PlanResult r = plan_path("informed_rrtstar", cf, kStart, kGoal, 0.75, small_settings(seed));
    ASSERT_EQ(r.status, PlanStatus::Solved) << seed;
    EXPECT_EQ(r.iterations, 1200);
    // Its own cost (along the Dubins curves) against the polyline form on the
    // dilated field, 1 m chords: within 1 %.
    const PolylineIntegral p = PathObjective::polyline(r.path, cf.dilated(), 0.25);
    const double polyline_cost = PathObjective(0.75).cost(p.length_m, p.chi);
    EXPECT_NEAR(r.cost, polyline_cost, 0.01 * polyline_cost) << seed;
    if (seed == 1) first = r.cost;
    else EXPECT_NE(r.cost, first) << seed;  // seeds explore differently: the determinism test is not vacuous
  }
}

TEST(InformedRrtStar, SlowFocusedSamplesBeatUniformOnesOnAnOpenField) {
  // An open plain, start and goal 80 m apart: once a path is found, the
  // informed set is a thin ellipse around the chord, so the same budget
  // refines the path more than uniform samples over the whole field do.
  // Compared over seeds (each run is deterministic), on the mean.
  const CostField cf(field::Field(100, 100, 1.0, 0.0, 0.0, 0.1), 5.0, 0.9);
  double uniform = 0, informed = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    PlannerSettings s = small_settings(seed);
    s.iterations = 1500;
    const PlanResult u = plan_path("rrtstar", cf, kStart, kGoal, 0.75, s);
    const PlanResult i = plan_path("informed_rrtstar", cf, kStart, kGoal, 0.75, s);
    ASSERT_EQ(u.status, PlanStatus::Solved) << seed;
    ASSERT_EQ(i.status, PlanStatus::Solved) << seed;
    uniform += u.cost;
    informed += i.cost;
  }
  // The optimum is the straight line, 80 m at 1 + 0.75 * 0.1 per metre;
  // informed samples get well over twice as close to it on average.
  const double optimum = 6 * 80 * (1 + 0.75 * 0.1);
  EXPECT_GE(informed, optimum - 1e-9);
  EXPECT_LT(informed - optimum, 0.5 * (uniform - optimum)) << informed / 6 << " vs " << uniform / 6;
}

TEST(InformedRrtStar, InformedSamplingNeedsTheComplexityObjective) {
  const CostField cf(test::bump_field(100), 5.0, 0.9);
  RrtStarOptions o = rrtstar_options(0.75, small_settings());
  o.sampling = RrtSampling::Informed;
  o.objective = RrtObjective::PathLength;
  EXPECT_THROW(plan_rrtstar(cf, kStart, kGoal, o), core::InputError);
}

}  // namespace
}  // namespace safepath::plan

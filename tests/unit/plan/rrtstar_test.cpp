#include "safepath/plan/rrtstar.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "safepath/core/error.hpp"
#include "support/plan_fixtures.hpp"

namespace safepath::plan {
namespace {

RrtStarOptions small_options(unsigned iterations, std::uint64_t seed = 7) {
  RrtStarOptions o;
  o.alpha = 0.75;
  o.turning_radius = 8.0;
  o.iterations = iterations;
  o.seed = seed;
  o.range = 30;
  return o;
}

const Pose kStart{10, 50, 0};
const Pose kGoal{90, 50, 0};

TEST(RrtStar, PathIsCollisionFreeAndStartsAndEndsWhereAsked) {
  const CostField cf(test::block_field(100), 5.0, 0.9);
  const PlanResult r = plan_rrtstar(cf, kStart, kGoal, small_options(1500));
  ASSERT_EQ(r.status, PlanStatus::Solved);
  EXPECT_EQ(r.iterations, 1500);
  EXPECT_DOUBLE_EQ(r.path.front().x, kStart.x);
  EXPECT_DOUBLE_EQ(r.path.front().y, kStart.y);
  // The goal pose itself, as A*'s paths end, not a tree state up to the goal radius short of it.
  EXPECT_LE(std::hypot(r.path.back().x - kGoal.x, r.path.back().y - kGoal.y), 1e-9);
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    // Output points are <= 1 m apart along the curve; check between them too.
    EXPECT_LE(std::hypot(r.path[i].x - r.path[i - 1].x, r.path[i].y - r.path[i - 1].y), 1.0 + 1e-9);
    for (int k = 0; k <= 4; ++k) {
      const double x = r.path[i - 1].x + (r.path[i].x - r.path[i - 1].x) * k / 4.0;
      const double y = r.path[i - 1].y + (r.path[i].y - r.path[i - 1].y) * k / 4.0;
      ASSERT_FALSE(cf.is_blocked(x, y)) << x << "," << y;
    }
  }
  EXPECT_TRUE(std::isfinite(r.cost));
}

TEST(RrtStar, EveryPathEndsAtTheGoalPoseAndIsCostedToIt) {
  const CostField cf(test::block_field(100), 5.0, 0.9);
  for (std::uint64_t seed : {1, 2, 3, 4, 5})
    for (double heading : {0.0, 1.5, -2.5}) {
      const Pose goal{90, 50, heading};
      RrtStarOptions o = small_options(1200, seed);
      const PlanResult r = plan_rrtstar(cf, kStart, goal, o);
      ASSERT_EQ(r.status, PlanStatus::Solved) << seed << " " << heading;
      const std::size_t n = r.path.size();
      ASSERT_GE(n, 3u);
      EXPECT_LE(std::hypot(r.path[n - 1].x - goal.x, r.path[n - 1].y - goal.y), 1e-9) << seed << " " << heading;
      // Arriving along the goal heading: the last 1 m chord of a curve of
      // radius 8 m turns at most 1/8 rad away from the tangent.
      const double arrive = std::atan2(r.path[n - 1].y - r.path[n - 2].y, r.path[n - 1].x - r.path[n - 2].x);
      EXPECT_LT(std::abs(std::remainder(arrive - heading, 2 * M_PI)), 0.13) << seed << " " << heading;
      // The planner's cost covers the whole returned path, the final curve
      // included: it matches l + alpha * chi of the polyline on the dilated
      // field (trapezoid on 1 m chords vs along the curve: well under 1 %).
      const PolylineIntegral p = PathObjective::polyline(r.path, cf.dilated(), 0.25);
      const double polyline_cost = PathObjective(o.alpha).cost(p.length_m, p.chi);
      EXPECT_NEAR(r.cost, polyline_cost, 0.01 * polyline_cost) << seed << " " << heading;
    }
}

TEST(RrtStar, CostNeverRisesWithTheBudgetForAFixedSeed) {
  const CostField cf(test::block_field(100), 5.0, 0.9);
  double prev = std::numeric_limits<double>::infinity();
  for (unsigned it : {600u, 1200u, 2500u}) {
    const PlanResult r = plan_rrtstar(cf, kStart, kGoal, small_options(it));
    ASSERT_EQ(r.status, PlanStatus::Solved) << it;
    EXPECT_LE(r.cost, prev + 1e-9) << it;
    prev = r.cost;
  }
}

TEST(RrtStar, SameSeedGivesTheIdenticalPathWhateverRanBefore) {
  const CostField cf(test::block_field(100), 5.0, 0.9);
  const PlanResult a = plan_rrtstar(cf, kStart, kGoal, small_options(800, 3));
  const PlanResult other = plan_rrtstar(cf, kStart, kGoal, small_options(800, 4));
  const PlanResult b = plan_rrtstar(cf, kStart, kGoal, small_options(800, 3));
  ASSERT_EQ(a.status, PlanStatus::Solved);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].x, b.path[i].x);
    EXPECT_EQ(a.path[i].y, b.path[i].y);
  }
  EXPECT_EQ(a.cost, b.cost);
  // A different seed explores differently (the check above is not vacuous).
  EXPECT_NE(a.cost, other.cost);
}

TEST(RrtStar, ComplexityWeightSteersAwayFromTheBump) {
  // Same seed and budget: with alpha = 2 the planner's path crosses less
  // complexity than the one that only minimises Dubins length, and is longer.
  const CostField cf(test::bump_field(100), 0.0, 0.9);
  RrtStarOptions o = small_options(2500);
  o.alpha = 0;
  o.objective = RrtObjective::PathLength;
  const PlanResult shortest = plan_rrtstar(cf, kStart, kGoal, o);
  o.alpha = 2;
  o.objective = RrtObjective::Complexity;
  const PlanResult safe = plan_rrtstar(cf, kStart, kGoal, o);
  ASSERT_EQ(shortest.status, PlanStatus::Solved);
  ASSERT_EQ(safe.status, PlanStatus::Solved);
  auto chi = [&](const Path& p) {
    double s = 0;
    for (std::size_t i = 1; i < p.size(); ++i)
      s += std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y) * 0.5 *
           (cf.dilated().sample(p[i]) + cf.dilated().sample(p[i - 1]));
    return s;
  };
  EXPECT_LT(chi(safe.path), 0.8 * chi(shortest.path));
  EXPECT_GT(safe.cost, 0);
  auto len = [](const Path& p) {
    double s = 0;
    for (std::size_t i = 1; i < p.size(); ++i) s += std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
    return s;
  };
  EXPECT_GT(len(safe.path), len(shortest.path));
}

TEST(RrtStar, ReportsAnExhaustedBudgetWhenTheGoalIsUnreachable) {
  field::Field f(60, 60, 1.0, 0, 0, 0.1);
  for (int r = 0; r < 60; ++r) f.at(30, r) = 1.0;
  const CostField cf(f, 2.0, 0.9);
  const PlanResult r = plan_rrtstar(cf, {10, 30, 0}, {50, 30, 0}, small_options(300));
  EXPECT_EQ(r.status, PlanStatus::BudgetExhausted);
  EXPECT_TRUE(r.path.empty());
  EXPECT_EQ(to_string(r.status), "budget_exhausted");
}

TEST(RrtStar, RejectsBadRequests) {
  const CostField cf(test::block_field(100), 5.0, 0.9);
  RrtStarOptions o = small_options(100);
  EXPECT_THROW(plan_rrtstar(cf, {-5, 50, 0}, kGoal, o), core::InputError);
  EXPECT_THROW(plan_rrtstar(cf, kStart, {50, 50, 0}, o), core::InputError);
  o.alpha = -1;
  EXPECT_THROW(plan_rrtstar(cf, kStart, kGoal, o), core::InputError);
  o = small_options(100);
  o.turning_radius = 0;
  EXPECT_THROW(plan_rrtstar(cf, kStart, kGoal, o), core::InputError);
  o = small_options(0);
  EXPECT_THROW(plan_rrtstar(cf, kStart, kGoal, o), core::InputError);
  o = small_options(100);
  o.check_spacing = 2;  // docs/design.md §4.4: motions checked at <= 1 m
  EXPECT_THROW(plan_rrtstar(cf, kStart, kGoal, o), core::InputError);
}

}  // namespace
}  // namespace safepath::plan

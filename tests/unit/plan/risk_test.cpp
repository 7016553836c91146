// The risk-aware planners' field (plan/risk.hpp): its obstacles are the cells
// whose marginal chance of exceeding the threshold is above 1 - Phi(kappa)
// (checked against the normal tail by erfc, not by the formula it is built
// from), kappa 0 is the plan on the mean, a planner handed it keeps out of
// uncertain ground the mean calls passable, and bad input is refused.
#include "safepath/plan/risk.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "safepath/core/error.hpp"
#include "safepath/plan/astar.hpp"
#include "safepath/plan/cost_field.hpp"

namespace safepath::plan {
namespace {

double normal_tail(double z) { return 0.5 * std::erfc(z / std::sqrt(2.0)); }  // P(Z > z)

TEST(Risk, ItsObstaclesAreTheCellsLikelierThanOneMinusPhiKappaToExceedTheThreshold) {
  field::Field mean(40, 30, 1.0), sd(40, 30, 1.0);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1), s(0, 0.4);
  for (std::size_t i = 0; i < mean.size(); ++i) mean.values()[i] = u(rng), sd.values()[i] = s(rng);
  for (double kappa : {0.5, kRiskKappa, 3.0}) {
    const CostField cost(upper_quantile(mean, sd, kappa), 0.0, kObstacleThreshold);
    int checked = 0, obstacles = 0;
    for (int r = 0; r < mean.rows(); ++r)
      for (int c = 0; c < mean.cols(); ++c) {
        const double m = mean.at(c, r), v = sd.at(c, r);
        const double chance = normal_tail((kObstacleThreshold - m) / v), allowed = normal_tail(kappa);
        if (std::abs(chance - allowed) < 1e-9) continue;  // on the boundary either reading holds
        ++checked, obstacles += chance > allowed;
        EXPECT_EQ(cost.is_obstacle(c, r), chance > allowed) << "kappa " << kappa << " mean " << m << " sd " << v;
      }
    EXPECT_GT(checked, 1000);
    EXPECT_GT(obstacles, 20) << kappa;  // both kinds of cell are tested
    EXPECT_LT(obstacles, checked - 20) << kappa;
  }
}

TEST(Risk, KappaZeroIsTheMeanClampedAndEveryValueStaysAComplexity) {
  field::Field mean(5, 4, 2.0), sd(5, 4, 2.0, 0, 0, 0.5);
  for (std::size_t i = 0; i < mean.size(); ++i) mean.values()[i] = -0.5 + 0.1 * static_cast<double>(i);
  const field::Field q0 = upper_quantile(mean, sd, 0), q3 = upper_quantile(mean, sd, 3);
  for (std::size_t i = 0; i < mean.size(); ++i) {
    EXPECT_EQ(q0.values()[i], std::clamp(mean.values()[i], 0.0, 1.0));
    EXPECT_GE(q3.values()[i], q0.values()[i]);
    EXPECT_LE(q3.values()[i], 1.0);
  }
  EXPECT_EQ(q3.cell_size(), 2.0);
}

// A wall the mean calls passable (0.5 < 0.9) but the GP is unsure of, with a
// gap at the east end: A* on the mean crosses it; on mu + kappa*sigma it goes
// round through the gap.
TEST(Risk, APlannerOnTheQuantileKeepsOutOfGroundTheMeanCallsPassable) {
  const int n = 60;
  field::Field mean(n, n, 1.0, 0, 0, 0.1), sd(n, n, 1.0);
  for (int c = 0; c < n - 12; ++c)
    for (int r = 28; r < 32; ++r) mean.at(c, r) = 0.5, sd.at(c, r) = 0.3;
  const Pose start{5, 5, 0}, goal{5, 55, 0};
  const auto crosses_wall = [&](const Path& p) {  // sampled every 0.1 m along each segment
    for (std::size_t i = 1; i < p.size(); ++i)
      for (int k = 0; k <= 100; ++k) {
        const double x = p[i - 1].x + (p[i].x - p[i - 1].x) * k / 100, y = p[i - 1].y + (p[i].y - p[i - 1].y) * k / 100;
        if (y > 28 && y < 32 && x < n - 12) return true;
      }
    return false;
  };
  const PlanResult on_mean = plan_astar(CostField(upper_quantile(mean, sd, 0), 0.0), start, goal, {0.75, 8});
  const PlanResult on_quantile = plan_astar(CostField(upper_quantile(mean, sd, kRiskKappa), 0.0), start, goal, {0.75, 8});
  ASSERT_EQ(on_mean.status, PlanStatus::Solved);
  ASSERT_EQ(on_quantile.status, PlanStatus::Solved);
  EXPECT_TRUE(crosses_wall(on_mean.path));
  EXPECT_FALSE(crosses_wall(on_quantile.path));
  EXPECT_GT(field::polyline_length(on_quantile.path), field::polyline_length(on_mean.path) + 40);
}

TEST(Risk, RefusesANegativeOrNonFiniteKappaAndAnSdOfAnotherShape) {
  const field::Field mean(4, 4, 1.0), sd(4, 4, 1.0), other(4, 5, 1.0);
  EXPECT_THROW(upper_quantile(mean, sd, -0.1), core::InputError);
  EXPECT_THROW(upper_quantile(mean, sd, NAN), core::InputError);
  EXPECT_THROW(upper_quantile(mean, sd, INFINITY), core::InputError);
  EXPECT_THROW(upper_quantile(mean, other, 1), core::InputError);
  EXPECT_THROW(check_kappa(-1, "--kappas"), core::InputError);
  EXPECT_NO_THROW(check_kappa(0, "--kappas"));
  // Each quantile factor is another plan per query: the list is bounded.
  EXPECT_NO_THROW(check_kappas(std::vector<double>(kMaxKappas, 1.0), "--kappas"));
  EXPECT_THROW(check_kappas(std::vector<double>(kMaxKappas + 1, 1.0), "--kappas"), core::InputError);
  EXPECT_THROW(check_kappas({1.0, -2.0}, "--kappas"), core::InputError);
}

}  // namespace
}  // namespace safepath::plan

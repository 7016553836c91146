#include "safepath/plan/path_objective.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "safepath/core/error.hpp"
#include "support/plan_fixtures.hpp"

namespace safepath::plan {
namespace {

// chi by brute force: midpoint rule with a million steps per segment on the
// bilinear field, independent of PathObjective's step rule and sum order.
double brute_chi(const std::vector<field::Point>& path, const field::Field& f) {
  const long n = 1000000;
  double chi = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const field::Point a = path[i - 1], b = path[i];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    double sum = 0;
    for (long k = 0; k < n; ++k) {
      const double t = (k + 0.5) / n;
      sum += f.sample(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y));
    }
    chi += sum * len / n;
  }
  return chi;
}

// The step rule every discretisation along a path shares (segment_steps),
// against the formula each caller wrote before it was defined once: the
// planners, sample_dubins and the metrics rounded ceil(len / spacing) up to
// at least 1 step; the online survey's path points subtracted 1e-9 first.
// Lengths on, just above and between whole multiples of the spacing.
TEST(SegmentSteps, GivesEachCallerTheCountItsOwnFormulaGave) {
  const double spacings[] = {0.25, 1.0, 2.5};
  const double lengths[] = {0.0, 1e-12, 0.3, 1.0, 1.0 + 1e-12, 2.5, 7.5 + 1e-10, 10.0, 12.0, 334.2, 1e4};
  for (double s : spacings)
    for (double l : lengths) {
      SCOPED_TRACE("length " + std::to_string(l) + ", spacing " + std::to_string(s));
      EXPECT_EQ(segment_steps(l, s), std::max(1L, static_cast<long>(std::ceil(l / s))));
      EXPECT_EQ(segment_steps(l, s, 1e-9), std::max(1L, static_cast<long>(std::ceil(l / s - 1e-9))));
    }
  // By hand: a whole multiple is that many steps, a bit more is one more
  // unless the slack absorbs it, nothing is still one step.
  EXPECT_EQ(segment_steps(10.0, 1.0), 10);
  EXPECT_EQ(segment_steps(10.5, 1.0), 11);
  EXPECT_EQ(segment_steps(12.0, 2.5), 5);
  EXPECT_EQ(segment_steps(0.0, 1.0), 1);
  EXPECT_EQ(segment_steps(3.0 + 1e-12, 1.0), 4);
  EXPECT_EQ(segment_steps(3.0 + 1e-12, 1.0, 1e-9), 3);
}

// sample_dubins takes its count from the rule: steps + 1 points, ends included.
TEST(SegmentSteps, SetTheNumberOfPointsSampleDubinsReturns) {
  DubinsCurve straight;
  straight.turning_radius = 1.0;
  straight.segment = {0.0, 10.5, 0.0};  // 10.5 m east
  EXPECT_EQ(sample_dubins(straight, 1.0).size(), static_cast<std::size_t>(segment_steps(10.5, 1.0) + 1));
  EXPECT_EQ(sample_dubins(straight, 1.0).size(), 12u);
  EXPECT_EQ(sample_dubins(straight, 3.5).size(), 4u);
}

TEST(PathObjective, PolylineMatchesABruteForceIntegralOnASmallField) {
  const field::Field f = test::random_field(6, 5, 11, 2.0);  // 12 m x 10 m, 2 m cells
  const std::vector<field::Point> path{{0.5, 0.5}, {11.0, 3.0}, {6.0, 9.5}, {6.0, 9.5}, {1.2, 4.4}};
  const PolylineIntegral fine = PathObjective::polyline(path, f, 0.01);
  const double brute = brute_chi(path, f);
  // The trapezoid's error on a piecewise-bilinear field shrinks with the step
  // squared; at 1 cm it is far below 1e-4 of chi.
  EXPECT_NEAR(fine.chi, brute, 1e-4 * brute);
  EXPECT_NEAR(fine.length_m, field::polyline_length(path), 1e-12);
  // A coarser step is still close, and not identical (the step is honoured).
  const PolylineIntegral coarse = PathObjective::polyline(path, f, 1.0);
  EXPECT_NEAR(coarse.chi, brute, 0.02 * brute);
  EXPECT_NE(coarse.chi, fine.chi);
  EXPECT_GE(fine.max_c, f.sample(path.front()));
  EXPECT_LE(fine.max_c, f.max_value());
}

TEST(PathObjective, PolylineIsExactOnAFieldLinearAlongThePath) {
  // c = 0.01 x + 0.02 y between cell centres: bilinear interpolation is exact
  // there, so the trapezoid is exact for any step.
  field::Field f(20, 20, 1.0);
  for (int r = 0; r < 20; ++r)
    for (int c = 0; c < 20; ++c) f.at(c, r) = 0.01 * (c + 0.5) + 0.02 * (r + 0.5);
  const std::vector<field::Point> path{{1, 1}, {15, 4}};
  const double len = std::hypot(14.0, 3.0);
  const double exact = len * (0.01 * 8 + 0.02 * 2.5);  // length times c at the midpoint
  EXPECT_NEAR(PathObjective::polyline(path, f, 3.0).chi, exact, 1e-12);
  const PathObjective g(2.0);
  EXPECT_NEAR(g.cost(len, exact), len + 2.0 * exact, 1e-12);
}

TEST(PathObjective, CurveMatchesABruteForceIntegralAlongTheDubinsCurve) {
  const field::Field f = test::bump_field(100);
  const DubinsCurve curve = dubins_shortest({20, 30, 0.3}, {70, 60, 2.0}, 12.0);
  const long n = 200000;
  double sum = 0;
  for (long k = 0; k < n; ++k) sum += f.sample(curve.at((k + 0.5) * curve.length() / n).position());
  const double chi = sum * curve.length() / n;
  const PathObjective g(0.75);
  const double expected = curve.length() + 0.75 * chi;
  EXPECT_NEAR(g.curve(curve, f, 0.05), expected, 1e-5 * expected);
  EXPECT_NEAR(g.curve(curve, f, 1.0), expected, 2e-3 * expected);
  // alpha = 0: the Dubins length alone.
  EXPECT_EQ(PathObjective(0.0).curve(curve, f, 1.0), curve.length());
}

TEST(PathObjective, GridMoveIsLengthPlusAlphaTimesLengthTimesTheMeanCell) {
  const PathObjective g(0.75);
  const double L = std::sqrt(2.0), c_sum = 0.3 + 0.5 + 0.7 + 0.1;
  EXPECT_NEAR(g.grid_move(L, c_sum, 4), g.cost(L, L * c_sum / 4), 1e-14);
}

TEST(PathObjective, RejectsABadWeightNamingTheCaller) {
  for (double bad : {-0.1, std::nan(""), std::numeric_limits<double>::infinity()}) {
    try {
      PathObjective g(bad, "--alpha");
      ADD_FAILURE() << bad;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--alpha"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(PathObjective(0.0));
  EXPECT_NO_THROW(PathObjective(1000.0));
}

}  // namespace
}  // namespace safepath::plan

#include "safepath/metrics/path_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "safepath/core/error.hpp"
#include "safepath/plan/path_objective.hpp"
#include "support/plan_fixtures.hpp"

namespace safepath::metrics {
namespace {

using field::Field;
using field::Point;

TEST(PathMetrics, LengthOfAKnownPolyline) {
  const std::vector<Point> p{{0, 0}, {3, 4}, {3, 10}, {0, 6}};
  const Field f(20, 20, 1.0, 0, 0, 0.0);
  EXPECT_DOUBLE_EQ(evaluate(p, f, 1.0).length_m, 5 + 6 + 5);
  EXPECT_DOUBLE_EQ(field::polyline_length(p), 16);
}

TEST(PathMetrics, ConstantFieldGivesCTimesLength) {
  const Field f(30, 30, 1.0, 0, 0, 0.37);
  const std::vector<Point> p{{1, 1}, {20.3, 7.1}, {4.4, 28.9}};
  const PathMetrics m = evaluate(p, f, 2.0);
  EXPECT_NEAR(m.accumulated_complexity, 0.37 * m.length_m, 1e-12);
  EXPECT_NEAR(m.mean_complexity, 0.37, 1e-12);
  EXPECT_NEAR(m.max_complexity, 0.37, 1e-12);
  EXPECT_NEAR(m.cost, m.length_m + 2.0 * 0.37 * m.length_m, 1e-9);
}

TEST(PathMetrics, LinearFieldIsIntegratedExactly) {
  // c = a x + b y + k, sampled at cell centres; bilinear reproduces it inside
  // the centres' hull, where the trapezoid rule is exact.
  Field f(40, 30, 0.5, 2.0, 3.0);
  const double a = 0.02, b = 0.03, k = 0.05;
  auto c = [&](double x, double y) { return a * x + b * y + k; };
  for (int r = 0; r < f.rows(); ++r)
    for (int col = 0; col < f.cols(); ++col) {
      const Point q = f.cell_center(col, r);
      f.at(col, r) = c(q.x, q.y);
    }
  const std::vector<Point> p{{2.5, 3.5}, {21.5, 17.5}, {10.2, 11.0}};
  double chi = 0, len = 0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double l = std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
    chi += l * 0.5 * (c(p[i].x, p[i].y) + c(p[i - 1].x, p[i - 1].y));  // exact for a linear integrand
    len += l;
  }
  for (double spacing : {0.25, 0.1, 3.0}) {
    const PathMetrics m = evaluate(p, f, 0.75, spacing);
    EXPECT_NEAR(m.accumulated_complexity, chi, 1e-12) << spacing;
    EXPECT_NEAR(m.length_m, len, 1e-12);
    EXPECT_NEAR(m.max_complexity, c(21.5, 17.5), 1e-12);
    EXPECT_NEAR(m.mean_complexity, chi / len, 1e-12);
  }
}

TEST(PathMetrics, MaxSeesAPeakBetweenVertices) {
  // A one-cell spike between two far vertices: the 0.25 m sampling finds it.
  Field f(21, 3, 1.0, 0, 0, 0.0);
  f.at(10, 1) = 1.0;
  const PathMetrics m = evaluate({{0.5, 1.5}, {20.5, 1.5}}, f, 0.0);
  EXPECT_NEAR(m.max_complexity, 1.0, 1e-12);
  EXPECT_NEAR(m.accumulated_complexity, 1.0, 1e-12);  // a hat of height 1 and base 2
}

TEST(PathMetrics, LengthAboveCountsTheMetresInsideHighCells) {
  // A 20 m wide band of 0.95 across a 0.1 plain: a straight crossing spends
  // 20 m in it, a diagonal crossing 20 * sqrt(2) m, a path beside it none.
  field::Field f(100, 100, 1.0, 0, 0, 0.1);
  for (int r = 0; r < 100; ++r)
    for (int c = 40; c < 60; ++c) f.at(c, r) = 0.95;
  EXPECT_NEAR(length_above({{10, 50}, {90, 50}}, f, 0.9), 20.0, 0.25);
  EXPECT_NEAR(length_above({{10, 10}, {90, 90}}, f, 0.9), 20.0 * std::sqrt(2.0), 0.5);
  EXPECT_DOUBLE_EQ(length_above({{10, 10}, {30, 90}}, f, 0.9), 0.0);
  EXPECT_DOUBLE_EQ(length_above({{10, 50}, {90, 50}}, f, 0.95), 0.0);  // strictly above the threshold
  EXPECT_THROW(length_above({{10, 50}, {90, 50}}, f, 0.9, 0.0), core::InputError);
}

TEST(PathMetrics, DegenerateAndBadPaths) {
  const Field f(5, 5, 1.0, 0, 0, 0.5);
  const PathMetrics empty = evaluate({}, f, 1.0);
  EXPECT_EQ(empty.length_m, 0);
  EXPECT_EQ(empty.cost, 0);
  const PathMetrics one = evaluate({{2, 2}}, f, 1.0);
  EXPECT_EQ(one.length_m, 0);
  EXPECT_EQ(one.mean_complexity, 0);
  EXPECT_DOUBLE_EQ(one.max_complexity, 0.5);
  EXPECT_THROW(evaluate({{1, 1}, {2, 2}}, f, -0.5), core::InputError);
  EXPECT_THROW(evaluate({{1, 1}, {2, std::nan("")}}, f, 1.0), core::InputError);
  EXPECT_THROW(evaluate({{1, 1}, {2, 2}}, f, 1.0, 0.0), core::InputError);
  EXPECT_THROW(evaluate({{1, 1}, {2, 2}}, f, std::numeric_limits<double>::infinity()), core::InputError);
}

TEST(PathMetrics, ScoreWithThePlannersObjective) {
  const Field f = plan::test::random_field(30, 30, 5);
  const std::vector<Point> path{{2, 2}, {20, 5}, {25, 27}};
  const plan::PolylineIntegral p = plan::PathObjective::polyline(path, f, 0.25);
  const PathMetrics m = evaluate(path, f, 1.5);
  EXPECT_EQ(m.length_m, p.length_m);
  EXPECT_EQ(m.accumulated_complexity, p.chi);
  EXPECT_EQ(m.max_complexity, p.max_c);
  EXPECT_EQ(m.cost, plan::PathObjective(1.5).cost(p.length_m, p.chi));
}

}  // namespace
}  // namespace safepath::metrics

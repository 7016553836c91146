// The lattice shortcuts' one detector (gp/exact/lattice.hpp): integer
// coordinates on a lattice with an offset, scattered points, a lattice whose
// points are never one step apart, and both callers' tolerance edges.
#include "safepath/gp/exact/lattice.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "safepath/gp/exact/grid_prediction.hpp"
#include "support/gp_test_support.hpp"

namespace safepath::gp {
namespace {

using testing::random_points;

// Two points: the first at `a`, the second at `b` along x (both at y = y).
Eigen::MatrixXd two_points(double a, double b, double y = 0.0) {
  Eigen::MatrixXd X(2, 2);
  X << a, y, b, y;
  return X;
}

// The grid's cell-centre lattice as grid_prediction.cpp asks it.
Lattice cell_centres(double cell, double x0, double y0) {
  Lattice l;
  l.spacing = cell;
  l.x0 = x0;
  l.y0 = y0;
  l.shift = 0.5;
  l.tolerance = 1e-9;
  l.offset_from_first_row = true;
  return l;
}

TEST(DistinctValues, AscendingOnceEachAndEveryEntryFindsItsPlace) {
  Eigen::VectorXd v(6);
  v << 3.0, -1.0, 3.0, 0.0, -0.0, 2.5;
  const std::vector<double> d = distinct_values(v);
  EXPECT_EQ(d, (std::vector<double>{-1.0, 0.0, 2.5, 3.0}));  // -0 and 0 are one value
  EXPECT_EQ(positions_in(d, v), (std::vector<std::int32_t>{3, 0, 3, 1, 1, 2}));
}

TEST(CoarsestLattice, SurveySamplesSitOnTheMetreLattice) {
  Eigen::MatrixXd X(4, 2);
  X << 12.5, 0.5, 7.5, 3.5, 27.5, 0.5, 13.5, 9.5;
  const auto l = coarsest_lattice(X);
  ASSERT_TRUE(l.has_value());
  EXPECT_EQ(l->spacing, 1.0);
  EXPECT_EQ(l->x0, 7.5);
  EXPECT_EQ(l->y0, 0.5);
  EXPECT_EQ(l->fx, 0.0);
  EXPECT_EQ(l->fy, 0.0);
  EXPECT_EQ(l->ix, (std::vector<std::int32_t>{5, 0, 20, 6}));
  EXPECT_EQ(l->iy, (std::vector<std::int32_t>{0, 3, 0, 9}));
}

TEST(CoarsestLattice, ALatticeOffTheOriginWithAnAwkwardSpacing) {
  // 0.7 m steps from (-41.3, 1003.9): the coordinates carry round-off, well
  // inside the tolerance.
  const double s = 0.7, x0 = -41.3, y0 = 1003.9;
  const std::vector<int> ix{0, 3, 1, 250, 7}, iy{12, 0, 1, 5, 400};
  Eigen::MatrixXd X(5, 2);
  for (int i = 0; i < 5; ++i) X.row(i) << x0 + ix[static_cast<std::size_t>(i)] * s, y0 + iy[static_cast<std::size_t>(i)] * s;
  const auto l = coarsest_lattice(X);
  ASSERT_TRUE(l.has_value());
  EXPECT_NEAR(l->spacing, s, 1e-12);
  EXPECT_EQ(l->x0, x0);
  EXPECT_EQ(l->y0, X.col(1).minCoeff());
  EXPECT_EQ(l->ix, (std::vector<std::int32_t>{0, 3, 1, 250, 7}));
  EXPECT_EQ(l->iy, (std::vector<std::int32_t>{12, 0, 1, 5, 400}));
}

TEST(CoarsestLattice, NoneForScatteredRepeatedTooFewOrNonFinitePoints) {
  EXPECT_FALSE(coarsest_lattice(random_points(50, 1)).has_value());
  EXPECT_FALSE(coarsest_lattice(Eigen::MatrixXd::Constant(3, 2, 1.0)).has_value());  // one point, no spacing
  EXPECT_FALSE(coarsest_lattice(Eigen::MatrixXd::Constant(1, 2, 1.0)).has_value());
  EXPECT_FALSE(coarsest_lattice(Eigen::MatrixXd(0, 2)).has_value());
  EXPECT_FALSE(coarsest_lattice(Eigen::MatrixXd::Zero(3, 3)).has_value());
  Eigen::MatrixXd X = two_points(0.0, 1.0);
  ASSERT_TRUE(coarsest_lattice(X).has_value());
  X(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(coarsest_lattice(X).has_value());
  X(1, 1) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(coarsest_lattice(X).has_value());
}

TEST(CoarsestLattice, MissesALatticeWhosePointsAreNeverOneStepApart) {
  // On the metre lattice, but 2 m is the smallest gap and 5 m is 2.5 of those:
  // the coarsest lattice is missed (the shortcut declines, which only costs
  // speed); told the metre lattice, the detector finds the coordinates.
  Eigen::MatrixXd X(3, 2);
  X << 0.0, 0.0, 2.0, 0.0, 5.0, 0.0;
  EXPECT_FALSE(coarsest_lattice(X).has_value());
  Lattice metre;
  metre.tolerance = 1e-6;
  const auto l = lattice_coordinates(X, metre);
  ASSERT_TRUE(l.has_value());
  EXPECT_EQ(l->ix, (std::vector<std::int32_t>{0, 2, 5}));
  // Points two steps apart everywhere sit on the 2 m lattice, found as such.
  X(2, 0) = 6.0;
  const auto two = coarsest_lattice(X);
  ASSERT_TRUE(two.has_value());
  EXPECT_EQ(two->spacing, 2.0);
  EXPECT_EQ(two->ix, (std::vector<std::int32_t>{0, 1, 3}));
}

TEST(CoarsestLattice, ToleranceIsAMillionthOfAStep) {
  // Spacing 1 from the gap 0..1; the third point is 3 steps out, nudged.
  Eigen::MatrixXd X(3, 2);
  X << 0.0, 0.0, 1.0, 0.0, 3.0, 0.0;
  for (const double off : {0.9e-6, -0.9e-6}) {
    X(2, 0) = 3.0 + off;
    const auto l = coarsest_lattice(X);
    ASSERT_TRUE(l.has_value()) << off;
    EXPECT_EQ(l->ix[2], 3) << off;
  }
  for (const double off : {1.1e-6, -1.1e-6, 0.5, 0.4999}) {
    X(2, 0) = 3.0 + off;
    EXPECT_FALSE(coarsest_lattice(X).has_value()) << off;
  }
}

TEST(LatticeCoordinates, AtMostTwoToTheThirtyStepsFromTheOrigin) {
  Lattice metre;
  const double max_steps = 1073741824.0;  // 2^30
  const auto l = lattice_coordinates(two_points(-max_steps, max_steps), metre);
  ASSERT_TRUE(l.has_value());
  EXPECT_EQ(l->ix, (std::vector<std::int32_t>{-1073741824, 1073741824}));
  EXPECT_FALSE(lattice_coordinates(two_points(0.0, max_steps + 1.0), metre).has_value());
  EXPECT_FALSE(lattice_coordinates(two_points(-max_steps - 1.0, 0.0), metre).has_value());
}

TEST(LatticeCoordinates, GridCellCentresWithACommonSubCellOffset) {
  // 2 m cells from the corner (100, -40): centres at 101, 103, ...; these
  // points sit a quarter cell east and a tenth north of the centres.
  Eigen::MatrixXd X(3, 2);
  X << 101.5, -38.8, 111.5, -38.8, 95.5, -30.8;
  const auto l = lattice_coordinates(X, cell_centres(2.0, 100.0, -40.0));
  ASSERT_TRUE(l.has_value());
  EXPECT_EQ(l->ix, (std::vector<std::int32_t>{0, 5, -3}));
  EXPECT_EQ(l->iy, (std::vector<std::int32_t>{0, 0, 4}));
  EXPECT_DOUBLE_EQ(l->fx, 0.25);
  EXPECT_NEAR(l->fy, 0.1, 1e-12);
  // The same points with the offset fixed at 0 are not on the lattice.
  Lattice through_centres = cell_centres(2.0, 100.0, -40.0);
  through_centres.offset_from_first_row = false;
  EXPECT_FALSE(lattice_coordinates(X, through_centres).has_value());
  // A grid with no cells has no lattice, whatever the points.
  EXPECT_FALSE(on_lattice(X, GridGeometry{0, 4, 2.0, 100.0, -40.0}));
  EXPECT_TRUE(on_lattice(X, GridGeometry{4, 4, 2.0, 100.0, -40.0}));
}

TEST(LatticeCoordinates, GridToleranceIsABillionthOfACellAroundTheFirstRow) {
  // Cells of 2 m from 0; the first point sits 0.3 cell off its centre, the
  // second 0.3 cell plus a nudge: the tolerance is about row 0's offset, not 0.
  const GridGeometry grid{10, 10, 2.0, 0.0, 0.0};
  for (const double nudge : {0.9e-9, -0.9e-9})
    EXPECT_TRUE(on_lattice(two_points(1.6, 7.6 + 2.0 * nudge), grid)) << nudge;
  for (const double nudge : {1.1e-9, -1.1e-9, 1e-6})
    EXPECT_FALSE(on_lattice(two_points(1.6, 7.6 + 2.0 * nudge), grid)) << nudge;
  // The coarsest-lattice tolerance takes what the grid's refuses.
  Lattice loose = cell_centres(2.0, 0.0, 0.0);
  loose.tolerance = 1e-6;
  EXPECT_TRUE(lattice_coordinates(two_points(1.6, 7.6 + 2.0 * 1.1e-9), loose).has_value());
}

}  // namespace
}  // namespace safepath::gp

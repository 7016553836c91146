#include "safepath/field/field.hpp"

#include <gtest/gtest.h>

namespace safepath::field {
namespace {

TEST(Field, CellCentresAreHalfACellInFromTheLowerLeftCorner) {
  const Field f(4, 3, 2.0, 10.0, 20.0);
  EXPECT_DOUBLE_EQ(f.cell_center(0, 0).x, 11.0);
  EXPECT_DOUBLE_EQ(f.cell_center(0, 0).y, 21.0);
  EXPECT_DOUBLE_EQ(f.cell_center(3, 2).x, 17.0);
  EXPECT_DOUBLE_EQ(f.cell_center(3, 2).y, 25.0);
  EXPECT_DOUBLE_EQ(f.width(), 8.0);
  EXPECT_DOUBLE_EQ(f.height(), 6.0);
}

TEST(Field, BilinearSamplingIsExactOnAPlane) {
  Field f(5, 4, 1.0);
  for (int r = 0; r < f.rows(); ++r)
    for (int c = 0; c < f.cols(); ++c) {
      const Point p = f.cell_center(c, r);
      f.at(c, r) = 0.1 * p.x + 0.05 * p.y;
    }
  for (double x : {0.5, 1.2, 2.75, 4.5})
    for (double y : {0.5, 1.9, 3.5}) EXPECT_NEAR(f.sample(x, y), 0.1 * x + 0.05 * y, 1e-12) << x << "," << y;
}

TEST(Field, SamplingHoldsTheEdgeValueOutsideTheCentres) {
  Field f(2, 1, 1.0);
  f.at(0, 0) = 0.2;
  f.at(1, 0) = 0.8;
  EXPECT_DOUBLE_EQ(f.sample(0.0, 0.5), 0.2);
  EXPECT_DOUBLE_EQ(f.sample(2.0, 0.5), 0.8);
  EXPECT_DOUBLE_EQ(f.sample(1.0, 0.5), 0.5);
}

TEST(Field, RejectsEmptyGridsAndNonPositiveCells) {
  EXPECT_THROW(Field(0, 3, 1.0), std::invalid_argument);
  EXPECT_THROW(Field(3, 3, 0.0), std::invalid_argument);
  EXPECT_THROW(Field(3, 3, -1.0), std::invalid_argument);
}

TEST(Field, CellLookupClampsToTheGrid) {
  const Field f(10, 5, 2.0);
  EXPECT_EQ(f.col_of(-3.0), 0);
  EXPECT_EQ(f.col_of(5.0), 2);
  EXPECT_EQ(f.col_of(100.0), 9);
  EXPECT_EQ(f.row_of(9.99), 4);
}

}  // namespace
}  // namespace safepath::field

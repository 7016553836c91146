#include "safepath/plan/cost_field.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "safepath/core/error.hpp"
#include "support/plan_fixtures.hpp"

namespace safepath::plan {
namespace {

// Direct definition: max over every cell whose centre is within radius.
field::Field brute_dilate(const field::Field& in, double radius) {
  field::Field out = in;
  for (int r = 0; r < in.rows(); ++r)
    for (int c = 0; c < in.cols(); ++c) {
      double m = -1;
      for (int rr = 0; rr < in.rows(); ++rr)
        for (int cc = 0; cc < in.cols(); ++cc) {
          const double d = in.cell_size() * std::hypot(cc - c, rr - r);
          if (d <= radius + 1e-9) m = std::max(m, in.at(cc, rr));
        }
      out.at(c, r) = m;
    }
  return out;
}

TEST(Dilation, EqualsBruteForceDiscMax) {
  int k = 0;
  for (double cell : {1.0, 0.5, 2.0})
    for (double radius : {0.0, 0.9, 1.0, 2.5, 5.0, 7.3}) {
      const field::Field f = test::random_field(23, 17, 100 + k++, cell);
      const field::Field fast = dilate_disc(f, radius);
      const field::Field slow = brute_dilate(f, radius);
      for (std::size_t i = 0; i < f.size(); ++i)
        ASSERT_EQ(fast.values()[i], slow.values()[i]) << "cell " << cell << " radius " << radius << " index " << i;
    }
}

TEST(Dilation, RadiusFiveMetresReachesExactlyTheDisc) {
  // A single spike: dilated cells are exactly those within 5 m of it.
  field::Field f(21, 21, 1.0);
  f.at(10, 10) = 1.0;
  const field::Field d = dilate_disc(f, 5.0);
  for (int r = 0; r < 21; ++r)
    for (int c = 0; c < 21; ++c)
      EXPECT_EQ(d.at(c, r), std::hypot(c - 10, r - 10) <= 5.0 ? 1.0 : 0.0) << c << "," << r;
}

TEST(CostField, ObstaclesAreDilatedComplexityAboveThreshold) {
  const field::Field f = test::block_field(60);
  const CostField cf(f, 5.0, 0.9);
  for (int r = 0; r < cf.rows(); ++r)
    for (int c = 0; c < cf.cols(); ++c) EXPECT_EQ(cf.is_obstacle(c, r), cf.dilated().at(c, r) > 0.9);
  // The block (x in 45..55) grows by 5 m: x = 42 is blocked, x = 38 is not.
  EXPECT_TRUE(cf.is_blocked(42.2, 50));
  EXPECT_FALSE(cf.is_blocked(38.5, 50));
  EXPECT_TRUE(cf.is_blocked(-0.1, 50));  // outside
  EXPECT_TRUE(cf.is_blocked(30, 60.01));
}

TEST(CostField, RejectsBadInputs) {
  field::Field f(5, 5, 1.0, 0, 0, 0.5);
  EXPECT_THROW(CostField(f, -1.0), core::InputError);
  EXPECT_THROW(CostField(f, std::nan("")), core::InputError);
  EXPECT_THROW(CostField(f, 5.0, 1.5), core::InputError);
  f.at(2, 3) = 1.2;
  EXPECT_THROW(CostField(f, 5.0), core::InputError);
  f.at(2, 3) = std::nan("");
  try {
    CostField cf(f, 5.0);
    FAIL() << "NaN accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("column 2 row 3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace safepath::plan

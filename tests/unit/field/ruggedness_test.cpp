#include "safepath/field/ruggedness.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "safepath/core/error.hpp"

namespace safepath::field {
namespace {

ElevationGrid grid(int cols, int rows, double dx, double dy, const std::function<double(double, double)>& z) {
  ElevationGrid g;
  g.cols = cols;
  g.rows = rows;
  g.dx = dx;
  g.dy = dy;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) g.z.push_back(z(c * dx, r * dy));
  return g;
}

double vrm_at(const ElevationGrid& g, int col, int row, int window = 3) {
  return vector_ruggedness(g, window)[static_cast<std::size_t>(row) * g.cols + col];
}

TEST(Ruggedness, APlaneOfAnySlopeIsZeroEverywhereEdgesIncluded) {
  // Non-square cells: the slope in metres must not depend on them.
  const auto g = grid(7, 5, 2.0, 0.5, [](double x, double y) { return 3 * x - 2 * y + 5; });
  const double k = 1 / std::sqrt(1 + 9 + 4);
  for (const UnitNormal& n : unit_normals(g)) {
    EXPECT_NEAR(n.x, -3 * k, 1e-12);
    EXPECT_NEAR(n.y, 2 * k, 1e-12);
    EXPECT_NEAR(n.z, k, 1e-12);
  }
  for (int window : {3, 5})
    for (double v : vector_ruggedness(g, window)) EXPECT_NEAR(v, 0.0, 1e-12);
}

TEST(Ruggedness, NormalsFollowSlopeAndAspect) {
  // z = −x/2 falls towards the east: slope β = atan(1/2), aspect α = 90°
  // (azimuth clockwise from north), so the normal is (sin β, 0, cos β).
  const auto east = grid(3, 3, 1.0, 1.0, [](double x, double) { return -0.5 * x; });
  const UnitNormal n = unit_normals(east)[4];
  const double beta = std::atan(0.5);
  EXPECT_NEAR(n.x, std::sin(beta) * std::sin(M_PI / 2), 1e-15);
  EXPECT_NEAR(n.y, std::sin(beta) * std::cos(M_PI / 2), 1e-15);
  EXPECT_NEAR(n.z, std::cos(beta), 1e-15);
  // z = x + y rises to the north-east: aspect 225° (faces south-west),
  // slope atan(√2).
  const auto ne = grid(3, 3, 1.0, 1.0, [](double x, double y) { return x + y; });
  const UnitNormal m = unit_normals(ne)[4];
  const double b = std::atan(std::sqrt(2.0)), a = 225 * M_PI / 180;
  EXPECT_NEAR(m.x, std::sin(b) * std::sin(a), 1e-15);
  EXPECT_NEAR(m.y, std::sin(b) * std::cos(a), 1e-15);
  EXPECT_NEAR(m.z, std::cos(b), 1e-15);
}

// A roof z = |x − 2| on 5 columns × 3 rows of 1 m cells, by hand.
// Horn's gradient (rows identical, so fy = 0):
//   column 1: fx = ((z2 + 2 z2 + z2) − (z0 + 2 z0 + z0)) / 8 = (0 − 8) / 8 = −1
//   column 0 (west edge, one-sided): fx = (4 z1 − 4 z0) / 4 = 1 − 2 = −1
//   column 2 (ridge): fx = (4 · 1 − 4 · 1) / 8 = 0;  columns 3, 4: fx = +1
// so the unit normals are  (1, 0, 1)/√2, (1, 0, 1)/√2, (0, 0, 1), (−1, 0, 1)/√2, (−1, 0, 1)/√2.
// VRM at the ridge, middle row: the 3 × 3 window sums, per row,
//   (1/√2 + 0 − 1/√2, 0, 1/√2 + 1 + 1/√2) = (0, 0, 1 + √2),
// so |R| = 3 (1 + √2) and VRM = 1 − 3 (1 + √2) / 9 = 1 − (1 + √2) / 3 = 0.1952621...
// At column 1: per row (2/√2 + 0, 0, 2/√2 + 1) = (√2, 0, √2 + 1), whose length is
// √(2 + 3 + 2√2) = √(5 + 2√2); VRM = 1 − 3 √(5 + 2√2) / 9 = 0.0673557...
// At column 0 the window is cut to columns 0 and 1, whose normals agree: VRM 0.
TEST(Ruggedness, RoofByHand) {
  const auto roof = grid(5, 3, 1.0, 1.0, [](double x, double) { return std::abs(x - 2); });
  const double ridge = 1 - (1 + std::sqrt(2.0)) / 3;
  EXPECT_NEAR(ridge, 0.1952621458756, 1e-12);
  EXPECT_NEAR(vrm_at(roof, 2, 1), ridge, 1e-14);
  EXPECT_NEAR(vrm_at(roof, 1, 1), 1 - std::sqrt(5 + 2 * std::sqrt(2.0)) / 3, 1e-14);
  EXPECT_NEAR(vrm_at(roof, 0, 1), 0.0, 1e-14);
  // Top and bottom rows: the window is cut to 3 × 2 cells, m = 6, and each
  // row sums as above, so the edge rule gives the middle row's value.
  EXPECT_NEAR(vrm_at(roof, 2, 0), ridge, 1e-14);
  EXPECT_NEAR(vrm_at(roof, 2, 2), ridge, 1e-14);
  // Symmetric about the ridge.
  EXPECT_NEAR(vrm_at(roof, 3, 1), vrm_at(roof, 1, 1), 1e-15);
}

TEST(Ruggedness, CellSizesScaleTheSlopes) {
  // The same roof (1 m of rise per column) on 2 m columns has slopes ±1/2: normals (±1/2, 0, 1)/√(5/4),
  // VRM at the ridge 1 − (2/√(5/4) + 1)/3 = 0.0703819...
  const auto wide = grid(5, 3, 2.0, 1.0, [](double x, double) { return std::abs(x / 2 - 2); });
  const double expected = 1 - (2 / std::sqrt(1.25) + 1) / 3;
  EXPECT_NEAR(vrm_at(wide, 2, 1), expected, 1e-14);
  // Turned to run east-west on 2 m rows, the same number: dy is used for y.
  const auto tall = grid(3, 5, 1.0, 2.0, [](double, double y) { return std::abs(y / 2 - 2); });
  EXPECT_NEAR(vrm_at(tall, 1, 2), expected, 1e-14);
}

TEST(Ruggedness, AWiderWindowSeesMore) {
  // A 9 × 9 grid with one spike: 3 × 3 windows away from it are flat, 5 × 5 at
  // distance 2 reach its neighbours' tilted normals.
  auto spike = grid(9, 9, 1.0, 1.0, [](double x, double y) { return x == 4 && y == 4 ? 10.0 : 0.0; });
  EXPECT_NEAR(vrm_at(spike, 1, 4, 3), 0.0, 1e-15);
  EXPECT_GT(vrm_at(spike, 1, 4, 5), 0.05);
  EXPECT_GT(vrm_at(spike, 4, 4, 3), 0.3);
}

TEST(Ruggedness, RefusesBadWindowsAndGrids) {
  const auto g = grid(3, 3, 1.0, 1.0, [](double, double) { return 0.0; });
  for (int window : {1, 2, 4, 0, -3}) EXPECT_THROW(vector_ruggedness(g, window), core::InputError) << window;
  auto ragged = g;
  ragged.z.pop_back();
  EXPECT_THROW(unit_normals(ragged), core::InputError);
  auto flat_cell = g;
  flat_cell.dy = 0;
  EXPECT_THROW(unit_normals(flat_cell), core::InputError);
  auto nan = g;
  nan.z[4] = std::nan("");
  EXPECT_THROW(unit_normals(nan), core::InputError);
}

TEST(Ruggedness, OneCellWideGridsAreFlatAcross) {
  const auto column = grid(1, 4, 1.0, 1.0, [](double, double y) { return 2 * y; });
  for (const UnitNormal& n : unit_normals(column)) {
    EXPECT_EQ(n.x, 0.0);
    EXPECT_NEAR(n.y, -2 / std::sqrt(5.0), 1e-15);
  }
  for (double v : vector_ruggedness(column)) EXPECT_NEAR(v, 0.0, 1e-15);
}

}  // namespace
}  // namespace safepath::field

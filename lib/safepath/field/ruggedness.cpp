#include "safepath/field/ruggedness.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "safepath/core/error.hpp"

namespace safepath::field {
namespace {

void check(const ElevationGrid& g) {
  if (g.cols < 1 || g.rows < 1 || g.z.size() != static_cast<std::size_t>(g.cols) * g.rows)
    throw core::InputError("elevation grid", "size", "cols × rows elevations, at least 1 × 1");
  if (!(g.dx > 0) || !(g.dy > 0) || !std::isfinite(g.dx) || !std::isfinite(g.dy))
    throw core::InputError("elevation grid", "cell size", "finite cell sizes > 0 m");
  for (std::size_t k = 0; k < g.z.size(); ++k)
    if (!std::isfinite(g.z[k]))
      throw core::InputError("elevation grid", "row " + std::to_string(k / g.cols) + " column " + std::to_string(k % g.cols),
                           "a finite elevation");
}

}  // namespace

std::vector<UnitNormal> unit_normals(const ElevationGrid& g) {
  check(g);
  std::vector<UnitNormal> out(g.z.size());
  for (int r = 0; r < g.rows; ++r) {
    const int s = std::max(r - 1, 0), n = std::min(r + 1, g.rows - 1);
    for (int c = 0; c < g.cols; ++c) {
      const int w = std::max(c - 1, 0), e = std::min(c + 1, g.cols - 1);
      // Horn (1981): each side's 1-2-1 weighted sum over the three rows (or
      // columns) across, differenced over the cells between the two sides.
      double fx = 0, fy = 0;
      if (e > w)
        fx = ((g.at(e, n) + 2 * g.at(e, r) + g.at(e, s)) - (g.at(w, n) + 2 * g.at(w, r) + g.at(w, s))) /
             (4.0 * (e - w) * g.dx);
      if (n > s)
        fy = ((g.at(w, n) + 2 * g.at(c, n) + g.at(e, n)) - (g.at(w, s) + 2 * g.at(c, s) + g.at(e, s))) /
             (4.0 * (n - s) * g.dy);
      // Slope β = atan |∇z| and aspect α = atan2(−fx, −fy) (the downslope
      // azimuth, clockwise from north) give sin β sin α = −fx / √(1 + |∇z|²),
      // sin β cos α = −fy / √(1 + |∇z|²) and cos β = 1 / √(1 + |∇z|²). The
      // square root alone is used: it is correctly rounded everywhere, where
      // atan, sin and cos may differ in their last bit between C libraries,
      // and the committed real fields must regenerate byte for byte.
      const double k = 1.0 / std::sqrt(1.0 + fx * fx + fy * fy);
      out[static_cast<std::size_t>(r) * g.cols + c] = {-fx * k, -fy * k, k};
    }
  }
  return out;
}

std::vector<double> vector_ruggedness(const ElevationGrid& g, int window) {
  if (window < 3 || window % 2 == 0)
    throw core::InputError("vector ruggedness", "window", "an odd number of cells >= 3, found " + std::to_string(window));
  const std::vector<UnitNormal> normal = unit_normals(g);
  const int h = window / 2;
  std::vector<double> out(normal.size());
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      double x = 0, y = 0, z = 0;
      int m = 0;
      for (int rr = std::max(r - h, 0); rr <= std::min(r + h, g.rows - 1); ++rr)
        for (int cc = std::max(c - h, 0); cc <= std::min(c + h, g.cols - 1); ++cc) {
          const UnitNormal& u = normal[static_cast<std::size_t>(rr) * g.cols + cc];
          x += u.x, y += u.y, z += u.z, ++m;
        }
      // |R| <= m exactly in real arithmetic; rounding can leave 1 − |R|/m a
      // hair below 0 on a plane.
      out[static_cast<std::size_t>(r) * g.cols + c] = std::max(0.0, 1.0 - std::sqrt(x * x + y * y + z * z) / m);
    }
  return out;
}

}  // namespace safepath::field

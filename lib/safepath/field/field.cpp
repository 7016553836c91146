#include "safepath/field/field.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "safepath/core/hash.hpp"

namespace safepath::field {

double polyline_length(const std::vector<Point>& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i) l += std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
  return l;
}

Field::Field(int cols, int rows, double cell_size, double x0, double y0, double fill)
    : cols_(cols), rows_(rows), cell_(cell_size), x0_(x0), y0_(y0) {
  if (cols <= 0 || rows <= 0) throw std::invalid_argument("Field: grid needs at least one cell");
  if (!(cell_size > 0.0) || !std::isfinite(cell_size)) throw std::invalid_argument("Field: cell size must be > 0");
  values_.assign(static_cast<std::size_t>(cols) * rows, fill);
}

Eigen::MatrixXd Field::cell_centers() const {
  Eigen::MatrixXd xy(static_cast<Eigen::Index>(size()), 2);
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < cols_; ++c) {
      const auto i = static_cast<Eigen::Index>(index(c, r));
      const Point p = cell_center(c, r);
      xy(i, 0) = p.x;
      xy(i, 1) = p.y;
    }
  return xy;
}

int Field::col_of(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - x0_) / cell_)), 0, cols_ - 1);
}

int Field::row_of(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - y0_) / cell_)), 0, rows_ - 1);
}

double Field::sample(double x, double y) const {
  // Continuous cell coordinates with cell centres at integers.
  const double fc = std::clamp((x - x0_) / cell_ - 0.5, 0.0, cols_ - 1.0);
  const double fr = std::clamp((y - y0_) / cell_ - 0.5, 0.0, rows_ - 1.0);
  const int c0 = std::min(static_cast<int>(fc), cols_ - 1);
  const int r0 = std::min(static_cast<int>(fr), rows_ - 1);
  const int c1 = std::min(c0 + 1, cols_ - 1);
  const int r1 = std::min(r0 + 1, rows_ - 1);
  const double tx = fc - c0;
  const double ty = fr - r0;
  const double south = (1 - tx) * at(c0, r0) + tx * at(c1, r0);
  const double north = (1 - tx) * at(c0, r1) + tx * at(c1, r1);
  return (1 - ty) * south + ty * north;
}

std::string Field::content_hash() const {
  return core::hex64(core::fnv1a64(values_.data(), values_.size() * sizeof(double))).substr(0, 8);
}

double Field::min_value() const { return *std::min_element(values_.begin(), values_.end()); }
double Field::max_value() const { return *std::max_element(values_.begin(), values_.end()); }

}  // namespace safepath::field

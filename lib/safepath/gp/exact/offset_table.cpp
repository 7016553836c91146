#include "safepath/gp/exact/offset_table.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "safepath/core/math.hpp"

namespace safepath::gp {
namespace {

// The smallest positive gap between distinct sorted values (infinity if none).
double smallest_gap(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  double gap = kInf;
  for (std::size_t i = 1; i < v.size(); ++i)
    if (v[i] > v[i - 1]) gap = std::min(gap, v[i] - v[i - 1]);
  return gap;
}

bool whole_steps(const Eigen::VectorXd& c, double origin, double spacing, std::vector<std::int32_t>& out) {
  out.resize(static_cast<std::size_t>(c.size()));
  for (Eigen::Index i = 0; i < c.size(); ++i) {
    const double u = (c[i] - origin) / spacing;
    const double r = std::round(u);
    if (std::abs(u - r) > 1e-6 || r > 1073741824.0) return false;
    out[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(r);
  }
  return true;
}

}  // namespace

std::optional<LatticeCoordinates> lattice_coordinates(const Eigen::MatrixXd& X) {
  if (X.cols() != 2 || X.rows() < 2 || !X.allFinite()) return std::nullopt;
  const Eigen::VectorXd xs = X.col(0), ys = X.col(1);
  const double spacing = std::min(smallest_gap({xs.data(), xs.data() + xs.size()}),
                                  smallest_gap({ys.data(), ys.data() + ys.size()}));
  if (!std::isfinite(spacing) || spacing <= 0.0) return std::nullopt;
  LatticeCoordinates l;
  l.spacing = spacing;
  l.x0 = xs.minCoeff();
  l.y0 = ys.minCoeff();
  if (!whole_steps(xs, l.x0, spacing, l.ix) || !whole_steps(ys, l.y0, spacing, l.iy)) return std::nullopt;
  return l;
}

OffsetTable::OffsetTable(const Kernel& kernel, double spacing, int radius, bool with_gradient)
    : radius_(radius),
      side_(2 * static_cast<std::size_t>(radius) + 1),
      stride_(1 + (with_gradient ? static_cast<std::size_t>(kernel.num_hyper()) : 0)) {
  if (!kernel.stationary()) throw std::invalid_argument("OffsetTable: kernel '" + kernel.name() + "' is not stationary");
  if (radius < 0) throw std::invalid_argument("OffsetTable: radius must be >= 0");
  values_.resize(side_ * side_ * stride_);
  const Point origin(0.0, 0.0);
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      double* t = const_cast<double*>(at(dx, dy));
      const Point d(dx * spacing, dy * spacing);
      t[0] = with_gradient ? kernel.value_grad(d, origin, t + 1) : kernel.value(d, origin);
    }
}

}  // namespace safepath::gp

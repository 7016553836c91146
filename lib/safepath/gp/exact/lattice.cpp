#include "safepath/gp/exact/lattice.hpp"

#include <algorithm>
#include <cmath>

#include "safepath/core/math.hpp"

namespace safepath::gp {
namespace {

// Step counts stay within int32, and so do their differences.
constexpr double kMaxSteps = 1073741824.0;  // 2^30

// The smallest gap between ascending distinct values (infinity if none).
double smallest_gap(const std::vector<double>& d) {
  double gap = kInf;
  for (std::size_t i = 1; i < d.size(); ++i) gap = std::min(gap, d[i] - d[i - 1]);
  return gap;
}

// One axis of lattice_coordinates: the step counts of c, and the common offset.
bool axis_steps(const Eigen::VectorXd& c, double origin, const Lattice& l, double& offset,
                std::vector<std::int32_t>& out) {
  const auto steps = [&](double v) { return (v - origin) / l.spacing - l.shift; };
  const double u0 = steps(c[0]);
  offset = l.offset_from_first_row ? u0 - std::floor(u0 + 0.5) : 0.0;
  out.resize(static_cast<std::size_t>(c.size()));
  for (Eigen::Index i = 0; i < c.size(); ++i) {
    const double u = steps(c[i]);
    const double w = std::floor(u + 0.5);
    // Negated tests, so that a NaN step count fails too.
    if (!(std::abs(u - w - offset) <= l.tolerance) || !(std::abs(w) <= kMaxSteps)) return false;
    out[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(w);
  }
  return true;
}

}  // namespace

std::vector<double> distinct_values(const Eigen::VectorXd& v) {
  std::vector<double> d(v.data(), v.data() + v.size());
  std::sort(d.begin(), d.end());
  d.erase(std::unique(d.begin(), d.end()), d.end());
  return d;
}

std::vector<std::int32_t> positions_in(const std::vector<double>& values, const Eigen::VectorXd& v) {
  std::vector<std::int32_t> index(static_cast<std::size_t>(v.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i)
    index[static_cast<std::size_t>(i)] =
        static_cast<std::int32_t>(std::lower_bound(values.begin(), values.end(), v[i]) - values.begin());
  return index;
}

std::optional<LatticeCoordinates> lattice_coordinates(const Eigen::MatrixXd& X, const Lattice& lattice) {
  if (X.cols() != 2 || X.rows() == 0 || !X.allFinite()) return std::nullopt;
  if (!std::isfinite(lattice.spacing) || !(lattice.spacing > 0.0)) return std::nullopt;
  LatticeCoordinates l;
  l.spacing = lattice.spacing;
  l.x0 = lattice.x0;
  l.y0 = lattice.y0;
  if (!axis_steps(X.col(0), lattice.x0, lattice, l.fx, l.ix) || !axis_steps(X.col(1), lattice.y0, lattice, l.fy, l.iy))
    return std::nullopt;
  return l;
}

std::optional<LatticeCoordinates> coarsest_lattice(const Eigen::MatrixXd& X) {
  if (X.cols() != 2 || X.rows() < 2 || !X.allFinite()) return std::nullopt;
  const Eigen::VectorXd xs = X.col(0), ys = X.col(1);
  Lattice l;
  l.spacing = std::min(smallest_gap(distinct_values(xs)), smallest_gap(distinct_values(ys)));
  l.x0 = xs.minCoeff();
  l.y0 = ys.minCoeff();
  l.tolerance = 1e-6;
  return lattice_coordinates(X, l);
}

}  // namespace safepath::gp

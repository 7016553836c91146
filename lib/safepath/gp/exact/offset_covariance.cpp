#include "safepath/gp/exact/offset_covariance.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "safepath/gp/exact/lattice.hpp"
#include "safepath/gp/parallel.hpp"

namespace safepath::gp {
namespace {

// The table pays when it is this many times smaller than the pairs: an entry
// costs a scalar kernel call with every derivative, a pair a gather or a
// scatter. Measured on bins, one thread: at 4 pairs per offset K + gradient
// cost about the same either way for se, and a third for matern_add.
constexpr double kPairsPerOffset = 4.0;
// Histogram blocks of the contraction: a few, for threads; each holds a whole table.
constexpr Eigen::Index kContractBlocks = 8;

// The distinct differences a_p - a_q, ascending, and which[q * m + p] the
// index of a_p - a_q among them. Floating-point subtraction is exactly
// antisymmetric, so the differences are symmetric about 0.
std::vector<double> differences(const std::vector<double>& a, std::vector<std::int32_t>& which) {
  const std::size_t m = a.size();
  std::vector<double> d;
  d.reserve(m * m);
  for (std::size_t q = 0; q < m; ++q)
    for (std::size_t p = 0; p < m; ++p) d.push_back(a[p] - a[q]);
  std::sort(d.begin(), d.end());
  d.erase(std::unique(d.begin(), d.end()), d.end());
  which.resize(m * m);
  for (std::size_t q = 0; q < m; ++q)
    for (std::size_t p = 0; p < m; ++p)
      which[q * m + p] = static_cast<std::int32_t>(std::lower_bound(d.begin(), d.end(), a[p] - a[q]) - d.begin());
  return d;
}

// Where one column j of pairs looks its offsets up: the offset of row i from
// row j is at wy[uy[i]] * mx + wx[ux[i]].
struct ColumnOffsets {
  const std::int32_t *wx, *wy, *ux, *uy;
  std::int32_t mx;
};

// dst[i] = t[offset of row i]: a column of K from the table.
void gather_column(const double* t, const ColumnOffsets c, Eigen::Index m, double* dst) {
  for (Eigen::Index i = 0; i < m; ++i) dst[i] = t[c.wy[c.uy[i]] * c.mx + c.wx[c.ux[i]]];
}

// h[offset of row i] += 2 w[i]: a column's pairs below the diagonal, each
// standing for (i, j) and (j, i).
void scatter_column(double* h, const ColumnOffsets c, Eigen::Index m, const double* w) {
  for (Eigen::Index i = 0; i < m; ++i) h[c.wy[c.uy[i]] * c.mx + c.wx[c.ux[i]]] += 2.0 * w[i];
}

}  // namespace

std::optional<OffsetCovariance> OffsetCovariance::of(const Kernel& kernel, const Eigen::MatrixXd& X) {
  if (!kernel.stationary() || X.cols() != 2 || X.rows() < 2 || !X.allFinite()) return std::nullopt;
  const double n = static_cast<double>(X.rows());
  const double pairs = 0.5 * n * (n + 1.0);
  OffsetCovariance c;
  const Eigen::VectorXd cx = X.col(0), cy = X.col(1);
  const std::vector<double> xs = distinct_values(cx), ys = distinct_values(cy);
  c.ux_ = positions_in(xs, cx);
  c.uy_ = positions_in(ys, cy);
  const double nx = static_cast<double>(xs.size()), ny = static_cast<double>(ys.size());
  if ((nx * nx + ny * ny) * kPairsPerOffset > pairs) return std::nullopt;  // scattered: even the lookups cost more
  c.dx_ = differences(xs, c.which_dx_);
  c.dy_ = differences(ys, c.which_dy_);
  const double offsets = static_cast<double>(c.dx_.size()) * static_cast<double>(c.dy_.size());
  if (offsets * kPairsPerOffset > pairs || offsets > 2147483647.0) return std::nullopt;
  c.nx_ = static_cast<std::int32_t>(xs.size());
  c.ny_ = static_cast<std::int32_t>(ys.size());
  return c;
}

std::vector<double> OffsetCovariance::table(const Kernel& kernel, bool with_gradient) const {
  const std::size_t stride = 1 + (with_gradient ? static_cast<std::size_t>(kernel.num_hyper()) : 0);
  const std::size_t mx = dx_.size(), total = static_cast<std::size_t>(offsets());
  std::vector<double> t(total * stride);
  const Point origin(0.0, 0.0);
  // The offsets are symmetric about (0, 0), at total / 2, and k(d) = k(-d) for
  // a stationary kernel: the upper half is evaluated, the lower mirrored.
  for (std::size_t o = total / 2; o < total; ++o) {
    double* at = t.data() + o * stride;
    const Point d(dx_[o % mx], dy_[o / mx]);
    at[0] = with_gradient ? kernel.value_grad(d, origin, at + 1) : kernel.value(d, origin);
    if (o != total - 1 - o) std::copy(at, at + stride, t.data() + (total - 1 - o) * stride);
  }
  return t;
}

void OffsetCovariance::K_into(const Kernel& kernel, Eigen::Ref<Eigen::MatrixXd> out) const {
  const Eigen::Index n = size();
  if (out.rows() != n || out.cols() != n)
    throw std::invalid_argument("kernel '" + kernel.name() + "': OffsetCovariance::K_into needs an " +
                                std::to_string(n) + " x " + std::to_string(n) + " matrix");
  const std::vector<double> t = table(kernel, false);
  const auto bounds = triangle_blocks(n, 64);
  parallel_blocks(bounds.size() - 1, [&](std::size_t blk) {
    for (Eigen::Index j = bounds[blk]; j < bounds[blk + 1]; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      const ColumnOffsets c{which_dx_.data() + static_cast<std::ptrdiff_t>(ux_[uj]) * nx_,
                            which_dy_.data() + static_cast<std::ptrdiff_t>(uy_[uj]) * ny_, ux_.data() + j,
                            uy_.data() + j, static_cast<std::int32_t>(dx_.size())};
      gather_column(t.data(), c, n - j, &out(j, j));
    }
  });
  mirror_lower_triangle(out, bounds);
}

Eigen::VectorXd OffsetCovariance::grad_contract(const Kernel& kernel, const Eigen::MatrixXd& W) const {
  const Eigen::Index n = size();
  if (W.rows() != n || W.cols() != n)
    throw std::invalid_argument("kernel '" + kernel.name() + "': OffsetCovariance::grad_contract needs an " +
                                std::to_string(n) + " x " + std::to_string(n) + " weight matrix");
  const auto cells = static_cast<std::size_t>(offsets());
  const auto bounds = triangle_blocks(n, kContractBlocks);
  const std::size_t blocks = bounds.size() - 1;
  // H(o) per block: W summed over the block's pairs at offset o.
  std::vector<double> H(blocks * cells, 0.0);
  parallel_blocks(blocks, [&](std::size_t blk) {
    double* h = H.data() + blk * cells;
    for (Eigen::Index j = bounds[blk]; j < bounds[blk + 1]; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      const double* w = &W(j, j);
      h[cells / 2] += w[0];  // the diagonal pair, at offset (0, 0)
      const ColumnOffsets c{which_dx_.data() + static_cast<std::ptrdiff_t>(ux_[uj]) * nx_,
                            which_dy_.data() + static_cast<std::ptrdiff_t>(uy_[uj]) * ny_, ux_.data() + j + 1,
                            uy_.data() + j + 1, static_cast<std::int32_t>(dx_.size())};
      scatter_column(h, c, n - j - 1, w + 1);
    }
  });
  for (std::size_t blk = 1; blk < blocks; ++blk)
    for (std::size_t o = 0; o < cells; ++o) H[o] += H[blk * cells + o];

  const int h = kernel.num_hyper();
  const std::vector<double> t = table(kernel, true);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(h);
  for (std::size_t o = 0; o < cells; ++o) {
    if (H[o] == 0.0) continue;  // no pair at this offset
    const double* dk = t.data() + o * static_cast<std::size_t>(1 + h) + 1;
    for (int k = 0; k < h; ++k) g[k] += H[o] * dk[k];
  }
  return g;
}

}  // namespace safepath::gp

#include "safepath/gp/exact/grid_prediction.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <vector>

#include "safepath/gp/exact/lattice.hpp"
#include "safepath/gp/parallel.hpp"
#include "safepath/gp/linalg/vector_clones.hpp"

namespace safepath::gp {

namespace {

// The grid's cell centres as a lattice; bins sit on it at one common
// sub-cell offset.
std::optional<LatticeCoordinates> on_cell_lattice(const Eigen::MatrixXd& X, const GridGeometry& g) {
  if (g.cols <= 0 || g.rows <= 0) return std::nullopt;
  Lattice l;
  l.spacing = g.cell;
  l.x0 = g.x0;
  l.y0 = g.y0;
  l.shift = 0.5;
  l.tolerance = 1e-9;
  l.offset_from_first_row = true;
  return lattice_coordinates(X, l);
}

// out[c] += w[j] * rows[j][c] for j = 0 .. count-1 in turn, c < cols. Four
// rows per pass keep out[c] in a register between them; each cell still adds
// its terms one by one in the order of j, so the sums are those of the plain
// loop, bit for bit.
SAFEPATH_VECTOR_CLONES
void accumulate_rows(double* __restrict out, const double* const* rows, const double* w, std::size_t count, int cols) {
  std::size_t j = 0;
  for (; j + 4 <= count; j += 4) {
    const double *t0 = rows[j], *t1 = rows[j + 1], *t2 = rows[j + 2], *t3 = rows[j + 3];
    const double w0 = w[j], w1 = w[j + 1], w2 = w[j + 2], w3 = w[j + 3];
    for (int c = 0; c < cols; ++c) {
      double o = out[c];
      o += w0 * t0[c];
      o += w1 * t1[c];
      o += w2 * t2[c];
      o += w3 * t3[c];
      out[c] = o;
    }
  }
  for (; j < count; ++j) {
    const double* t = rows[j];
    const double wj = w[j];
    for (int c = 0; c < cols; ++c) out[c] += wj * t[c];
  }
}

}  // namespace

Eigen::MatrixXd GridGeometry::centers() const {
  Eigen::MatrixXd xy(static_cast<Eigen::Index>(cols) * rows, 2);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const Eigen::Index i = static_cast<Eigen::Index>(r) * cols + c;
      xy(i, 0) = x0 + (c + 0.5) * cell;
      xy(i, 1) = y0 + (r + 0.5) * cell;
    }
  return xy;
}

bool on_lattice(const Eigen::MatrixXd& X, const GridGeometry& g) { return on_cell_lattice(X, g).has_value(); }

Eigen::VectorXd lattice_mean(const Kernel& kernel, const Eigen::MatrixXd& X, const Eigen::VectorXd& weights,
                             const GridGeometry& g) {
  if (!kernel.stationary()) throw std::invalid_argument("lattice_mean: kernel '" + kernel.name() + "' is not stationary");
  const auto lattice = on_cell_lattice(X, g);
  if (!lattice) throw std::invalid_argument("lattice_mean: training inputs are not on the grid's lattice");
  const Eigen::Index n = X.rows();
  const std::vector<long> a(lattice->ix.begin(), lattice->ix.end()), b(lattice->iy.begin(), lattice->iy.end());
  const double fx = lattice->fx, fy = lattice->fy;
  const long amin = *std::min_element(a.begin(), a.end()), amax = *std::max_element(a.begin(), a.end());
  const long bmin = *std::min_element(b.begin(), b.end()), bmax = *std::max_element(b.begin(), b.end());
  // Offsets query - observation in cells: di = c - a_j in [-amax, cols-1-amin].
  const long di0 = -amax, dj0 = -bmax;
  const long W = g.cols - 1 - amin - di0 + 1, H = g.rows - 1 - bmin - dj0 + 1;
  // Table T[dj][di] = k(offset, 0), built one row at a time with the kernel's
  // vectorised column.
  Eigen::MatrixXd table(W, H);  // column dj holds the row of offsets di
  parallel_blocks(static_cast<std::size_t>(H), [&](std::size_t dj) {
    Eigen::MatrixXd offsets(W, 2);
    for (long di = 0; di < W; ++di) {
      offsets(di, 0) = (di + di0 - fx) * g.cell;
      offsets(di, 1) = (static_cast<long>(dj) + dj0 - fy) * g.cell;
    }
    kernel.column(offsets, Point(0.0, 0.0), table.col(static_cast<Eigen::Index>(dj)));
  });
  // Accumulate row blocks of the output; each cell sums j in order 0..n-1.
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(g.cols) * g.rows);
  const int block_rows = 8;
  const std::size_t blocks = static_cast<std::size_t>((g.rows + block_rows - 1) / block_rows);
  parallel_blocks(blocks, [&](std::size_t blk) {
    const int r0 = static_cast<int>(blk) * block_rows, r1 = std::min(g.rows, r0 + block_rows);
    std::vector<const double*> rows(static_cast<std::size_t>(n));
    for (int r = r0; r < r1; ++r) {
      // Observation j's row of k(offset): the table row of this output row, shifted to column 0.
      for (Eigen::Index j = 0; j < n; ++j) {
        const std::size_t i = static_cast<std::size_t>(j);
        rows[i] = table.col(r - b[i] - dj0).data() + (0 - a[i] - di0);
      }
      accumulate_rows(mean.data() + static_cast<Eigen::Index>(r) * g.cols, rows.data(), weights.data(),
                      static_cast<std::size_t>(n), g.cols);
    }
  });
  return mean;
}

}  // namespace safepath::gp

#pragma once
// The predictive mean over a whole regular grid, fast. For a stationary kernel
// and training inputs that sit on the grid's lattice (survey bins do: their
// centres are whole cells apart from every cell centre), every k(x*, x_j) is
// one entry of a table of k over grid offsets, so the mean over m cells from n
// observations is m·n multiply-adds with no kernel evaluation in the loop.
#include <Eigen/Core>

#include "safepath/gp/kernel.hpp"

namespace safepath::gp {

// Cell centres at (x0 + (c + 0.5) cell, y0 + (r + 0.5) cell), index r·cols + c
// (the same order as field::Field::cell_centers()).
struct GridGeometry {
  int cols = 0, rows = 0;
  double cell = 1.0, x0 = 0.0, y0 = 0.0;
  Eigen::MatrixXd centers() const;  // cols·rows × 2
  bool operator==(const GridGeometry& o) const {
    return cols == o.cols && rows == o.rows && cell == o.cell && x0 == o.x0 && y0 == o.y0;
  }
};

// True if every row of X is a whole number of cells away from the grid's cell
// centres plus one common sub-cell offset (within 1e-9 of a cell), at most
// 2^30 cells from the grid's corner.
bool on_lattice(const Eigen::MatrixXd& X, const GridGeometry& grid);

// sum_j weights_j k(x*, X_j) at every cell centre, via the offset table.
// Requires kernel.stationary() and on_lattice(X, grid) (std::invalid_argument
// otherwise). The sum over j runs in the same order for every cell and any
// thread count, so the result is deterministic.
Eigen::VectorXd lattice_mean(const Kernel& kernel, const Eigen::MatrixXd& X, const Eigen::VectorXd& weights,
                             const GridGeometry& grid);

}  // namespace safepath::gp

#pragma once
// safepath: internal (the exact GP's lattice passes; not installed)
// The exact GP's two pairwise passes for a stationary kernel on data whose
// coordinates take few distinct values: survey bins (bin centres on a 5 m
// lattice, plus the narrower edge bins') and every rectilinear grid. A pair's
// k then depends only on its offset (x_i - x_j, y_i - y_j), and the offsets
// take few distinct values, so the kernel runs once per distinct offset, a
// few ten thousand times, instead of once per pair (n^2 / 2 times):
// - K is a gather from a table of k over the offsets;
// - the NLML gradient's contraction sum_ij W_ij dK_ij/dtheta_k becomes
//   sum_o H(o) dk(o)/dtheta_k, with H(o) the sum of W over the pairs at
//   offset o: one add per pair, whatever the number of hyperparameters.
// Each table entry is the kernel at the pairs' exact floating-point offset,
// so both equal the kernel's pairwise forms (kernel.hpp) up to round-off.
// It asks no lattice question (lattice.hpp): the edge bins put the bins on no
// one lattice, yet their coordinates take few distinct values, which is all
// it needs; it shares the detector's distinct_values().
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "safepath/gp/kernel.hpp"

namespace safepath::gp {

class OffsetCovariance {
 public:
  // Nothing unless kernel.stationary() and the table of distinct offsets of
  // the rows of X (n x 2) is much smaller than the triangle of pairs (else
  // the pairwise loops cost less).
  static std::optional<OffsetCovariance> of(const Kernel& kernel, const Eigen::MatrixXd& X);

  Eigen::Index size() const { return static_cast<Eigen::Index>(ux_.size()); }
  // Distinct offsets (dx, dy) the table holds.
  Eigen::Index offsets() const { return static_cast<Eigen::Index>(dx_.size() * dy_.size()); }
  // k over every pair of the rows it was made from (n x n, both triangles
  // written, exactly symmetric), as Kernel::K_into.
  void K_into(const Kernel& kernel, Eigen::Ref<Eigen::MatrixXd> out) const;
  // g_k = sum_ij W_ij dK_ij/dtheta_k for a symmetric n x n W (its lower
  // triangle is read), as Kernel::grad_contract. Deterministic: fixed blocks
  // combined in block order, whatever the thread count.
  Eigen::VectorXd grad_contract(const Kernel& kernel, const Eigen::MatrixXd& W) const;

 private:
  OffsetCovariance() = default;
  // [k, dk/dtheta...] per offset, offset (dx_[a], dy_[b]) at b * dx_.size() + a.
  std::vector<double> table(const Kernel& kernel, bool with_gradient) const;

  std::vector<std::int32_t> ux_, uy_;  // per row: its x (y) among the distinct values, ascending
  std::vector<double> dx_, dy_;        // the distinct x (y) differences, ascending (so symmetric about 0)
  // which_dx_[q * nx + p] = index in dx_ of x value p minus x value q (and so for y).
  std::vector<std::int32_t> which_dx_, which_dy_;
  std::int32_t nx_ = 0, ny_ = 0;
};

}  // namespace safepath::gp

#pragma once
// The local GP: each query conditioned on its k nearest observations
// (neighbours.hpp) by an exact GP on those k alone. The exact GP predicts so
// when asked for local prediction (`nn`, docs/design.md §4.3), the Vecchia GP
// always, and the online survey's belief for its bins' variances.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "safepath/gp/exact/neighbours.hpp"
#include "safepath/gp/kernel.hpp"
#include "safepath/gp/regression.hpp"

namespace safepath::gp {

// A local GP's means at a fixed list of queries, kept so that a later call can
// recompute only the queries whose neighbourhood changed.
struct LocalMeans {
  Eigen::VectorXd mean;
  std::vector<std::uint32_t> rows;  // k per query: its neighbours' rows of the training inputs
  std::vector<double> reach2;       // per query: squared distance to its farthest neighbour
  std::size_t k = 0;
};

// The mean of predict_from_neighbours (the same arithmetic, so the same bits)
// at the queries with stale[q] != 0, or at every query if `stale` is empty
// (then `out` is resized to them); the others keep what `out` holds.
void update_local_means(const Kernel& kernel, double sn2, double jitter, const NearestNeighbours& index,
                        const Eigen::VectorXd& y, const std::vector<Point>& queries, std::size_t k,
                        const std::vector<char>& stale, LocalMeans& out);

// Each query conditioned on its k nearest observations: an exact GP on those
// k with the given kernel and noise (plus `jitter` on the diagonal). The mean
// and, if asked, the latent and noisy variances (prediction blocks in parallel).
Prediction predict_from_neighbours(const Kernel& kernel, double sn2, double jitter, const NearestNeighbours& index,
                                        const Eigen::VectorXd& y, const Eigen::MatrixXd& Xs, std::size_t k,
                                        bool with_variance);

}  // namespace safepath::gp

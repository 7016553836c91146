#pragma once
// The local GP: each query conditioned on its k nearest observations
// (neighbours.hpp) by an exact GP on those k alone. The exact GP predicts so
// when asked for local prediction (`nn`, docs/design.md §4.3), the Vecchia GP
// always, and the online survey's belief for its bins' variances.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "safepath/gp/exact/grid_prediction.hpp"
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

// How many nearest observations a local posterior variance conditions on
// (the online survey's bins, the risk-aware plans' sd): for nearly
// noise-free bin means the variance given all the data is dominated by them.
inline constexpr std::size_t kVarianceNeighbours = 24;

// The latent posterior variance of `gp` (its kernel, noise and jitter) at
// the rows of Xs, each conditioned on its k nearest rows of (X, y), the data
// `gp` was fitted to.
Eigen::VectorXd local_latent_variance(const Regression& gp, const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                      const Eigen::MatrixXd& Xs, std::size_t k = kVarianceNeighbours);

// local_latent_variance at a fixed list of queries, kept between calls on
// data that grow: a query keeps its variance while the kernel, noise and
// jitter are the same and no observation added since lies within (a hair
// beyond) its farthest neighbour. Its neighbours are then the same points,
// taken in the same order (NearestNeighbours sorts them by position), so the
// kept value has the same bits as a recomputed one. Any other change (other
// queries, hyperparameters, an observation gone or moved) recomputes every
// query. The online survey asks for its bins' variances after every leg, and
// a leg reaches only the bins near it (issue 44). One thread at a time.
class LocalVarianceMemo {
 public:
  Eigen::VectorXd variance(const Regression& gp, const Eigen::MatrixXd& X, const Eigen::MatrixXd& Xs,
                           std::size_t k = kVarianceNeighbours);
  // The queries the last call recomputed (all of them on a first call).
  std::size_t last_recomputed() const { return recomputed_; }

 private:
  Eigen::MatrixXd queries_;
  Eigen::VectorXd hyper_;
  double sn2_ = 0.0, jitter_ = 0.0;
  std::size_t k_ = 0, recomputed_ = 0;
  std::vector<std::pair<double, double>> seen_;  // the observations' positions, sorted
  Eigen::VectorXd variance_;
  std::vector<double> reach2_;  // per query: squared distance to its farthest neighbour
};

// Its square root at every cell centre of `grid`, in the grid's order. Conditioning on fewer
// observations never lowers a Gaussian posterior's variance, so this bounds
// the sd given all of them from above and equals it once k covers the data:
// the cautious side, for the risk-aware plans (plan/risk.hpp).
Eigen::VectorXd local_grid_sd(const Regression& gp, const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                              const GridGeometry& grid, std::size_t k = kVarianceNeighbours);

}  // namespace safepath::gp

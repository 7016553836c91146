#pragma once
// Nearest observations of a query point (a nanoflann k-d tree over the
// training inputs), with ties in distance broken by position so that the
// answer does not depend on the order the points were given in. Binned survey
// data sit on a lattice, where equal distances are the rule, not the
// exception. Used by local prediction (exact GP with k neighbours, Vecchia).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "safepath/gp/kernel.hpp"
#include "safepath/gp/regression.hpp"

namespace safepath::gp {

class NearestNeighbours {
 public:
  explicit NearestNeighbours(const Eigen::MatrixXd& X);  // rows are points (n x 2)
  ~NearestNeighbours();
  NearestNeighbours(const NearestNeighbours&) = delete;
  NearestNeighbours& operator=(const NearestNeighbours&) = delete;

  // Indices (rows of X) of the min(k, n) points nearest to q, sorted by position.
  std::vector<std::size_t> nearest(const Point& q, std::size_t k) const;
  const std::vector<Point>& points() const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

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

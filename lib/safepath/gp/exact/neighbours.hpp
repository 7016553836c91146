#pragma once
// Nearest observations of a query point (a nanoflann k-d tree over the
// training inputs), with ties in distance broken by position so that the
// answer does not depend on the order the points were given in. Binned survey
// data sit on a lattice, where equal distances are the rule, not the
// exception. The local GP (local_gp.hpp) is built on it.
#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <vector>

#include "safepath/gp/kernel.hpp"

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

}  // namespace safepath::gp

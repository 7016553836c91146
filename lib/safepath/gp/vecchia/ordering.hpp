#pragma once
// The structure of a Vecchia approximation: an ordering of the observations
// and, for each, the set of at most m earlier observations it is conditioned
// on (its m nearest among those before it). Both depend on the inputs only,
// never on the hyperparameters, so a hyperparameter fit builds them once.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace safepath::gp {

enum class VecchiaOrdering {
  // Each next point is the one farthest from all points before it (ties: the
  // lowest row), starting nearest the centroid. Early points then cover the
  // whole area coarsely and later ones refine it, so a point's neighbours
  // span both near and far scales; it is the more accurate ordering for
  // small m (Guinness 2018, Technometrics 60(4)), the default here.
  MaxMin,
  // A seeded uniform permutation (random_permutation in hyper_fit.hpp).
  Random,
};

// "maxmin" / "random", and back (std::invalid_argument naming `what` otherwise).
std::string to_string(VecchiaOrdering ordering);
VecchiaOrdering parse_ordering(const std::string& text, const std::string& what = "ordering");

// Exact max-min ordering of the rows of X (n x 2) in O(n log n) expected: a
// lazy max-heap of distances to the chosen set, and after choosing a point at
// distance l only the points within l of it can come closer.
std::vector<Eigen::Index> maxmin_order(const Eigen::MatrixXd& X);

// For each position i of rows already in order, the positions of its
// min(i, m) nearest among positions 0..i-1 (ties: the earlier position),
// ascending. CSR layout: point i's set is index[start[i] .. start[i+1]).
struct ConditioningSets {
  std::vector<std::int64_t> start;  // n + 1
  std::vector<std::int32_t> index;  // 32 bits: a few million points times m
  Eigen::Index size() const { return static_cast<Eigen::Index>(start.size()) - 1; }
  int count(Eigen::Index i) const { return static_cast<int>(start[i + 1] - start[i]); }
  const std::int32_t* of(Eigen::Index i) const { return index.data() + start[i]; }
};

// Xo: the points in conditioning order (n x 2); m >= 0. Spread over threads();
// the result does not depend on the thread count. Uses k-d trees over the
// prefixes 0..2^k-1: a point at position i searches the smallest prefix that
// holds all of 0..i-1, so at least half of what it searches is eligible.
ConditioningSets nearest_earlier(const Eigen::MatrixXd& Xo, int m);

}  // namespace safepath::gp

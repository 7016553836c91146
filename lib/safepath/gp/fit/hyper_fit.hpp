#pragma once
// Type-II maximum likelihood: minimise the NLML over the log hyperparameters
// (kernel's and log sn) with L-BFGS-B (LBFGSpp) inside a box. docs/design.md §4.3: each
// update may change every hyperparameter by at most 200 %, new in
// [old/3, 3 old], i.e. the box +-log 3 around the current log values.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "safepath/gp/linalg/cholesky.hpp"
#include "safepath/gp/regression.hpp"
#include "safepath/core/settings.hpp"

namespace safepath::gp {

struct FitOptions {
  // Box half-width as a factor: new in [old / max_factor, old * max_factor].
  // 0 (or any value <= 1) means no box (bounds +-1e3 in log space).
  double max_factor = 3.0;
  int max_iterations = 100;   // L-BFGS-B iterations
  int max_evaluations = 300;  // NLML + gradient evaluations, including the start
  double epsilon = 1e-5;      // projected-gradient tolerance (absolute)
  // Stop once an iteration lowers the NLML by less than delta * |NLML|. At
  // 1e-6 that is about 1e-3 for a survey's thousand bins, far below the
  // likelihood's own resolution (a likelihood-ratio interval spans 0.5 in
  // NLML), where 1e-10 spent a third of the evaluations polishing digits no
  // estimate carries (issue 31: 39 % fewer evaluations over nine units of
  // the kernel study; each unit's mean RMSE moved by at most 0.3 %).
  double delta = 1e-6;
};

template <class V, class S>
core::if_settings<S, FitOptions> describe(V& v, S& c) {
  v.setting("max_factor", c.max_factor, "refit box half-width as a factor of the previous value (<= 1: no box)");
  v.setting("max_iterations", c.max_iterations, "L-BFGS-B iterations");
  v.setting("max_evaluations", c.max_evaluations, "NLML + gradient evaluations, the start included");
  v.setting("epsilon", c.epsilon, "projected-gradient tolerance");
  v.setting("delta", c.delta, "relative NLML decrease that ends the fit");
}

struct FitResult {
  Eigen::VectorXd start;  // [kernel..., log sn] at the start
  Eigen::VectorXd hyper;  // the best point found (never worse than the start)
  Eigen::VectorXd lower, upper;
  double start_nlml = 0.0;
  double nlml = 0.0;
  int evaluations = 0;
  int failed_evaluations = 0;  // Cholesky failures met on the way (treated as +huge)
  std::string stop;            // "converged", "iteration limit", "evaluation limit", or the solver's message
};

// Bounds around `log_hyper` for a given factor (see FitOptions::max_factor).
void box_around(const Eigen::VectorXd& log_hyper, double max_factor, Eigen::VectorXd& lower, Eigen::VectorXd& upper);

// Starts from model's current hyperparameters; returns the best point found,
// even when LBFGSpp's line search throws. `model` itself is not changed.
// Throws CholeskyError if not even the start point can be factorised.
FitResult fit_hyperparameters(const Regression& model, const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                              const FitOptions& options = {});

// A seeded permutation of 0..n-1. Deterministic: a Fisher-Yates shuffle on
// std::mt19937_64 with an explicit bounded transform, so no library
// distribution is involved.
std::vector<Eigen::Index> random_permutation(Eigen::Index n, std::uint64_t seed);
// A seeded random subset of `count` of the row indices 0..n-1 (count <= n),
// ascending: the first `count` of random_permutation(n, seed). Subsets of one
// seed are nested: a smaller count keeps a subset of a larger one's rows.
std::vector<Eigen::Index> random_subset(Eigen::Index n, Eigen::Index count, std::uint64_t seed);
// A seeded random half (floor(n/2), at least 1) of the row indices 0..n-1,
// ascending: random_subset(n, max(1, n / 2), seed).
std::vector<Eigen::Index> random_half(Eigen::Index n, std::uint64_t seed);
// The rows of X and y at `rows`.
Eigen::MatrixXd select_rows(const Eigen::MatrixXd& X, const std::vector<Eigen::Index>& rows);
Eigen::VectorXd select_rows(const Eigen::VectorXd& y, const std::vector<Eigen::Index>& rows);

}  // namespace safepath::gp

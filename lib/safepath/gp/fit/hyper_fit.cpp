#include "safepath/gp/fit/hyper_fit.hpp"

#include <LBFGSB.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "safepath/core/text.hpp"

namespace safepath::gp {
namespace {

struct EvaluationLimit {};  // thrown from the objective to stop the solver

}  // namespace

void box_around(const Eigen::VectorXd& log_hyper, double max_factor, Eigen::VectorXd& lower,
                Eigen::VectorXd& upper) {
  const double half = (max_factor > 1.0 && std::isfinite(max_factor)) ? std::log(max_factor) : 1e3;
  lower = log_hyper.array() - half;
  upper = log_hyper.array() + half;
}

FitResult fit_hyperparameters(const Regression& model, const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                              const FitOptions& options) {
  const std::unique_ptr<Regression> gp = model.unfitted_clone();
  FitResult result;
  result.start = gp->hyper();
  box_around(result.start, options.max_factor, result.lower, result.upper);
  gp->fit(X, y);  // throws if the start itself cannot be factorised
  result.start_nlml = gp->nlml();
  result.hyper = result.start;
  result.nlml = result.start_nlml;

  // The objective keeps the best point seen: LBFGSpp may throw from its line
  // search (or we stop it at the evaluation limit) with x at a trial point.
  int evaluations = 0;
  auto objective = [&](const Eigen::VectorXd& h, Eigen::VectorXd& grad) -> double {
    if (evaluations >= options.max_evaluations) throw EvaluationLimit{};
    ++evaluations;
    // Guard against round-off just outside the box.
    const Eigen::VectorXd inside = h.cwiseMax(result.lower).cwiseMin(result.upper);
    double f = 0.0;
    try {
      // The solver's first point is the start, already conditioned on above.
      if (!gp->fitted() || inside != gp->hyper()) gp->set_hyper(inside);
      if (!gp->fitted()) gp->fit(X, y);
      f = gp->nlml_and_gradient(grad);
    } catch (const CholeskyError&) {
      // An unusable point: report it as far worse than anything seen, so the
      // line search backs off (finite, so LBFGSpp's arithmetic stays sane).
      ++result.failed_evaluations;
      grad.setZero();
      return result.nlml + 1e10 * (1.0 + std::abs(result.nlml));
    }
    if (f < result.nlml) {
      result.nlml = f;
      result.hyper = inside;
    }
    return f;
  };

  LBFGSpp::LBFGSBParam<double> param;
  param.max_iterations = options.max_iterations;
  param.epsilon = options.epsilon;
  param.epsilon_rel = 0.0;
  param.delta = options.delta;
  param.past = 1;
  LBFGSpp::LBFGSBSolver<double> solver(param);
  Eigen::VectorXd x = result.start;
  double fx = 0.0;
  // Counted evaluations are the solver's own (its first is the start point).
  try {
    const int iterations = solver.minimize(objective, x, fx, result.lower, result.upper);
    result.stop = iterations >= options.max_iterations ? "iteration limit" : "converged";
  } catch (const EvaluationLimit&) {
    result.stop = "evaluation limit";
  } catch (const std::exception& e) {
    result.stop = std::string("solver stopped: ") + e.what();
  }
  result.evaluations = evaluations;
  return result;
}

std::vector<Eigen::Index> random_permutation(Eigen::Index n, std::uint64_t seed) {
  std::vector<Eigen::Index> idx(static_cast<std::size_t>(std::max<Eigen::Index>(0, n)));
  for (Eigen::Index i = 0; i < n; ++i) idx[static_cast<std::size_t>(i)] = i;
  std::mt19937_64 rng(seed);
  for (std::size_t i = idx.size(); i > 1; --i) {
    // Unbiased-enough bounded draw: the high bits of a 64 x 64 -> 128 product.
    const auto j = static_cast<std::size_t>((static_cast<unsigned __int128>(rng()) * i) >> 64);
    std::swap(idx[i - 1], idx[j]);
  }
  return idx;
}

std::vector<Eigen::Index> random_subset(Eigen::Index n, Eigen::Index count, std::uint64_t seed) {
  if (count < 0 || count > std::max<Eigen::Index>(0, n))
    throw std::invalid_argument("random_subset: " + std::to_string(count) + " of " + std::to_string(n) + " rows");
  std::vector<Eigen::Index> idx = random_permutation(n, seed);
  idx.resize(static_cast<std::size_t>(count));
  std::sort(idx.begin(), idx.end());
  return idx;
}

std::vector<Eigen::Index> random_half(Eigen::Index n, std::uint64_t seed) {
  return random_subset(n, n == 0 ? 0 : std::max<Eigen::Index>(1, n / 2), seed);
}

Eigen::MatrixXd select_rows(const Eigen::MatrixXd& X, const std::vector<Eigen::Index>& rows) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(rows.size()), X.cols());
  for (std::size_t r = 0; r < rows.size(); ++r) out.row(static_cast<Eigen::Index>(r)) = X.row(rows[r]);
  return out;
}

Eigen::VectorXd select_rows(const Eigen::VectorXd& y, const std::vector<Eigen::Index>& rows) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) out[static_cast<Eigen::Index>(r)] = y[rows[r]];
  return out;
}

}  // namespace safepath::gp

#include "gp/cholesky.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "gp/lapack.hpp"

namespace safepath::gp {
namespace {

// Below this size the factorisation runs in the calling thread with Eigen's
// unblocked LLT (the local GP's 10 x 10 systems, solved from many threads at
// once); from it on, LAPACK's blocked, threaded dpotrf.
constexpr Eigen::Index kLapackFrom = 64;

bool factor_in_place(Eigen::Ref<Eigen::MatrixXd> A) {
  if (A.rows() >= kLapackFrom) return lapack::cholesky_lower(A) && A.diagonal().allFinite();
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(A);
  return llt.info() == Eigen::Success && A.diagonal().allFinite();
}

}  // namespace

bool CholeskyFactor::compute(Eigen::MatrixXd A) {
  L_ = std::move(A);
  return factor_in_place(L_);
}

bool CholeskyFactor::extend(const Eigen::MatrixXd& B, Eigen::MatrixXd C) {
  const Eigen::Index n = L_.rows(), k = C.rows();
  if (B.rows() != n || B.cols() != k || C.cols() != k)
    throw std::invalid_argument("CholeskyFactor::extend: blocks of " + std::to_string(B.rows()) + " x " +
                                std::to_string(B.cols()) + " and " + std::to_string(C.rows()) + " x " +
                                std::to_string(C.cols()) + " do not fit a factor of size " + std::to_string(n));
  // [A B; B' C] = [L 0; X' S][L' X; 0 S'] with X = L^-1 B and S S' = C - X'X.
  Eigen::MatrixXd X = B;
  if (n > 0) lapack::solve_lower_in_place(L_, X);
  lapack::subtract_gram_lower(X, C);
  if (!factor_in_place(C)) return false;
  Eigen::MatrixXd grown(n + k, n + k);
  grown.topLeftCorner(n, n) = L_;
  grown.bottomLeftCorner(k, n) = X.transpose();
  grown.bottomRightCorner(k, k) = C;
  grown.topRightCorner(n, k).setZero();
  L_ = std::move(grown);
  return true;
}

Eigen::VectorXd CholeskyFactor::solve(const Eigen::VectorXd& b) const {
  Eigen::VectorXd x = matrixL().solve(b);
  L_.transpose().triangularView<Eigen::Upper>().solveInPlace(x);
  return x;
}

double CholeskyFactor::log_det() const { return 2.0 * L_.diagonal().array().log().sum(); }

CholeskyResult robust_cholesky(Eigen::MatrixXd Ky, const std::string& what) {
  CholeskyResult out;
  if (!Ky.allFinite())
    throw CholeskyError(what + ": Cholesky of K + sn^2 I impossible, the covariance has non-finite entries "
                               "(overflowing hyperparameters?)");
  if (out.factor.compute(Ky)) return out;
  const double scale = Ky.diagonal().mean();
  const Eigen::VectorXd diagonal = Ky.diagonal();
  for (double j = 1e-10; j <= 1.5e-4; j *= 10.0) {
    out.jitter = j * scale;
    Ky.diagonal() = diagonal.array() + out.jitter;
    if (out.factor.compute(Ky)) return out;
  }
  throw CholeskyError(what + ": Cholesky of K + sn^2 I failed (not positive definite even with jitter up to 1e-4 "
                             "x mean diagonal); try a larger noise sd or other hyperparameters");
}

Eigen::MatrixXd inverse_from_factor_lower(const CholeskyFactor& factor) {
  Eigen::MatrixXd inv = factor.matrix();
  lapack::inverse_from_cholesky_lower(inv);  // dpotri: n^3/3 + n^3/3 flops
  return inv;
}

}  // namespace safepath::gp

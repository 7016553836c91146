#include "safepath/gp/linalg/cholesky.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "safepath/gp/linalg/lapack.hpp"

namespace safepath::gp {

const std::vector<double>& jitter_factors() {
  static const std::vector<double> factors = [] {
    std::vector<double> f;
    for (double j = 1e-10; j <= 1.5e-4; j *= 10.0) f.push_back(j);  // the values the escalation has always used
    return f;
  }();
  return factors;
}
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
  if (A.rows() != A.cols()) throw std::invalid_argument("CholeskyFactor::compute: matrix is not square");
  n_ = A.rows();
  storage_ = std::move(A);
  return factor_in_place(storage_);
}

CholeskyFactor::View CholeskyFactor::prepare(Eigen::Index n) {
  if (storage_.rows() < n) storage_.resize(n, n);
  n_ = n;
  return storage_.topLeftCorner(n, n);
}

double CholeskyFactor::factorize(const std::string& what) {
  View A = storage_.topLeftCorner(n_, n_);
  const Eigen::VectorXd diagonal = A.diagonal();
  if (factor_in_place(A)) return 0.0;
  // Only a failed factorisation needs the finiteness check: a non-finite entry
  // of the lower triangle reaches its row's pivot, and factor_in_place fails
  // on a non-finite pivot as well as on a non-positive one (dpotrf and Eigen
  // test only the latter). The strict upper triangle still holds K_y as given
  // (the factorisation reads and writes only the lower one).
  bool finite = diagonal.allFinite();
  for (Eigen::Index c = 1; finite && c < n_; ++c) finite = A.col(c).head(c).allFinite();
  if (!finite)
    throw CholeskyError(what + ": Cholesky of K + sn^2 I impossible, the covariance has non-finite entries "
                               "(overflowing hyperparameters?)");
  const double scale = diagonal.mean();
  for (const double j : jitter_factors()) {
    for (Eigen::Index c = 0; c + 1 < n_; ++c) A.col(c).tail(n_ - c - 1) = A.row(c).tail(n_ - c - 1).transpose();
    A.diagonal() = diagonal.array() + j * scale;
    if (factor_in_place(A)) return j * scale;
  }
  throw CholeskyError(what + ": Cholesky of K + sn^2 I failed (not positive definite even with jitter up to 1e-4 "
                             "x mean diagonal); try a larger noise sd or other hyperparameters");
}

bool CholeskyFactor::extend(const Eigen::MatrixXd& B, Eigen::MatrixXd C) {
  const Eigen::Index n = n_, k = C.rows();
  if (B.rows() != n || B.cols() != k || C.cols() != k)
    throw std::invalid_argument("CholeskyFactor::extend: blocks of " + std::to_string(B.rows()) + " x " +
                                std::to_string(B.cols()) + " and " + std::to_string(C.rows()) + " x " +
                                std::to_string(C.cols()) + " do not fit a factor of size " + std::to_string(n));
  // [A B; B' C] = [L 0; X' S][L' X; 0 S'] with X = L^-1 B and S S' = C - X'X.
  Eigen::MatrixXd X = B;
  if (n > 0) lapack::solve_lower_in_place(matrix(), X);
  lapack::subtract_gram_lower(X, C);
  if (!factor_in_place(C)) return false;
  if (storage_.rows() < n + k) {
    Eigen::MatrixXd grown(std::max(n + k, n + n / 2), std::max(n + k, n + n / 2));
    grown.topLeftCorner(n, n).triangularView<Eigen::Lower>() = matrix().triangularView<Eigen::Lower>();
    storage_ = std::move(grown);
  }
  storage_.block(n, 0, k, n) = X.transpose();
  storage_.block(n, n, k, k) = C;
  n_ = n + k;
  return true;
}

Eigen::VectorXd CholeskyFactor::solve(const Eigen::VectorXd& b) const {
  Eigen::VectorXd x = matrixL().solve(b);
  matrix().transpose().triangularView<Eigen::Upper>().solveInPlace(x);
  return x;
}

double CholeskyFactor::log_det() const { return 2.0 * matrix().diagonal().array().log().sum(); }

CholeskyResult robust_cholesky(Eigen::MatrixXd Ky, const std::string& what) {
  CholeskyResult out;
  out.factor.prepare(Ky.rows()) = Ky;
  out.jitter = out.factor.factorize(what);
  return out;
}

Eigen::MatrixXd inverse_from_factor_lower(const CholeskyFactor& factor) {
  Eigen::MatrixXd inv;
  inverse_from_factor_lower(factor, inv);
  return inv;
}

void inverse_from_factor_lower(const CholeskyFactor& factor, Eigen::MatrixXd& out) {
  out.resize(factor.size(), factor.size());
  out.triangularView<Eigen::Lower>() = factor.matrixL();
  lapack::inverse_from_cholesky_lower(out);  // dpotri: n^3/3 + n^3/3 flops
}

}  // namespace safepath::gp

#pragma once
// The Cholesky factor Ky = L L' of the GP's covariance (LAPACK dpotrf on all
// threads(), Eigen's LLT for small systems); its extension by new rows; the
// jitter escalation around it; and Ky^-1 from the factor (for the gradient).
#include <Eigen/Core>
#include <stdexcept>
#include <string>

namespace safepath::gp {

// Ky stayed indefinite (or non-finite) even after jitter escalation.
class CholeskyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CholeskyFactor {
 public:
  // Factorises the symmetric A (only its lower triangle is read). Returns
  // false if A is not positive definite (or has non-finite entries).
  bool compute(Eigen::MatrixXd A);
  // Grows the factor of A to that of [A B; B' C] (B n x k, C k x k symmetric,
  // lower triangle read) in O(n^2 k) instead of refactorising in O(n^3).
  // Returns false, leaving the factor as it was, if the new matrix is not
  // positive definite.
  bool extend(const Eigen::MatrixXd& B, Eigen::MatrixXd C);
  Eigen::Index size() const { return L_.rows(); }
  // The lower triangle is L; the strictly upper part is unspecified.
  const Eigen::MatrixXd& matrix() const { return L_; }
  Eigen::TriangularView<const Eigen::MatrixXd, Eigen::Lower> matrixL() const {
    return L_.triangularView<Eigen::Lower>();
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;  // Ky^-1 b
  double log_det() const;                                 // log det Ky

 private:
  Eigen::MatrixXd L_;
};

// Jitter escalation: first a plain Cholesky of Ky; if that fails, jitter
// j * mean(diag Ky) is added for j = 1e-10, 1e-9, ..., 1e-4.
struct CholeskyResult {
  CholeskyFactor factor;
  double jitter = 0.0;  // absolute amount added to the diagonal
};
// `what` names the model in the error message.
CholeskyResult robust_cholesky(Eigen::MatrixXd Ky, const std::string& what);

// Ky^-1 from its factor, lower triangle only (the upper is unspecified), in
// about n^3/3 + n^3/3 flops (LAPACK dpotri) spread over threads().
Eigen::MatrixXd inverse_from_factor_lower(const CholeskyFactor& factor);

}  // namespace safepath::gp

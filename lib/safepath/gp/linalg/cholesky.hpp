#pragma once
// The Cholesky factor Ky = L L' of the GP's covariance (LAPACK dpotrf on all
// threads(), Eigen's LLT for small systems); its extension by new rows; the
// jitter escalation around it; and Ky^-1 from the factor (for the gradient).
#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <vector>

namespace safepath::gp {

// Ky stayed indefinite (or non-finite) even after jitter escalation.
class CholeskyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CholeskyFactor {
 public:
  using View = Eigen::Block<Eigen::MatrixXd>;
  using ConstView = Eigen::Block<const Eigen::MatrixXd>;

  // Factorises the symmetric A (only its lower triangle is read). Returns
  // false if A is not positive definite (or has non-finite entries).
  bool compute(Eigen::MatrixXd A);

  // The same without a fresh n x n allocation: prepare(n) hands out the
  // factor's own storage (kept from earlier factorisations when it is large
  // enough), the caller writes the symmetric matrix there, then factorize()
  // runs in place. On these machines first touching fresh memory costs about
  // as much as the factorisation itself at n = 4000, and a hyperparameter fit
  // factorises the same size dozens of times.
  View prepare(Eigen::Index n);
  // Factorises what prepare() handed out. Jitter escalation: if the plain
  // factorisation fails, j * mean(diag) is added for j = 1e-10 ... 1e-4 and
  // it is retried (the matrix is restored from its strictly upper triangle,
  // which factorising leaves alone, so the caller must fill both triangles).
  // Returns the jitter used; throws CholeskyError naming `what` if even 1e-4
  // fails or an entry is not finite.
  double factorize(const std::string& what);

  // Grows the factor of A to that of [A B; B' C] (B n x k, C k x k symmetric,
  // lower triangle read) in O(n^2 k) instead of refactorising in O(n^3); the
  // storage grows geometrically, so a survey's turns rarely reallocate.
  // Returns false, leaving the factor as it was, if the new matrix is not
  // positive definite.
  bool extend(const Eigen::MatrixXd& B, Eigen::MatrixXd C);

  Eigen::Index size() const { return n_; }
  // Size 0, keeping the storage for the next prepare().
  void clear() { n_ = 0; }
  // The lower triangle is L; the strictly upper part is unspecified.
  ConstView matrix() const { return storage_.topLeftCorner(n_, n_); }
  // Holds the block by value (Eigen nests blocks by value), so the view may
  // outlive the temporary matrix().
  auto matrixL() const { return matrix().triangularView<Eigen::Lower>(); }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;  // Ky^-1 b
  double log_det() const;                                 // log det Ky

 private:
  Eigen::MatrixXd storage_;  // capacity x capacity; L is its top-left n_ x n_ corner
  Eigen::Index n_ = 0;
};

// The jitter escalation's factors j, tried in order (j * mean(diag Ky) on
// the diagonal): 1e-10, 1e-9, ..., 1e-4. Shared by the exact and the Vecchia GP.
const std::vector<double>& jitter_factors();

// Jitter escalation: first a plain Cholesky of Ky; if that fails, jitter
// j * mean(diag Ky) is added for j = 1e-10, 1e-9, ..., 1e-4.
struct CholeskyResult {
  CholeskyFactor factor;
  double jitter = 0.0;  // absolute amount added to the diagonal
};
// `what` names the model in the error message.
CholeskyResult robust_cholesky(Eigen::MatrixXd Ky, const std::string& what);

// Ky^-1 from its factor, lower triangle only (the upper is unspecified), in
// about n^3/3 + n^3/3 flops (LAPACK dpotri) spread over threads(). The second
// form writes into `out`, reusing its memory when it has the right size.
Eigen::MatrixXd inverse_from_factor_lower(const CholeskyFactor& factor);
void inverse_from_factor_lower(const CholeskyFactor& factor, Eigen::MatrixXd& out);

}  // namespace safepath::gp

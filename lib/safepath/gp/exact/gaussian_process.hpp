#pragma once
// Exact GP regression in GPML's conventions: zero mean, Gaussian likelihood
// with noise sd sn (hyperparameter log sn, last), inference by the Cholesky
// factor of Ky = K + sn^2 I. Optionally predicts locally: each query then uses
// an exact GP on only its k nearest observations (k-d tree), with the same
// hyperparameters (docs/design.md §4.3 uses k = 10 for `nn`).
#include <Eigen/Core>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "safepath/gp/linalg/cholesky.hpp"
#include "safepath/gp/exact/grid_prediction.hpp"
#include "safepath/gp/kernel.hpp"
#include "safepath/gp/exact/neighbours.hpp"
#include "safepath/gp/regression.hpp"

namespace safepath::gp {

class OffsetCovariance;

class GaussianProcess final : public Regression {
 public:
  GaussianProcess(std::unique_ptr<Kernel> kernel, double log_sn);
  GaussianProcess(const GaussianProcess& other);
  GaussianProcess& operator=(const GaussianProcess& other);
  GaussianProcess(GaussianProcess&&) noexcept;
  GaussianProcess& operator=(GaussianProcess&&) noexcept;
  ~GaussianProcess() override;
  std::unique_ptr<Regression> clone() const override { return std::make_unique<GaussianProcess>(*this); }
  std::unique_ptr<Regression> unfitted_clone() const override;
  std::string inference() const override { return "exact"; }

  // k nearest observations per prediction (0 = exact GP, the default).
  void set_local_neighbours(int k);
  int local_neighbours() const { return local_k_; }

  // Conditions on the data (X n x 2 metres, y n): Cholesky, alpha = Ky^-1 y.
  // K, and the NLML gradient's contraction, come from a table over the
  // pairs' offsets when the kernel is stationary and X has few distinct
  // offsets (binned survey data; offset_covariance.hpp), equal to the
  // pairwise forms up to round-off.
  // Throws CholeskyError if Ky cannot be factorised. When the GP is fitted and
  // X begins with the rows it was fitted on (a survey adding observations at
  // the same hyperparameters), the factor is extended by the new rows in
  // O(n^2 k) instead of refactorised in O(n^3); y may change in full. The
  // result equals a refactorisation up to round-off.
  void fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) override;
  // Back to unfitted, keeping kernel and hyperparameters (so that a following
  // set_hyper does not refactorise data about to be replaced).
  void forget_data() override;
  bool fitted() const override { return fitted_; }
  // Whether the last fit() extended the previous factor (rather than factorising).
  bool last_fit_extended() const { return last_fit_extended_; }
  Eigen::Index size() const override { return X_.rows(); }
  double jitter() const override { return jitter_; }

  // Negative log marginal likelihood of the fitted data, and its gradient
  // w.r.t. hyper() (1/2 tr((Ky^-1 - a a') dKy/dtheta), contracted elementwise).
  // nlml_gradient works in a scratch matrix of the object's own: one thread
  // at a time per GaussianProcess (copies are independent).
  double nlml() const override;
  Eigen::VectorXd nlml_gradient() const override;

  // Predictions at the rows of Xs, in blocks (mean-only is much cheaper).
  Prediction predict(const Eigen::MatrixXd& Xs, bool with_variance = true) const override;
  // The mean at every cell centre of a grid: through the offset table of
  // grid_prediction.hpp when the kernel is stationary, prediction is exact and
  // the data sit on the grid's lattice (binned survey data do), else predict().
  // A local GP keeps its last grid mean: if since then the observations were
  // only added to at the same hyperparameters and jitter (a survey's turns
  // between refits), only the cells whose neighbours or their targets changed
  // are recomputed, and the others keep the same bits a full pass gives them.
  // That memory makes this one thread at a time per object, as nlml_gradient.
  Eigen::VectorXd predict_grid_mean(const GridGeometry& grid) const override;
  // K** - K*X Ky^-1 KX* from the factor, whatever the local prediction setting.
  Eigen::MatrixXd posterior_covariance(const Eigen::MatrixXd& Xs) const override;

 private:
  void on_hyper_changed() override;  // refactorises if fitted
  void require_fitted(const char* what) const;
  void factorize();
  bool condition_on_more(const Eigen::MatrixXd& X, const Eigen::VectorXd& y);
  void solve_for_targets();  // alpha and the NLML from the factor and y_
  // The offset table for data X with this kernel, or none.
  std::shared_ptr<const OffsetCovariance> offsets_for(const Eigen::MatrixXd& X) const;
  Prediction predict_exact(const Eigen::MatrixXd& Xs, bool with_variance) const;
  Prediction predict_local(const Eigen::MatrixXd& Xs, bool with_variance) const;
  Eigen::VectorXd local_grid_mean(const GridGeometry& grid) const;

  int local_k_ = 0;
  bool fitted_ = false;
  bool last_fit_extended_ = false;
  Eigen::MatrixXd X_;
  Eigen::VectorXd y_;
  CholeskyFactor factor_;
  Eigen::VectorXd alpha_;
  double nlml_ = 0.0;
  double jitter_ = 0.0;
  mutable Eigen::MatrixXd gradient_work_;  // scratch of nlml_gradient (not copied)
  std::shared_ptr<const NearestNeighbours> neighbours_;  // immutable once built; shared by copies
  struct LocalGridMemo;
  mutable std::unique_ptr<LocalGridMemo> local_memo_;  // the last local grid mean (not copied)
  // X_ with few distinct offsets, for a stationary kernel: K and the
  // gradient's contraction by offset (offset_covariance.hpp). Immutable;
  // shared by copies.
  std::shared_ptr<const OffsetCovariance> offsets_;
};

// 1/2 y' Ky^-1 y + sum log diag L + n/2 log 2 pi, from a factor and alpha.
double nlml_from_factor(const CholeskyFactor& factor, const Eigen::VectorXd& y, const Eigen::VectorXd& alpha);

}  // namespace safepath::gp

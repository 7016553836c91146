#pragma once
// What a GP regression offers the hyperparameter fit, the survey-time model,
// the studies and the drivers, whatever its inference: the exact GP
// (gaussian_process.hpp, a Cholesky factor of all n observations) or the
// Vecchia approximation (vecchia.hpp, each observation conditioned on its m
// nearest earlier ones). GPML's conventions throughout: zero mean, Gaussian
// noise with sd sn, hyperparameters on the log scale, the kernel's in GPML
// order then log sn (last).
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "safepath/gp/exact/grid_prediction.hpp"
#include "safepath/gp/kernel.hpp"

namespace safepath::gp {

struct Prediction {
  Eigen::VectorXd mean;        // posterior mean of f (= of y: zero mean, Gaussian noise)
  Eigen::VectorXd var_latent;  // posterior variance of f (negative round-off clipped to 0, as GPML)
  Eigen::VectorXd var_noisy;   // var_latent + sn^2
};

class Regression {
 public:
  // Throws std::invalid_argument without a kernel or with a non-finite log sn.
  Regression(std::unique_ptr<Kernel> kernel, double log_sn);
  virtual ~Regression();
  virtual std::unique_ptr<Regression> clone() const = 0;
  // The same kernel, hyperparameters and settings, without the data (unfitted):
  // what a fit on other data starts from, without copying an n x n factor.
  virtual std::unique_ptr<Regression> unfitted_clone() const = 0;

  // "exact", or the approximation and its settings, e.g. "vecchia(m=30, maxmin)".
  virtual std::string inference() const = 0;

  const Kernel& kernel() const { return *kernel_; }
  double log_sn() const { return log_sn_; }
  int num_hyper() const { return kernel_->num_hyper() + 1; }
  // [kernel's log hyperparameters..., log sn]; names end with "log_sn".
  Eigen::VectorXd hyper() const;
  std::vector<std::string> hyper_names() const;
  // Throws std::invalid_argument on a wrong count or a non-finite value; a
  // fitted model conditions on its data again at the new values, and if that
  // throws CholeskyError it is left unfitted at the new values (fit() again).
  void set_hyper(const Eigen::VectorXd& log_hyper);

  // Conditions on the data (X n x 2 metres, y n). Throws std::invalid_argument
  // on malformed data and CholeskyError if a covariance cannot be factorised.
  virtual void fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) = 0;
  // Back to unfitted, keeping kernel and hyperparameters (so that a following
  // set_hyper does not condition on data about to be replaced).
  virtual void forget_data() = 0;
  virtual bool fitted() const = 0;
  virtual Eigen::Index size() const = 0;
  // Diagonal jitter the last conditioning needed (0 if none).
  virtual double jitter() const { return 0.0; }

  // Negative log marginal likelihood of the fitted data (the approximation's
  // own, for an approximate inference) and its gradient w.r.t. hyper().
  virtual double nlml() const = 0;
  virtual Eigen::VectorXd nlml_gradient() const = 0;
  // Both at once, which an approximation may compute in one pass.
  virtual double nlml_and_gradient(Eigen::VectorXd& gradient) const;

  // Predictions at the rows of Xs (mean-only is much cheaper).
  virtual Prediction predict(const Eigen::MatrixXd& Xs, bool with_variance = true) const = 0;
  // The mean at every cell centre of a grid. A model may keep state between
  // calls to reuse cells (the local exact GP does): one thread at a time per model.
  virtual Eigen::VectorXd predict_grid_mean(const GridGeometry& grid) const { return predict(grid.centers(), false).mean; }
  // The joint posterior covariance of f (latent) at the rows of Xs, m x m:
  // what posterior draws along a path need (online/path_posterior.hpp). The
  // exact GP's; an approximate inference throws std::invalid_argument.
  virtual Eigen::MatrixXd posterior_covariance(const Eigen::MatrixXd& Xs) const;

 protected:
  Regression(const Regression& other);  // clones the kernel
  Regression& operator=(const Regression& other);
  Regression(Regression&&) noexcept;
  Regression& operator=(Regression&&) noexcept;
  // Called by set_hyper after the values changed.
  virtual void on_hyper_changed() = 0;
  // Checks X (n x 2, n >= 1, finite) against y for fit(); `who` names the caller.
  static void check_data(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const char* who);
  std::string describe() const;  // "kernel 'se', log hyperparameters [...]" for error messages

  std::unique_ptr<Kernel> kernel_;
  double log_sn_;
};

}  // namespace safepath::gp

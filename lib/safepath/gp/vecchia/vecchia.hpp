#pragma once
// The Vecchia approximation of a GP (Vecchia 1988, JRSS-B 50(2); in the form
// of Katzfuss & Guinness 2021, Stat. Sci. 36(1), applied to the noisy
// responses): in a fixed ordering, observation i is conditioned only on its
// (at most) m nearest earlier observations N(i), so
//   p(y) ~ prod_i p(y_i | y_N(i)),   NLML = sum_i 1/2 (log d_i + r_i^2 / d_i + log 2 pi)
// with r_i, d_i the residual and variance of y_i given y_N(i) under
// Ky = K + sn^2 I. Each term needs one (m+1) x (m+1) Cholesky factor, so an
// evaluation is O(n m^3) and any kernel works (it needs kernel values only).
// With m = n - 1 it is the exact GP under any ordering. Predictions condition
// each query on its m nearest observations (local_gp.hpp).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "safepath/gp/exact/neighbours.hpp"
#include "safepath/gp/regression.hpp"
#include "safepath/gp/vecchia/ordering.hpp"
#include "safepath/core/settings.hpp"

namespace safepath::gp {

struct LatticeCoordinates;  // gp/exact/lattice.hpp (internal)

struct VecchiaOptions {
  int neighbours = 30;  // m; 10-30 is the usual range for 2-D data
  VecchiaOrdering ordering = VecchiaOrdering::MaxMin;
  std::uint64_t seed = 1;  // for VecchiaOrdering::Random
};

template <class V, class S>
core::if_settings<S, VecchiaOptions> describe(V& v, S& c) {
  v.setting("neighbours", c.neighbours, "conditioning set size m");
  v.setting("ordering", c.ordering, "ordering of the observations");
  v.setting("seed", c.seed, "the random ordering's seed");
}

class VecchiaGp final : public Regression {
 public:
  // Throws std::invalid_argument if options.neighbours < 1.
  VecchiaGp(std::unique_ptr<Kernel> kernel, double log_sn, VecchiaOptions options = {});
  VecchiaGp(const VecchiaGp& other);
  VecchiaGp& operator=(const VecchiaGp& other);
  VecchiaGp(VecchiaGp&&) noexcept;
  VecchiaGp& operator=(VecchiaGp&&) noexcept;
  ~VecchiaGp() override;
  std::unique_ptr<Regression> clone() const override { return std::make_unique<VecchiaGp>(*this); }
  std::unique_ptr<Regression> unfitted_clone() const override {
    return std::make_unique<VecchiaGp>(kernel_->clone(), log_sn_, options_);
  }
  std::string inference() const override;  // "vecchia(m=30, maxmin)"
  const VecchiaOptions& options() const { return options_; }

  // Orders the data, finds each observation's conditioning set and evaluates
  // the NLML (the gradient on demand). O(n log n) for the structure, O(n m^3)
  // for the likelihood. If a conditioning block is not positive definite,
  // jitter j * mean(diag Ky) is added to every diagonal for j = 1e-10 ...
  // 1e-4, as the exact GP does (jitter()); throws CholeskyError naming the
  // observation if even 1e-4 fails.
  void fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) override;
  // The same data, ordering and conditioning sets under another kernel and
  // noise (they depend on the points only), conditioned at once: kernels
  // compared on one survey share the O(n log n) structure. Equal, bit for
  // bit, to a model with that kernel fitted on the same data. Throws
  // std::logic_error if this model is not fitted, and as fit() otherwise.
  VecchiaGp with_kernel(std::unique_ptr<Kernel> kernel, double log_sn) const;
  void forget_data() override;
  bool fitted() const override { return fitted_; }
  Eigen::Index size() const override { return X_.rows(); }
  double jitter() const override { return jitter_; }

  // The gradient is cached once computed: one thread at a time per VecchiaGp
  // (copies are independent).
  double nlml() const override;
  Eigen::VectorXd nlml_gradient() const override;
  // One pass for both (the optimiser's call).
  double nlml_and_gradient(Eigen::VectorXd& gradient) const override;

  Prediction predict(const Eigen::MatrixXd& Xs, bool with_variance = true) const override;

  // The rows of the fitted X in conditioning order, and the conditioning sets
  // (positions in that order), for tests and diagnostics.
  const std::vector<Eigen::Index>& order() const { return order_; }
  const ConditioningSets& conditioning_sets() const;

 private:
  void on_hyper_changed() override;  // a fitted model re-evaluates NLML and gradient
  void require_fitted(const char* what) const;
  // The NLML, and with `gradient` non-null its gradient, over all terms, with
  // `jitter` on the diagonal; and the same escalating the jitter (sets jitter_).
  double evaluate(Eigen::VectorXd* gradient, double jitter) const;
  double evaluate_escalating(Eigen::VectorXd* gradient);

  VecchiaOptions options_;
  bool fitted_ = false;
  Eigen::MatrixXd X_;   // as given
  Eigen::VectorXd y_;
  Eigen::MatrixXd Xo_;  // in conditioning order
  Eigen::VectorXd yo_;
  std::vector<Eigen::Index> order_;
  std::shared_ptr<const ConditioningSets> sets_;       // immutable once built; shared by copies
  std::shared_ptr<const NearestNeighbours> neighbours_;  // over X_, for prediction
  // Xo_ on a lattice, for a stationary kernel: the likelihood looks k up by offset.
  std::shared_ptr<const LatticeCoordinates> lattice_;
  double nlml_ = 0.0;
  double jitter_ = 0.0;
  mutable bool have_gradient_ = false;
  mutable Eigen::VectorXd gradient_;
};

}  // namespace safepath::gp

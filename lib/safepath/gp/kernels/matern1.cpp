// Matern 1/2, the exponential kernel (GPML covMaterniso, d = 1): t = r / ell,
// k = sf^2 exp(-t). This file is the worked example of adding a kernel: one
// unit-variance kernel with its log-hyperparameter derivative, plus its
// SAFEPATH_GP_LEAF line in ../kernels.def (the registry wraps it in the
// generic `scaled` for sf, and expressions can use the unit leaf itself).
#include <cmath>

#include "safepath/gp/registry.hpp"

namespace safepath::gp::kernels {
namespace {

class UnitMatern1 final : public LeafKernel {
 public:
  UnitMatern1() : LeafKernel("matern1", {"log_ell"}, Eigen::VectorXd::Constant(1, std::log(10.0))) {
    on_hyper_changed();
  }
  std::unique_ptr<Kernel> clone() const override { return std::make_unique<UnitMatern1>(*this); }
  bool stationary() const override { return true; }

  double value(const Point& x, const Point& z) const override { return std::exp(-(x - z).norm() * inv_ell_); }
  double value_grad(const Point& x, const Point& z, double* grad) const override {
    const double t = (x - z).norm() * inv_ell_;
    const double k = std::exp(-t);
    grad[0] = t * k;  // dk/dt = -e^-t, dt/dlog ell = -t
    return k;
  }

  void column(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z, Eigen::Ref<Eigen::VectorXd> out) const override {
    const Eigen::ArrayXd r = ((X.col(0).array() - z[0]).square() + (X.col(1).array() - z[1]).square()).sqrt();
    out = (-(r * inv_ell_)).exp().matrix();
  }

  void column_grad(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z, Eigen::Ref<Eigen::VectorXd> values,
                   Eigen::Ref<Eigen::MatrixXd> grads) const override {
    const Eigen::ArrayXd r = ((X.col(0).array() - z[0]).square() + (X.col(1).array() - z[1]).square()).sqrt();
    const Eigen::ArrayXd t = r * inv_ell_, k = (-t).exp();
    values = k.matrix();
    grads.col(0) = (t * k).matrix();  // as value_grad
  }

 private:
  void on_hyper_changed() override { inv_ell_ = std::exp(-hyp()[0]); }
  double inv_ell_ = 0.0;
};

}  // namespace

std::unique_ptr<Kernel> make_unit_matern1() { return std::make_unique<UnitMatern1>(); }

}  // namespace safepath::gp::kernels

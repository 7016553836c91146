// Squared exponential (GPML covSEiso): k = sf^2 exp(-r^2 / (2 ell^2)).
#include <cmath>

#include "safepath/gp/registry.hpp"

namespace safepath::gp::kernels {
namespace {

class UnitSquaredExponential final : public LeafKernel {
 public:
  UnitSquaredExponential() : LeafKernel("se", {"log_ell"}, Eigen::VectorXd::Constant(1, std::log(10.0))) {
    on_hyper_changed();
  }
  std::unique_ptr<Kernel> clone() const override { return std::make_unique<UnitSquaredExponential>(*this); }
  bool stationary() const override { return true; }

  double value(const Point& x, const Point& z) const override {
    return std::exp(-0.5 * (x - z).squaredNorm() * inv_ell2_);
  }
  double value_grad(const Point& x, const Point& z, double* grad) const override {
    const double s = (x - z).squaredNorm() * inv_ell2_;
    const double k = std::exp(-0.5 * s);
    grad[0] = k * s;  // dk/dlog ell
    return k;
  }

  void column(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z, Eigen::Ref<Eigen::VectorXd> out) const override {
    const Eigen::ArrayXd r2 = (X.col(0).array() - z[0]).square() + (X.col(1).array() - z[1]).square();
    out = (-0.5 * inv_ell2_ * r2).exp().matrix();
  }

  void column_grad(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z, Eigen::Ref<Eigen::VectorXd> values,
                   Eigen::Ref<Eigen::MatrixXd> grads) const override {
    const Eigen::ArrayXd s = ((X.col(0).array() - z[0]).square() + (X.col(1).array() - z[1]).square()) * inv_ell2_;
    const Eigen::ArrayXd k = (-0.5 * s).exp();
    values = k.matrix();
    grads.col(0) = (k * s).matrix();  // as value_grad
  }

 private:
  void on_hyper_changed() override { inv_ell2_ = std::exp(-2.0 * hyp()[0]); }
  double inv_ell2_ = 0.0;
};

}  // namespace

std::unique_ptr<Kernel> make_unit_se() { return std::make_unique<UnitSquaredExponential>(); }

}  // namespace safepath::gp::kernels

// Matern 5/2 (GPML covMaterniso, d = 5): t = sqrt(5) r / ell,
// k = sf^2 (1 + t + t^2/3) exp(-t).
#include <cmath>

#include "safepath/gp/registry.hpp"

namespace safepath::gp::kernels {
namespace {

class UnitMatern5 final : public LeafKernel {
 public:
  UnitMatern5() : LeafKernel("matern5", {"log_ell"}, Eigen::VectorXd::Constant(1, std::log(10.0))) {
    on_hyper_changed();
  }
  std::unique_ptr<Kernel> clone() const override { return std::make_unique<UnitMatern5>(*this); }
  bool stationary() const override { return true; }

  double value(const Point& x, const Point& z) const override {
    const double t = (x - z).norm() * scale_;
    return (1.0 + t * (1.0 + t / 3.0)) * std::exp(-t);
  }
  double value_grad(const Point& x, const Point& z, double* grad) const override {
    const double t = (x - z).norm() * scale_;
    const double e = std::exp(-t);
    grad[0] = t * t * (1.0 + t) / 3.0 * e;  // dk/dt = -t (1 + t) e^-t / 3, dt/dlog ell = -t
    return (1.0 + t * (1.0 + t / 3.0)) * e;
  }

  void column(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z, Eigen::Ref<Eigen::VectorXd> out) const override {
    const Eigen::ArrayXd r = ((X.col(0).array() - z[0]).square() + (X.col(1).array() - z[1]).square()).sqrt();
    const Eigen::ArrayXd t = r * scale_;
    out = ((1.0 + t * (1.0 + t / 3.0)) * (-t).exp()).matrix();
  }

  void column_grad(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z, Eigen::Ref<Eigen::VectorXd> values,
                   Eigen::Ref<Eigen::MatrixXd> grads) const override {
    const Eigen::ArrayXd r = ((X.col(0).array() - z[0]).square() + (X.col(1).array() - z[1]).square()).sqrt();
    const Eigen::ArrayXd t = r * scale_, e = (-t).exp();
    values = ((1.0 + t * (1.0 + t / 3.0)) * e).matrix();
    grads.col(0) = (t * t * (1.0 + t) / 3.0 * e).matrix();  // as value_grad
  }

 private:
  void on_hyper_changed() override { scale_ = std::sqrt(5.0) * std::exp(-hyp()[0]); }
  double scale_ = 0.0;
};

}  // namespace

std::unique_ptr<Kernel> make_unit_matern5() { return std::make_unique<UnitMatern5>(); }

}  // namespace safepath::gp::kernels

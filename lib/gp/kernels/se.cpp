// Squared exponential (GPML covSEiso): k = sf^2 exp(-r^2 / (2 ell^2)).
#include <cmath>

#include "gp/composite.hpp"
#include "gp/registry.hpp"

namespace safepath::gp::kernels {
namespace {

class UnitSquaredExponential final : public LeafKernel {
 public:
  UnitSquaredExponential() : LeafKernel("se", {"log_ell"}, Eigen::VectorXd::Constant(1, std::log(10.0))) {
    on_hyper_changed();
  }
  std::unique_ptr<Kernel> clone() const override { return std::make_unique<UnitSquaredExponential>(*this); }

  double value(const Point& x, const Point& z) const override {
    return std::exp(-0.5 * (x - z).squaredNorm() * inv_ell2_);
  }
  double value_grad(const Point& x, const Point& z, double* grad) const override {
    const double s = (x - z).squaredNorm() * inv_ell2_;
    const double k = std::exp(-0.5 * s);
    grad[0] = k * s;  // dk/dlog ell
    return k;
  }

 private:
  void on_hyper_changed() override { inv_ell2_ = std::exp(-2.0 * hyp()[0]); }
  double inv_ell2_ = 0.0;
};

}  // namespace

std::unique_ptr<Kernel> make_se() { return scaled(std::make_unique<UnitSquaredExponential>()); }

}  // namespace safepath::gp::kernels

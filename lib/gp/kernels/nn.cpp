// Neural-network (arcsine) kernel, GPML covNNone. Not stationary: it uses the
// raw metre coordinates. With sx = 1 + x'x,
//   k = sf^2 asin( (1 + x'z) / sqrt((ell^2 + sx) (ell^2 + sz)) ).
#include <cmath>

#include "safepath/gp/registry.hpp"

namespace safepath::gp::kernels {
namespace {

class UnitNeuralNetwork final : public LeafKernel {
 public:
  UnitNeuralNetwork() : LeafKernel("nn", {"log_ell"}, Eigen::VectorXd::Constant(1, std::log(10.0))) {
    on_hyper_changed();
  }
  std::unique_ptr<Kernel> clone() const override { return std::make_unique<UnitNeuralNetwork>(*this); }

  double value(const Point& x, const Point& z) const override { return std::asin(ratio(x, z)); }
  double value_grad(const Point& x, const Point& z, double* grad) const override {
    const double ax = ell2_ + 1.0 + x.squaredNorm();
    const double az = ell2_ + 1.0 + z.squaredNorm();
    const double a = (1.0 + x.dot(z)) / std::sqrt(ax * az);
    // dA/dlog ell = -A ell^2 (1/ax + 1/az); dasin(A) = dA / sqrt(1 - A^2).
    const double da = -a * ell2_ * (1.0 / ax + 1.0 / az);
    grad[0] = da / std::sqrt(1.0 - a * a);
    return std::asin(a);
  }

 private:
  double ratio(const Point& x, const Point& z) const {
    return (1.0 + x.dot(z)) / std::sqrt((ell2_ + 1.0 + x.squaredNorm()) * (ell2_ + 1.0 + z.squaredNorm()));
  }
  void on_hyper_changed() override { ell2_ = std::exp(2.0 * hyp()[0]); }
  double ell2_ = 0.0;
};

}  // namespace

std::unique_ptr<Kernel> make_unit_nn() { return std::make_unique<UnitNeuralNetwork>(); }

}  // namespace safepath::gp::kernels

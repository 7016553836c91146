#pragma once
// A kernel the suite does not ship, added the way a researcher adds one: one
// kernel class and one registration, nothing else edited. The rational
// quadratic has a hyperparameter (log_alpha) that is neither a length scale
// nor a signal variance, which the generic tests must accept. Only the test
// executables that call register_extra_kernel() hold it: test_gp, whose
// parameterised suites over kernel_names() then cover it, and test_study,
// which runs a kernel study on it.
#include <cmath>
#include <memory>

#include "safepath/gp/composite.hpp"
#include "safepath/gp/registry.hpp"
#include "support/gp_test_support.hpp"

namespace safepath::gp::testing {

// k = (1 + r^2 / (2 a ell^2))^(-a), GPML covRQiso without its sf (Rasmussen &
// Williams 2006, eq. 4.19); hyperparameters [log ell, log a].
class UnitRationalQuadratic final : public LeafKernel {
 public:
  UnitRationalQuadratic() : LeafKernel(kTestOnlyKernel, {"log_ell", "log_alpha"}, initial()) {}
  std::unique_ptr<Kernel> clone() const override { return std::make_unique<UnitRationalQuadratic>(*this); }
  bool stationary() const override { return true; }

  double value(const Point& x, const Point& z) const override {
    double unused[2];
    return value_grad(x, z, unused);
  }
  double value_grad(const Point& x, const Point& z, double* grad) const override {
    const double ell = std::exp(hyp()[0]), a = std::exp(hyp()[1]);
    const double q = (x - z).squaredNorm() / (2.0 * a * ell * ell);
    const double k = std::pow(1.0 + q, -a);
    grad[0] = 2.0 * a * q / (1.0 + q) * k;                                // d/dlog ell
    grad[1] = k * a * (q / (1.0 + q) - std::log1p(q));                    // d/dlog a
    return k;
  }

 private:
  static Eigen::VectorXd initial() {
    Eigen::VectorXd h(2);
    h << std::log(10.0), std::log(2.0);
    return h;
  }
};

// Registers the kernel once per executable, as a unit-variance leaf: the
// name is then scale(leaf), and expressions can use the leaf itself.
inline bool register_extra_kernel() {
  static const bool registered =
      register_leaf(kTestOnlyKernel, "rational quadratic (test-only)",
                    [] { return std::make_unique<UnitRationalQuadratic>(); }, {"rational quadratic", 0});
  return registered;
}

}  // namespace safepath::gp::testing

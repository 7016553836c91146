// Neural-network (arcsine) kernel, GPML covNNone. Not stationary: it uses the
// raw metre coordinates. With x~ = (1, x) and sx = x~'x~ = 1 + x'x,
//   k = sf^2 asin(A),  A = x~'z~ / sqrt((ell^2 + sx) (ell^2 + sz)).
// Survey points are tens to hundreds of metres from the origin, so A is
// within 1e-3 or so of 1 for neighbours, where asin is ill-conditioned and
// 1 - A^2 formed from A loses most of its digits. Lagrange's identity gives it
// without cancellation:
//   (ell^2 + sx)(ell^2 + sz) - (x~'z~)^2 = ell^2 (ell^2 + sx + sz) + |x~ x z~|^2,
// all terms non-negative, so k and dk/dlog ell come from arcsine() (accurate
// to a few ulp of the exact inputs) instead of std::asin of a rounded A.
#include <cmath>

#include "safepath/gp/kernels/arcsine.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/gp/linalg/vector_clones.hpp"

namespace safepath::gp::kernels {
namespace {

// What a point contributes to every pair it is in.
struct Terms {
  double x1, x2;
  double s;      // 1 + x'x
  double inv_a;  // 1 / (ell^2 + s)
  double r;      // sqrt(inv_a)
};

Terms terms(double ell2, double x1, double x2) {
  const double s = 1.0 + x1 * x1 + x2 * x2, inv_a = 1.0 / (ell2 + s);
  return {x1, x2, s, inv_a, std::sqrt(inv_a)};
}

// The terms of a point set, one array per term, so that loops over its points
// vectorise; filled by terms() itself, so every path has the same bits.
struct TermArrays {
  TermArrays(double ell2, const Eigen::Ref<const Eigen::MatrixXd>& X)
      : x1(X.rows()), x2(X.rows()), s(X.rows()), inv_a(X.rows()), r(X.rows()) {
    for (Eigen::Index i = 0; i < X.rows(); ++i) {
      const Terms t = terms(ell2, X(i, 0), X(i, 1));
      x1[i] = t.x1, x2[i] = t.x2, s[i] = t.s, inv_a[i] = t.inv_a, r[i] = t.r;
    }
  }
  Eigen::Index size() const { return x1.size(); }
  Terms operator[](Eigen::Index i) const { return {x1[i], x2[i], s[i], inv_a[i], r[i]}; }
  Eigen::ArrayXd x1, x2, s, inv_a, r;
};

// k(x, z) from their terms (x's passed one by one for the loops below) and,
// with WithGradient, dk/dlog ell into *dlog_ell.
template <bool WithGradient>
double pair(double ell2, double x1, double x2, double sx, double inv_ax, double rx, const Terms& z, double* dlog_ell) {
  const double a = (1.0 + x1 * z.x1 + x2 * z.x2) * rx * z.r;
  const double cross = x1 * z.x2 - x2 * z.x1, d1 = x1 - z.x1, d2 = x2 - z.x2;
  const double c = std::sqrt((ell2 * (ell2 + sx + z.s) + (cross * cross + d1 * d1 + d2 * d2)) * inv_ax * z.inv_a);  // sqrt(1 - A^2)
  // dA/dlog ell = -A ell^2 (1/ax + 1/az); d asin(A) = dA / sqrt(1 - A^2).
  if constexpr (WithGradient) *dlog_ell = -a * ell2 * (inv_ax + z.inv_a) / c;
  return arcsine(a, c);
}

// k(point i, z) into values[i] for i in [begin, end), and dk/dlog ell into
// grads[i]: most of this kernel's time, in every GP that uses it. z by value
// and the outputs restrict, so the compiler knows the stores change no input.
SAFEPATH_VECTOR_CLONES
void pair_values(double ell2, const TermArrays& t, Eigen::Index begin, Eigen::Index end, Terms z, double* values) {
  const double *x1 = t.x1.data(), *x2 = t.x2.data(), *s = t.s.data(), *inv_a = t.inv_a.data(), *r = t.r.data();
  for (Eigen::Index i = begin; i < end; ++i) values[i] = pair<false>(ell2, x1[i], x2[i], s[i], inv_a[i], r[i], z, nullptr);
}
SAFEPATH_VECTOR_CLONES
void pair_values_grads(double ell2, const TermArrays& t, Eigen::Index begin, Eigen::Index end, Terms z,
                       double* __restrict values, double* __restrict grads) {
  const double *x1 = t.x1.data(), *x2 = t.x2.data(), *s = t.s.data(), *inv_a = t.inv_a.data(), *r = t.r.data();
  for (Eigen::Index i = begin; i < end; ++i)
    values[i] = pair<true>(ell2, x1[i], x2[i], s[i], inv_a[i], r[i], z, grads + i);
}

class UnitNeuralNetwork final : public LeafKernel {
 public:
  UnitNeuralNetwork() : LeafKernel("nn", {"log_ell"}, Eigen::VectorXd::Constant(1, std::log(10.0))) {
    on_hyper_changed();
  }
  std::unique_ptr<Kernel> clone() const override { return std::make_unique<UnitNeuralNetwork>(*this); }

  double value(const Point& x, const Point& z) const override {
    const Terms tx = terms(ell2_, x[0], x[1]);
    return pair<false>(ell2_, tx.x1, tx.x2, tx.s, tx.inv_a, tx.r, terms(ell2_, z[0], z[1]), nullptr);
  }
  double value_grad(const Point& x, const Point& z, double* grad) const override {
    const Terms tx = terms(ell2_, x[0], x[1]);
    return pair<true>(ell2_, tx.x1, tx.x2, tx.s, tx.inv_a, tx.r, terms(ell2_, z[0], z[1]), grad);
  }

  void column(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z, Eigen::Ref<Eigen::VectorXd> out) const override {
    pair_values(ell2_, TermArrays(ell2_, X), 0, X.rows(), terms(ell2_, z[0], z[1]), out.data());
  }
  void column_grad(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z, Eigen::Ref<Eigen::VectorXd> values,
                   Eigen::Ref<Eigen::MatrixXd> grads) const override {
    pair_values_grads(ell2_, TermArrays(ell2_, X), 0, X.rows(), terms(ell2_, z[0], z[1]), values.data(), grads.col(0).data());
  }

  // The per-point terms once per point, not once per pair.
  void lower_triangle(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::MatrixXd> C) const override {
    const TermArrays t(ell2_, X);
    for (Eigen::Index j = 0; j < t.size(); ++j) pair_values(ell2_, t, j, t.size(), t[j], C.col(j).data());
  }
  void lower_triangle_grad(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::MatrixXd> C,
                           PairGradients grads) const override {
    const TermArrays t(ell2_, X);
    const Eigen::Index q = t.size();
    Eigen::VectorXd column_grads(q);  // contiguous, so the pair loop vectorises; grads' column is strided
    for (Eigen::Index j = 0, pair = 0; j < q; pair += q - j, ++j) {
      pair_values_grads(ell2_, t, j, q, t[j], C.col(j).data(), column_grads.data());
      grads.col(0).segment(pair, q - j) = column_grads.tail(q - j);
    }
  }

 private:
  void on_hyper_changed() override { ell2_ = std::exp(2.0 * hyp()[0]); }
  double ell2_ = 0.0;
};

}  // namespace

std::unique_ptr<Kernel> make_unit_nn() { return std::make_unique<UnitNeuralNetwork>(); }

}  // namespace safepath::gp::kernels

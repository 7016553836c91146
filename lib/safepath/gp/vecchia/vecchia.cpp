#include "safepath/gp/vecchia/vecchia.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "safepath/core/math.hpp"
#include "safepath/gp/exact/lattice.hpp"
#include "safepath/gp/exact/local_gp.hpp"
#include "safepath/gp/exact/offset_table.hpp"
#include "safepath/gp/linalg/cholesky.hpp"
#include "safepath/gp/fit/hyper_fit.hpp"
#include "safepath/gp/parallel.hpp"
#include "safepath/gp/linalg/small_spd.hpp"

namespace safepath::gp {
namespace {

constexpr Eigen::Index kTermsPerBlock = 512;  // fixed, so sums do not depend on the thread count

}  // namespace

VecchiaGp::VecchiaGp(std::unique_ptr<Kernel> kernel, double log_sn, VecchiaOptions options)
    : Regression(std::move(kernel), log_sn), options_(options) {
  if (options_.neighbours < 1)
    throw std::invalid_argument("Vecchia GP: neighbours must be at least 1, found " + std::to_string(options_.neighbours));
}

VecchiaGp::VecchiaGp(const VecchiaGp& o)
    : Regression(o),
      options_(o.options_),
      fitted_(o.fitted_),
      X_(o.X_),
      y_(o.y_),
      Xo_(o.Xo_),
      yo_(o.yo_),
      order_(o.order_),
      sets_(o.sets_),
      neighbours_(o.neighbours_),
      lattice_(o.lattice_),
      nlml_(o.nlml_),
      jitter_(o.jitter_),
      have_gradient_(o.have_gradient_),
      gradient_(o.gradient_) {}

VecchiaGp& VecchiaGp::operator=(const VecchiaGp& o) {
  if (this != &o) *this = VecchiaGp(o);
  return *this;
}

VecchiaGp::VecchiaGp(VecchiaGp&&) noexcept = default;
VecchiaGp& VecchiaGp::operator=(VecchiaGp&&) noexcept = default;
VecchiaGp::~VecchiaGp() = default;

std::string VecchiaGp::inference() const {
  std::string s = "vecchia(m=" + std::to_string(options_.neighbours) + ", " + to_string(options_.ordering);
  if (options_.ordering == VecchiaOrdering::Random) s += ", seed " + std::to_string(options_.seed);
  return s + ")";
}

void VecchiaGp::fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
  check_data(X, y, "VecchiaGp::fit");
  fitted_ = false;
  have_gradient_ = false;
  X_ = X;
  y_ = y;
  order_ = options_.ordering == VecchiaOrdering::MaxMin ? maxmin_order(X_) : random_permutation(X_.rows(), options_.seed);
  Xo_ = select_rows(X_, order_);
  yo_ = select_rows(y_, order_);
  sets_ = std::make_shared<const ConditioningSets>(nearest_earlier(Xo_, options_.neighbours));
  lattice_.reset();
  if (kernel_->stationary())
    if (auto l = coarsest_lattice(Xo_)) lattice_ = std::make_shared<const LatticeCoordinates>(std::move(*l));
  neighbours_ = std::make_shared<const NearestNeighbours>(X_);
  nlml_ = evaluate_escalating(nullptr);
  fitted_ = true;
}

VecchiaGp VecchiaGp::with_kernel(std::unique_ptr<Kernel> kernel, double log_sn) const {
  require_fitted("with_kernel");
  VecchiaGp v(std::move(kernel), log_sn, options_);
  v.X_ = X_;
  v.y_ = y_;
  v.order_ = order_;
  v.Xo_ = Xo_;
  v.yo_ = yo_;
  v.sets_ = sets_;
  v.neighbours_ = neighbours_;
  // The lattice lookup serves stationary kernels only (as in fit()).
  if (v.kernel_->stationary()) {
    v.lattice_ = lattice_;
    if (!v.lattice_)
      if (auto l = coarsest_lattice(v.Xo_)) v.lattice_ = std::make_shared<const LatticeCoordinates>(std::move(*l));
  }
  v.nlml_ = v.evaluate_escalating(nullptr);
  v.fitted_ = true;
  return v;
}

void VecchiaGp::forget_data() {
  fitted_ = false;
  have_gradient_ = false;
  X_.resize(0, 2);
  y_.resize(0);
  Xo_.resize(0, 2);
  yo_.resize(0);
  order_.clear();
  sets_.reset();
  neighbours_.reset();
  lattice_.reset();
  nlml_ = 0.0;
  jitter_ = 0.0;
}

void VecchiaGp::on_hyper_changed() {
  if (!fitted_) return;
  fitted_ = false;  // stays so if a conditioning block fails
  have_gradient_ = false;
  Eigen::VectorXd g;
  nlml_ = evaluate_escalating(&g);
  gradient_ = std::move(g);
  have_gradient_ = true;
  fitted_ = true;
}

const ConditioningSets& VecchiaGp::conditioning_sets() const {
  require_fitted("conditioning_sets");
  return *sets_;
}

double VecchiaGp::evaluate_escalating(Eigen::VectorXd* gradient) {
  try {
    jitter_ = 0.0;
    return evaluate(gradient, 0.0);
  } catch (const CholeskyError&) {
    // Jitter relative to the mean of diag Ky, held fixed in the gradient.
    double mean_diag = 0.0;
    for (Eigen::Index i = 0; i < Xo_.rows(); ++i) mean_diag += kernel_->value(Xo_.row(i).transpose(), Xo_.row(i).transpose());
    mean_diag = mean_diag / static_cast<double>(Xo_.rows()) + std::exp(2.0 * log_sn_);
    const auto& factors = jitter_factors();
    for (std::size_t t = 0;; ++t) {
      try {
        jitter_ = factors[t] * mean_diag;
        return evaluate(gradient, jitter_);
      } catch (const CholeskyError&) {
        if (t + 1 == factors.size()) throw;
      }
    }
  }
}

void VecchiaGp::require_fitted(const char* what) const {
  if (!fitted_) throw std::logic_error(std::string("VecchiaGp::") + what + ": call fit() first");
}

double VecchiaGp::nlml() const {
  require_fitted("nlml");
  return nlml_;
}

Eigen::VectorXd VecchiaGp::nlml_gradient() const {
  require_fitted("nlml_gradient");
  if (!have_gradient_) {
    evaluate(&gradient_, jitter_);  // the jitter the NLML was computed with
    have_gradient_ = true;
  }
  return gradient_;
}

double VecchiaGp::nlml_and_gradient(Eigen::VectorXd& gradient) const {
  gradient = nlml_gradient();
  return nlml_;
}

namespace {

// The lower triangle of a block, C (leading dimension ldc), and with G (pair
// rows of H, column by column) the pair gradients, from the offset table;
// pairs beyond its radius from the kernel. Only copies of table entries, so
// the values are the same however they are gathered; `t` is a local copy of
// the table's geometry, which the stores into C and G cannot alias.
void fill_from_table(const OffsetTable::View t, const std::int32_t* lx, const std::int32_t* ly,
                     const Eigen::MatrixXd& Xl, Eigen::Index q, const Kernel& kernel, double* C, Eigen::Index ldc,
                     double* G, int H) {
  for (Eigen::Index j = 0; j < q; ++j) {
    const std::int32_t xj = lx[j], yj = ly[j];
    double* c = C + j * ldc;
    for (Eigen::Index r = j; r < q; ++r) {
      const int dx = lx[r] - xj, dy = ly[r] - yj;
      if (t.contains(dx, dy)) {
        const double* e = t.at(dx, dy);
        c[r] = e[0];
        if (G)
          for (int k = 0; k < H; ++k) G[k] = e[1 + k];
      } else if (G) {
        c[r] = kernel.value_grad(Xl.row(r).transpose(), Xl.row(j).transpose(), G);
      } else {
        c[r] = kernel.value(Xl.row(r).transpose(), Xl.row(j).transpose());
      }
      if (G) G += H;
    }
  }
}

constexpr int kTableRadius = 16;  // lattice steps (a table in L1 for a few hyperparameters); farther pairs, only early max-min points have them, use the kernel

}  // namespace

// Term i: the block C over (N(i), i), point i last, with L its Cholesky
// factor. Solving L v = y_loc gives the conditional residual over sd in the
// last entry, v_q = r / l_qq, and d = l_qq^2, so the term is
// log l_qq + v_q^2 / 2 + log(2 pi) / 2. Its derivative w.r.t. any covariance
// parameter is sum_jk W_jk dC_jk with
//   W = a w w' - e/2 (w z' + z w'),  a = (1/d - r^2/d^2) / 2,  e = r / d,
// where w = [-A^-1 b; 1] (A = C over N(i), b = C(N(i), i)), i.e. l_qq times
// the last column of L^-T, and z = [A^-1 y_N; 0].
double VecchiaGp::evaluate(Eigen::VectorXd* gradient, double jitter) const {
  using small_spd::kLanes;
  using PairRows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::Index n = Xo_.rows();
  const int H = kernel_->num_hyper();
  const double sn2 = std::exp(2.0 * log_sn_), diagonal = sn2 + jitter;
  const Eigen::Index blocks = (n + kTermsPerBlock - 1) / kTermsPerBlock;
  const bool with_gradient = gradient != nullptr;
  std::optional<OffsetTable> table;
  if (lattice_) table.emplace(*kernel_, lattice_->spacing, kTableRadius, with_gradient);
  Eigen::MatrixXd partial = Eigen::MatrixXd::Zero(H + 2, blocks);  // row 0 the NLML, then the gradient
  const Eigen::Index qmax = 1 + std::min<Eigen::Index>(options_.neighbours, n - 1);  // the largest block
  const Eigen::Index pairs_max = qmax * (qmax + 1) / 2;
  // One block's inputs, C, and dC/dtheta pair by pair (column by column of
  // the lower triangle), the H derivatives of a pair side by side, so that
  // the contraction is one product.
  struct BlockScratch {
    Eigen::MatrixXd Xl, C;
    PairRows G;
    Eigen::VectorXd yl;
    std::vector<std::int32_t> lx, ly;
  };
  parallel_blocks(static_cast<std::size_t>(blocks), [&](std::size_t b) {
    std::array<BlockScratch, kLanes> lanes;
    for (BlockScratch& s : lanes) {
      s.Xl.resize(qmax, 2);
      s.C.resize(qmax, qmax);
      s.G.resize(with_gradient ? pairs_max : 0, H);
      s.yl.resize(qmax);
      s.lx.resize(static_cast<std::size_t>(qmax));
      s.ly.resize(static_cast<std::size_t>(qmax));
    }
    Eigen::VectorXd v(qmax), w(qmax), z(qmax), coef(pairs_max);
    // The same for kLanes terms side by side (small_spd's lanes layout).
    Eigen::VectorXd L_lanes(small_spd::lane_triangle_size(qmax)), v_lanes(qmax * kLanes), w_lanes(qmax * kLanes),
        z_lanes(qmax * kLanes);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(H + 1);
    double f = 0.0;

    // C over (N(i), i) with the noise on its diagonal, and G; returns q.
    auto fill = [&](Eigen::Index i, BlockScratch& s) {
      const int c = sets_->count(i);
      const std::int32_t* nb = sets_->of(i);
      for (int a = 0; a <= c; ++a) {
        const Eigen::Index p = a < c ? nb[a] : i;
        s.Xl.row(a) = Xo_.row(p);
        s.yl[a] = yo_[p];
        if (table) {
          s.lx[static_cast<std::size_t>(a)] = lattice_->ix[static_cast<std::size_t>(p)];
          s.ly[static_cast<std::size_t>(a)] = lattice_->iy[static_cast<std::size_t>(p)];
        }
      }
      const Eigen::Index q = c + 1;
      if (table) {
        fill_from_table(table->view(), s.lx.data(), s.ly.data(), s.Xl, q, *kernel_, s.C.data(), qmax,
                        with_gradient ? s.G.data() : nullptr, H);
      } else if (with_gradient) {
        kernel_->lower_triangle_grad(s.Xl.topRows(q), s.C.topLeftCorner(q, q), s.G.topRows(q * (q + 1) / 2));
      } else {
        kernel_->lower_triangle(s.Xl.topRows(q), s.C.topLeftCorner(q, q));
      }
      s.C.diagonal().head(q).array() += diagonal;
      return q;
    };
    // The term's value from l_qq and v_q ...
    auto add_value = [&](double lqq, double vq) { f += std::log(lqq) + 0.5 * vq * vq + 0.5 * kLog2Pi; };
    // ... and its gradient from w, z (w not yet scaled by l_qq) and G.
    auto add_gradient = [&](Eigen::Index q, double lqq, double vq, const PairRows& G) {
      const double d = lqq * lqq, r = vq * lqq;
      const double a = 0.5 * (1.0 / d - r * r / (d * d)), e = r / d;
      w.head(q) *= lqq;
      // Off-diagonal pairs count twice in sum_jk W_jk dC_jk over the full block.
      double diag = 0.0;
      Eigen::Index p = 0;
      for (Eigen::Index j = 0; j < q; ++j) {
        const Eigen::Index len = q - j;
        coef.segment(p, len) = 2.0 * (a * w[j] * w.segment(j, len) - 0.5 * e * (z[j] * w.segment(j, len) + w[j] * z.segment(j, len)));
        coef[p] *= 0.5;
        diag += coef[p];
        p += len;
      }
      g.head(H).noalias() += G.topRows(p).transpose() * coef.head(p);
      g[H] += 2.0 * sn2 * diag;  // dC/dlog sn = 2 sn^2 I
    };
    // One term alone, in lanes[0]; it names a block that is not positive definite.
    auto single_term = [&](Eigen::Index i) {
      BlockScratch& s = lanes[0];
      const Eigen::Index q = fill(i, s), c = q - 1;
      if (!small_spd::cholesky(s.C.data(), q, qmax))
        throw CholeskyError("Vecchia GP with " + describe() + ": the conditioning block of observation " +
                            std::to_string(order_[static_cast<std::size_t>(i)]) + " (" + std::to_string(c) +
                            " neighbours) is not positive definite" +
                            (jitter > 0 ? " with jitter " + std::to_string(jitter) : std::string()));
      v.head(q) = s.yl.head(q);
      small_spd::forward_solve(s.C.data(), q, qmax, v.data());
      const double lqq = s.C(c, c), vq = v[c];
      add_value(lqq, vq);
      if (!with_gradient) return;
      w.head(q).setZero();
      w[c] = 1.0;
      small_spd::backward_solve(s.C.data(), q, qmax, w.data());
      z.head(q).setZero();
      if (c > 0) {
        z.head(c) = v.head(c);
        small_spd::backward_solve(s.C.data(), c, qmax, z.data());
      }
      add_gradient(q, lqq, vq, s.G);
    };
    // kLanes terms of equal block size side by side: the same arithmetic per
    // term as single_term, so the same bits. False (nothing added) if a block
    // is not positive definite.
    auto lane_terms = [&](Eigen::Index i, Eigen::Index q) {
      const Eigen::Index c = q - 1;
      for (int l = 0; l < kLanes; ++l) {
        BlockScratch& s = lanes[static_cast<std::size_t>(l)];
        [[maybe_unused]] const Eigen::Index filled = fill(i + l, s);
        assert(filled == q);
        for (Eigen::Index j = 0; j < q; ++j) {
          double* dst = L_lanes.data() + small_spd::lane_entry(j, j, q) * kLanes + l;
          for (Eigen::Index r = j; r < q; ++r, dst += kLanes) *dst = s.C(r, j);
          v_lanes[j * kLanes + l] = s.yl[j];
        }
      }
      if (!small_spd::cholesky_lanes(L_lanes.data(), q)) return false;
      small_spd::forward_solve_lanes(L_lanes.data(), q, v_lanes.data());
      const double* Lqq = L_lanes.data() + small_spd::lane_entry(c, c, q) * kLanes;
      for (int l = 0; l < kLanes; ++l) add_value(Lqq[l], v_lanes[c * kLanes + l]);
      if (!with_gradient) return true;
      w_lanes.head(q * kLanes).setZero();
      w_lanes.segment(c * kLanes, kLanes).setOnes();
      small_spd::backward_solve_lanes(L_lanes.data(), q, q, w_lanes.data());
      z_lanes.head(c * kLanes) = v_lanes.head(c * kLanes);
      z_lanes.segment(c * kLanes, kLanes).setZero();
      small_spd::backward_solve_lanes(L_lanes.data(), q, c, z_lanes.data());
      for (int l = 0; l < kLanes; ++l) {
        for (Eigen::Index j = 0; j < q; ++j) {
          w[j] = w_lanes[j * kLanes + l];
          z[j] = z_lanes[j * kLanes + l];
        }
        add_gradient(q, Lqq[l], v_lanes[c * kLanes + l], lanes[static_cast<std::size_t>(l)].G);
      }
      return true;
    };

    const Eigen::Index i0 = static_cast<Eigen::Index>(b) * kTermsPerBlock, i1 = std::min(n, i0 + kTermsPerBlock);
    Eigen::Index alone_until = i0;  // after a failed lane group, its terms one by one
    // Groups of kLanes stay inside the block, so they do not depend on the
    // thread count; a first term (no neighbours) is left alone, there being
    // only one.
    for (Eigen::Index i = i0; i < i1;) {
      const int c = sets_->count(i);
      bool equal = i >= alone_until && c > 0 && i + kLanes <= i1;
      for (int l = 1; equal && l < kLanes; ++l) equal = sets_->count(i + l) == c;
      if (equal) {
        if (lane_terms(i, c + 1)) {
          i += kLanes;
          continue;
        }
        alone_until = i + kLanes;
      }
      single_term(i);
      ++i;
    }
    partial(0, static_cast<Eigen::Index>(b)) = f;
    partial.col(static_cast<Eigen::Index>(b)).tail(H + 1) = g;
  });
  double total = 0.0;
  Eigen::VectorXd g = Eigen::VectorXd::Zero(H + 1);
  for (Eigen::Index b = 0; b < blocks; ++b) {
    total += partial(0, b);
    g += partial.col(b).tail(H + 1);
  }
  if (with_gradient) *gradient = g;
  return total;
}

Prediction VecchiaGp::predict(const Eigen::MatrixXd& Xs, bool with_variance) const {
  require_fitted("predict");
  if (Xs.cols() != 2) throw std::invalid_argument("VecchiaGp::predict: query points must be m x 2");
  return predict_from_neighbours(*kernel_, std::exp(2.0 * log_sn_), 0.0, *neighbours_, y_, Xs,
                                 static_cast<std::size_t>(options_.neighbours), with_variance);
}

}  // namespace safepath::gp

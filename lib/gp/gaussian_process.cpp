#include "safepath/gp/gaussian_process.hpp"

#include <algorithm>
#include <cmath>
#include <nanoflann.hpp>
#include <numeric>
#include <sstream>

#include "safepath/gp/parallel.hpp"

namespace safepath::gp {
namespace {

constexpr double kLog2Pi = 1.8378770664093454836;

std::string format_vector(const Eigen::VectorXd& v) {
  std::ostringstream s;
  s.precision(6);
  s << '[';
  for (Eigen::Index i = 0; i < v.size(); ++i) s << (i ? " " : "") << v[i];
  s << ']';
  return s.str();
}

}  // namespace

double nlml_from_factor(const CholeskyFactor& factor, const Eigen::VectorXd& y, const Eigen::VectorXd& alpha) {
  return 0.5 * y.dot(alpha) + 0.5 * factor.log_det() + 0.5 * static_cast<double>(y.size()) * kLog2Pi;
}

// k-d tree over the training inputs (nanoflann), for local prediction.
struct GaussianProcess::NeighbourIndex {
  struct Cloud {
    std::vector<Point> pts;
    std::size_t kdtree_get_point_count() const { return pts.size(); }
    double kdtree_get_pt(std::size_t i, std::size_t dim) const { return pts[i][static_cast<Eigen::Index>(dim)]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 2, std::size_t>;

  explicit NeighbourIndex(const Eigen::MatrixXd& X) : cloud{to_points(X, "training inputs")}, tree(2, cloud) {}
  // Indices of the k nearest training points. Ties in distance (binned data
  // sit on a lattice) are broken by position, and the result is sorted by
  // position, so the neighbours and their order do not depend on the order
  // the training points were given in.
  std::vector<std::size_t> nearest(const Point& q, std::size_t k) const {
    if (k == 0 || cloud.pts.empty()) return {};
    auto by_position = [this](std::size_t a, std::size_t b) {
      const Point &pa = cloud.pts[a], &pb = cloud.pts[b];
      return pa[0] != pb[0] ? pa[0] < pb[0] : pa[1] != pb[1] ? pa[1] < pb[1] : a < b;
    };
    // One more than needed: if the (k+1)-th is farther than the k-th, the k
    // nearest are one set whatever the order; only a tie across that edge
    // needs every point as near as the k-th (nanoflann's radius is squared).
    std::vector<std::size_t> idx(k + 1);
    std::vector<double> d2(k + 1);
    const double query[2] = {q[0], q[1]};
    idx.resize(tree.knnSearch(query, k + 1, idx.data(), d2.data()));
    const std::size_t found = std::min(k, idx.size());
    const double edge = d2[found - 1] * (1.0 + 1e-12) + 1e-300;
    if (idx.size() > k && d2[k] <= edge) {
      std::vector<std::pair<std::size_t, double>> within;
      tree.radiusSearch(query, edge, within, nanoflann::SearchParams(32, 0.0f, false));
      std::sort(within.begin(), within.end(), [&](const auto& a, const auto& b) {
        return a.second != b.second ? a.second < b.second : by_position(a.first, b.first);
      });
      idx.clear();
      for (std::size_t i = 0; i < within.size() && idx.size() < k; ++i) idx.push_back(within[i].first);
    } else {
      idx.resize(found);
    }
    std::sort(idx.begin(), idx.end(), by_position);
    return idx;
  }

  Cloud cloud;
  Tree tree;
};

GaussianProcess::GaussianProcess(std::unique_ptr<Kernel> kernel, double log_sn)
    : kernel_(std::move(kernel)), log_sn_(log_sn) {
  if (!kernel_) throw std::invalid_argument("GaussianProcess: no kernel");
  if (!std::isfinite(log_sn)) throw std::invalid_argument("GaussianProcess: log sn must be finite");
}

GaussianProcess::GaussianProcess(const GaussianProcess& o)
    : kernel_(o.kernel_->clone()),
      log_sn_(o.log_sn_),
      local_k_(o.local_k_),
      fitted_(o.fitted_),
      last_fit_extended_(o.last_fit_extended_),
      X_(o.X_),
      y_(o.y_),
      factor_(o.factor_),
      alpha_(o.alpha_),
      nlml_(o.nlml_),
      jitter_(o.jitter_),
      neighbours_(o.neighbours_) {}

GaussianProcess& GaussianProcess::operator=(const GaussianProcess& o) {
  if (this != &o) *this = GaussianProcess(o);
  return *this;
}

GaussianProcess::GaussianProcess(GaussianProcess&&) noexcept = default;
GaussianProcess& GaussianProcess::operator=(GaussianProcess&&) noexcept = default;
GaussianProcess::~GaussianProcess() = default;

Eigen::VectorXd GaussianProcess::hyper() const {
  Eigen::VectorXd h(num_hyper());
  h << kernel_->hyper(), log_sn_;
  return h;
}

std::vector<std::string> GaussianProcess::hyper_names() const {
  auto names = kernel_->hyper_names();
  names.push_back("log_sn");
  return names;
}

void GaussianProcess::set_hyper(const Eigen::VectorXd& log_hyper) {
  if (log_hyper.size() != num_hyper())
    throw std::invalid_argument("GP with kernel '" + kernel_->name() + "': expected " + std::to_string(num_hyper()) +
                                " log hyperparameters (kernel's, then log sn), got " +
                                std::to_string(log_hyper.size()));
  if (!std::isfinite(log_hyper[log_hyper.size() - 1]))
    throw std::invalid_argument("GP with kernel '" + kernel_->name() + "': log sn must be finite");
  kernel_->set_hyper(log_hyper.head(kernel_->num_hyper()));
  log_sn_ = log_hyper[log_hyper.size() - 1];
  if (fitted_) factorize();
}

void GaussianProcess::set_local_neighbours(int k) {
  if (k < 0) throw std::invalid_argument("GaussianProcess: local neighbour count must be >= 0");
  local_k_ = k;
  if (k > 0 && fitted_ && !neighbours_) neighbours_ = std::make_shared<NeighbourIndex>(X_);
}

void GaussianProcess::fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
  if (X.cols() != 2) throw std::invalid_argument("GaussianProcess::fit: X must be n x 2 (x, y metres)");
  if (X.rows() != y.size())
    throw std::invalid_argument("GaussianProcess::fit: X has " + std::to_string(X.rows()) + " rows but y has " +
                                std::to_string(y.size()) + " values");
  if (X.rows() == 0) throw std::invalid_argument("GaussianProcess::fit: no observations");
  if (!X.allFinite() || !y.allFinite()) throw std::invalid_argument("GaussianProcess::fit: non-finite data");
  last_fit_extended_ = fitted_ && X.rows() >= X_.rows() && X.topRows(X_.rows()) == X_ && condition_on_more(X, y);
  if (last_fit_extended_) return;
  fitted_ = false;
  X_ = X;
  y_ = y;
  neighbours_.reset();
  factorize();
  if (local_k_ > 0) neighbours_ = std::make_shared<NeighbourIndex>(X_);
}

bool GaussianProcess::condition_on_more(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
  const Eigen::Index n0 = X_.rows(), k = X.rows() - n0;
  if (k > 0) {
    const Eigen::MatrixXd added = X.bottomRows(k);
    Eigen::MatrixXd C = kernel_->K(added);
    C.diagonal().array() += std::exp(2.0 * log_sn_) + jitter_;  // the jitter the factor already carries
    if (!factor_.extend(kernel_->K(X_, added), std::move(C))) return false;  // caller refactorises
  }
  X_ = X;
  y_ = y;
  solve_for_targets();
  if (k > 0) neighbours_.reset();
  if (local_k_ > 0 && !neighbours_) neighbours_ = std::make_shared<NeighbourIndex>(X_);
  return true;
}

void GaussianProcess::forget_data() {
  fitted_ = false;
  X_.resize(0, 2);
  y_.resize(0);
  factor_.clear();  // its storage serves the next fit
  alpha_.resize(0);
  neighbours_.reset();
  nlml_ = 0.0;
  jitter_ = 0.0;
}

void GaussianProcess::factorize() {
  fitted_ = false;
  // K_y straight into the factor's storage: no n x n allocation per fit.
  auto Ky = factor_.prepare(X_.rows());
  kernel_->K_into(X_, Ky);
  Ky.diagonal().array() += std::exp(2.0 * log_sn_);
  jitter_ = factor_.factorize("GP with kernel '" + kernel_->name() + "', n = " + std::to_string(X_.rows()) +
                              ", log hyperparameters " + format_vector(hyper()));
  solve_for_targets();
  fitted_ = true;
}

void GaussianProcess::solve_for_targets() {
  alpha_ = factor_.solve(y_);
  nlml_ = nlml_from_factor(factor_, y_, alpha_);
}

void GaussianProcess::require_fitted(const char* what) const {
  if (!fitted_) throw std::logic_error(std::string("GaussianProcess::") + what + ": call fit() first");
}

double GaussianProcess::nlml() const {
  require_fitted("nlml");
  return nlml_;
}

Eigen::VectorXd GaussianProcess::nlml_gradient() const {
  require_fitted("nlml_gradient");
  const Eigen::Index n = X_.rows();
  // W = Ky^-1 - a a' (lower triangle); dnlml/dtheta = 1/2 sum_ij W_ij dK_ij/dtheta.
  Eigen::MatrixXd& W = gradient_work_;  // reused across calls (a fit evaluates dozens at one n)
  inverse_from_factor_lower(factor_, W);
  for (Eigen::Index j = 0; j < n; ++j) W.col(j).tail(n - j).noalias() -= alpha_.tail(n - j) * alpha_[j];
  Eigen::VectorXd g(num_hyper());
  g.head(kernel_->num_hyper()) = 0.5 * kernel_->grad_contract(X_, W);
  // dKy/dlog sn = 2 sn^2 I (the jitter, if any, is held fixed).
  g[g.size() - 1] = std::exp(2.0 * log_sn_) * W.diagonal().sum();
  return g;
}

Prediction GaussianProcess::predict(const Eigen::MatrixXd& Xs, bool with_variance) const {
  require_fitted("predict");
  if (Xs.cols() != 2) throw std::invalid_argument("GaussianProcess::predict: query points must be m x 2");
  return local_k_ > 0 ? predict_local(Xs, with_variance) : predict_exact(Xs, with_variance);
}

Eigen::VectorXd GaussianProcess::predict_grid_mean(const GridGeometry& grid) const {
  require_fitted("predict_grid_mean");
  if (local_k_ == 0 && kernel_->stationary() && on_lattice(X_, grid)) return lattice_mean(*kernel_, X_, alpha_, grid);
  return predict(grid.centers(), false).mean;
}

namespace {

// Room for m predictions; the variances only when asked for.
Prediction sized_prediction(Eigen::Index m, bool with_variance) {
  Prediction out;
  out.mean.resize(m);
  if (with_variance) {
    out.var_latent.resize(m);
    out.var_noisy.resize(m);
  }
  return out;
}

}  // namespace

Prediction GaussianProcess::predict_exact(const Eigen::MatrixXd& Xs, bool with_variance) const {
  const auto query = to_points(Xs, "query points");
  const Eigen::Index n = X_.rows();
  const Eigen::Index m = Xs.rows();
  const double sn2 = std::exp(2.0 * log_sn_);
  Prediction out = sized_prediction(m, with_variance);
  // Blocks of queries: the cross-covariance of one block is n x 256, never n x m.
  const Eigen::Index width = 256;
  const Eigen::Index blocks = (m + width - 1) / width;
  const auto L = factor_.matrixL();
  parallel_blocks(static_cast<std::size_t>(blocks), [&](std::size_t b) {
    const Eigen::Index q0 = static_cast<Eigen::Index>(b) * width;
    const Eigen::Index w = std::min(width, m - q0);
    Eigen::MatrixXd Ks(n, w);  // k(X, x*) columns
    for (Eigen::Index c = 0; c < w; ++c) kernel_->column(X_, query[static_cast<std::size_t>(q0 + c)], Ks.col(c));
    out.mean.segment(q0, w).noalias() = Ks.transpose() * alpha_;
    if (!with_variance) return;
    L.solveInPlace(Ks);  // V = L^-1 k*
    for (Eigen::Index c = 0; c < w; ++c) {
      const Point& q = query[static_cast<std::size_t>(q0 + c)];
      const double fs2 = std::max(0.0, kernel_->value(q, q) - Ks.col(c).squaredNorm());
      out.var_latent[q0 + c] = fs2;
      out.var_noisy[q0 + c] = fs2 + sn2;
    }
  });
  return out;
}

Prediction GaussianProcess::predict_local(const Eigen::MatrixXd& Xs, bool with_variance) const {
  const auto query = to_points(Xs, "query points");
  const Eigen::Index m = Xs.rows();
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(local_k_), static_cast<std::size_t>(X_.rows()));
  const double sn2 = std::exp(2.0 * log_sn_);
  const auto& train = neighbours_->cloud.pts;
  Prediction out = sized_prediction(m, with_variance);
  const Eigen::Index width = 1024;
  const Eigen::Index blocks = (m + width - 1) / width;
  parallel_blocks(static_cast<std::size_t>(blocks), [&](std::size_t b) {
    const Eigen::Index q0 = static_cast<Eigen::Index>(b) * width;
    const Eigen::Index q1 = std::min(m, q0 + width);
    const auto kk = static_cast<Eigen::Index>(k);
    Eigen::MatrixXd Ky(kk, kk);
    Eigen::VectorXd ks(kk), yl(kk);
    for (Eigen::Index qi = q0; qi < q1; ++qi) {
      const Point& q = query[static_cast<std::size_t>(qi)];
      const auto idx = neighbours_->nearest(q, k);
      // An exact GP on the neighbours with the same hyperparameters.
      for (Eigen::Index a = 0; a < kk; ++a) {
        const Point& pa = train[idx[static_cast<std::size_t>(a)]];
        yl[a] = y_[static_cast<Eigen::Index>(idx[static_cast<std::size_t>(a)])];
        ks[a] = kernel_->value(pa, q);
        for (Eigen::Index c = 0; c <= a; ++c) {
          const double v = kernel_->value(pa, train[idx[static_cast<std::size_t>(c)]]);
          Ky(a, c) = v;
          Ky(c, a) = v;
        }
        Ky(a, a) += sn2 + jitter_;
      }
      const auto chol = robust_cholesky(Ky, "local GP with kernel '" + kernel_->name() + "'");
      out.mean[qi] = ks.dot(chol.factor.solve(yl));
      if (with_variance) {
        const Eigen::VectorXd v = chol.factor.matrixL().solve(ks);
        const double fs2 = std::max(0.0, kernel_->value(q, q) - v.squaredNorm());
        out.var_latent[qi] = fs2;
        out.var_noisy[qi] = fs2 + sn2;
      }
    }
  });
  return out;
}

}  // namespace safepath::gp

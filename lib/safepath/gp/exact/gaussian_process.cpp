#include "safepath/gp/exact/gaussian_process.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "safepath/core/math.hpp"
#include "safepath/gp/exact/local_gp.hpp"
#include "safepath/gp/exact/offset_covariance.hpp"
#include "safepath/gp/linalg/lapack.hpp"
#include "safepath/gp/parallel.hpp"

namespace safepath::gp {

double nlml_from_factor(const CholeskyFactor& factor, const Eigen::VectorXd& y, const Eigen::VectorXd& alpha) {
  return 0.5 * y.dot(alpha) + 0.5 * factor.log_det() + 0.5 * static_cast<double>(y.size()) * kLog2Pi;
}

// What the last local grid mean was computed from, and the means themselves.
struct GaussianProcess::LocalGridMemo {
  GridGeometry grid;
  Eigen::VectorXd hyper;
  double jitter = 0.0;
  Eigen::MatrixXd X;  // the observations then
  Eigen::VectorXd y;
  LocalMeans cells;
};

GaussianProcess::GaussianProcess(std::unique_ptr<Kernel> kernel, double log_sn)
    : Regression(std::move(kernel), log_sn) {}

GaussianProcess::GaussianProcess(const GaussianProcess& o)
    : Regression(o),
      local_k_(o.local_k_),
      fitted_(o.fitted_),
      last_fit_extended_(o.last_fit_extended_),
      X_(o.X_),
      y_(o.y_),
      factor_(o.factor_),
      alpha_(o.alpha_),
      nlml_(o.nlml_),
      jitter_(o.jitter_),
      neighbours_(o.neighbours_),
      offsets_(o.offsets_) {}

GaussianProcess& GaussianProcess::operator=(const GaussianProcess& o) {
  if (this != &o) *this = GaussianProcess(o);
  return *this;
}

GaussianProcess::GaussianProcess(GaussianProcess&&) noexcept = default;
GaussianProcess& GaussianProcess::operator=(GaussianProcess&&) noexcept = default;
GaussianProcess::~GaussianProcess() = default;

std::unique_ptr<Regression> GaussianProcess::unfitted_clone() const {
  auto copy = std::make_unique<GaussianProcess>(kernel_->clone(), log_sn_);
  copy->set_local_neighbours(local_k_);
  return copy;
}

void GaussianProcess::on_hyper_changed() {
  if (fitted_) factorize();
}

void GaussianProcess::set_local_neighbours(int k) {
  if (k < 0) throw std::invalid_argument("GaussianProcess: local neighbour count must be >= 0");
  local_k_ = k;
  if (k > 0 && fitted_ && !neighbours_) neighbours_ = std::make_shared<NearestNeighbours>(X_);
}

void GaussianProcess::fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
  check_data(X, y, "GaussianProcess::fit");
  last_fit_extended_ = fitted_ && X.rows() >= X_.rows() && X.topRows(X_.rows()) == X_ && condition_on_more(X, y);
  if (last_fit_extended_) return;
  fitted_ = false;
  X_ = X;
  y_ = y;
  neighbours_.reset();
  offsets_ = offsets_for(X_);
  factorize();
  if (local_k_ > 0) neighbours_ = std::make_shared<NearestNeighbours>(X_);
}

bool GaussianProcess::condition_on_more(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
  const Eigen::Index n0 = X_.rows(), k = X.rows() - n0;
  // Everything that can throw comes before the first change of state.
  auto offsets = k > 0 ? offsets_for(X) : offsets_;
  if (k > 0) {
    const Eigen::MatrixXd added = X.bottomRows(k);
    Eigen::MatrixXd C = kernel_->K(added);
    C.diagonal().array() += std::exp(2.0 * log_sn_) + jitter_;  // the jitter the factor already carries
    if (!factor_.extend(kernel_->K(X_, added), std::move(C))) return false;  // caller refactorises
  }
  X_ = X;
  y_ = y;
  solve_for_targets();
  offsets_ = std::move(offsets);
  if (k > 0) neighbours_.reset();
  if (local_k_ > 0 && !neighbours_) neighbours_ = std::make_shared<NearestNeighbours>(X_);
  return true;
}

void GaussianProcess::forget_data() {
  fitted_ = false;
  X_.resize(0, 2);
  y_.resize(0);
  factor_.clear();  // its storage serves the next fit
  alpha_.resize(0);
  neighbours_.reset();
  offsets_.reset();
  nlml_ = 0.0;
  jitter_ = 0.0;
}

void GaussianProcess::factorize() {
  fitted_ = false;
  // K_y straight into the factor's storage: no n x n allocation per fit.
  auto Ky = factor_.prepare(X_.rows());
  if (offsets_)
    offsets_->K_into(*kernel_, Ky);
  else
    kernel_->K_into(X_, Ky);
  Ky.diagonal().array() += std::exp(2.0 * log_sn_);
  jitter_ = factor_.factorize("GP with " + describe() + ", n = " + std::to_string(X_.rows()));
  solve_for_targets();
  fitted_ = true;
}

std::shared_ptr<const OffsetCovariance> GaussianProcess::offsets_for(const Eigen::MatrixXd& X) const {
  auto table = OffsetCovariance::of(*kernel_, X);
  return table ? std::make_shared<const OffsetCovariance>(std::move(*table)) : nullptr;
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
  g.head(kernel_->num_hyper()) =
      0.5 * (offsets_ ? offsets_->grad_contract(*kernel_, W) : kernel_->grad_contract(X_, W));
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
  if (local_k_ > 0) return local_grid_mean(grid);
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

Eigen::MatrixXd GaussianProcess::posterior_covariance(const Eigen::MatrixXd& Xs) const {
  require_fitted("posterior_covariance");
  const auto query = to_points(Xs, "query points");
  const Eigen::Index n = X_.rows(), m = Xs.rows();
  Eigen::MatrixXd V(n, m);  // L^-1 k(X, x*)
  for (Eigen::Index c = 0; c < m; ++c) kernel_->column(X_, query[static_cast<std::size_t>(c)], V.col(c));
  Eigen::MatrixXd cov(m, m);
  for (Eigen::Index j = 0; j < m; ++j)
    for (Eigen::Index i = j; i < m; ++i)
      cov(i, j) = kernel_->value(query[static_cast<std::size_t>(i)], query[static_cast<std::size_t>(j)]);
  // k(x*, x*) - V'V on the BLAS (dtrsm, dsyrk): the online survey asks this of
  // every plan, and Eigen's own products (SSE2 in a portable build) were a
  // quarter of that study's time (issue 44).
  if (n > 0) {
    lapack::solve_lower_in_place(factor_.matrix(), V);
    lapack::subtract_gram_lower(V, cov);
  }
  cov.triangularView<Eigen::StrictlyUpper>() = cov.transpose();
  return cov;
}

Eigen::VectorXd GaussianProcess::local_grid_mean(const GridGeometry& grid) const {
  const auto cells = to_points(grid.centers(), "grid cell centres");
  const auto k = static_cast<std::size_t>(local_k_);
  const Eigen::Index n = X_.rows();
  LocalGridMemo* memo = local_memo_.get();
  const Eigen::Index n0 = memo ? memo->X.rows() : 0;
  const bool only_added = memo && memo->grid == grid && memo->hyper == hyper() && memo->jitter == jitter_ &&
                          memo->cells.k == std::min(k, static_cast<std::size_t>(n)) && n >= n0 &&
                          X_.topRows(n0) == memo->X;
  std::vector<char> stale;  // empty: every cell
  // Many new rows at once (not a survey turn): the check below would cost
  // cells x rows, more than the full pass.
  const Eigen::Index kMaxAdded = 1024;
  if (only_added && n - n0 <= kMaxAdded) {
    // A cell keeps its mean if no neighbour's target changed and every new
    // observation lies beyond its farthest neighbour. The margin keeps the
    // test on the safe side of nanoflann's own rounding of distances: a cell
    // recomputed without need gets the same bits again.
    std::vector<char> changed(static_cast<std::size_t>(n0));
    for (Eigen::Index j = 0; j < n0; ++j)  // bit patterns: -0 and +0 are other targets too
      changed[static_cast<std::size_t>(j)] = std::memcmp(&y_[j], &memo->y[j], sizeof(double)) != 0;
    const auto added = to_points(X_.bottomRows(n - n0), "observations");
    stale.assign(cells.size(), 0);
    const auto is_stale = [&](std::size_t c) {
      const std::uint32_t* rows = memo->cells.rows.data() + c * memo->cells.k;
      for (std::size_t a = 0; a < memo->cells.k; ++a)
        if (changed[rows[a]]) return true;
      const double reach2 = memo->cells.reach2[c] * (1.0 + 1e-9) + 1e-300;
      for (const Point& p : added)
        if ((p - cells[c]).squaredNorm() <= reach2) return true;
      return false;
    };
    const std::size_t block = 1024;
    parallel_blocks((cells.size() + block - 1) / block, [&](std::size_t b) {
      for (std::size_t c = b * block; c < std::min(cells.size(), (b + 1) * block); ++c) stale[c] = is_stale(c);
    });
  } else {
    local_memo_ = std::make_unique<LocalGridMemo>();
    memo = local_memo_.get();
  }
  try {
    update_local_means(*kernel_, std::exp(2.0 * log_sn_), jitter_, *neighbours_, y_, cells, k, stale, memo->cells);
    memo->grid = grid;
    memo->hyper = hyper();
    memo->jitter = jitter_;
    memo->X = X_;
    memo->y = y_;
    return memo->cells.mean;
  } catch (...) {
    local_memo_.reset();  // half updated
    throw;
  }
}

Prediction GaussianProcess::predict_local(const Eigen::MatrixXd& Xs, bool with_variance) const {
  return predict_from_neighbours(*kernel_, std::exp(2.0 * log_sn_), jitter_, *neighbours_, y_, Xs,
                                 static_cast<std::size_t>(local_k_), with_variance);
}

}  // namespace safepath::gp

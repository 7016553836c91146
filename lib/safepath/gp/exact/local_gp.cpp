#include "safepath/gp/exact/local_gp.hpp"

#include <cmath>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "safepath/gp/linalg/cholesky.hpp"
#include "safepath/gp/parallel.hpp"

namespace safepath::gp {

namespace {

// One query's exact GP on its neighbours (rows `idx`, sorted by position):
// K_y of the neighbours with the GP's noise and jitter, k(neighbours, q) and
// their targets, factorised. Scratch for one thread, reused query after query.
// K_y and a = K_y^-1 y depend on the neighbours alone, not on the query, and
// grid cells next to each other mostly share their neighbours (a 5 or 10 m bin
// holds 25 to 100 cells of 1 m), so a query whose neighbours are the previous
// query's keeps the factor and a and forms only k(neighbours, q): the same
// arithmetic on the same inputs as rebuilding, so the same bits, with no
// Cholesky. Only within one call, where the kernel, noise and data are fixed.
struct LocalSystem {
  explicit LocalSystem(std::size_t k)
      : ks(static_cast<Eigen::Index>(k)), yl(static_cast<Eigen::Index>(k)), Xl(static_cast<Eigen::Index>(k), 2) {}

  // The block by the kernel's block form (lower_triangle, column): a kernel
  // with per-point work (nn) does it once per point, not once per pair. It is
  // written straight into the factor's storage, which every query of a block
  // reuses (the same arithmetic as robust_cholesky, without its copies).
  void build(const Kernel& kernel, double sn2, double jitter, const std::vector<Point>& train,
             const Eigen::VectorXd& y, const Point& q, const std::vector<std::size_t>& idx) {
    if (!factored || idx != rows) {
      const auto kk = static_cast<Eigen::Index>(idx.size());
      if (ks.size() != kk) ks.resize(kk), yl.resize(kk), Xl.resize(kk, 2);
      for (Eigen::Index a = 0; a < kk; ++a) {
        const auto i = idx[static_cast<std::size_t>(a)];
        Xl.row(a) = train[i].transpose();
        yl[a] = y[static_cast<Eigen::Index>(i)];
      }
      auto Ky = chol.factor.prepare(kk);
      kernel.lower_triangle(Xl, Ky);
      for (Eigen::Index a = 0; a < kk; ++a) {
        for (Eigen::Index c = 0; c < a; ++c) Ky(c, a) = Ky(a, c);
        Ky(a, a) += sn2 + jitter;
      }
      if (what.empty()) what = "local GP with kernel '" + kernel.name() + "'";
      factored = false;  // until factorize() returns: it may throw
      chol.jitter = chol.factor.factorize(what);
      weights = chol.factor.solve(yl);
      rows = idx;
      factored = true;
    }
    kernel.column(Xl, q, ks);
  }
  double mean() const { return ks.dot(weights); }
  // The latent posterior variance at the query the last build() was for.
  double latent_variance(const Kernel& kernel, const Point& q) const {
    const Eigen::VectorXd v = chol.factor.matrixL().solve(ks);
    return std::max(0.0, kernel.value(q, q) - v.squaredNorm());
  }
  // Squared distance from q to the farthest of its neighbours `idx`.
  static double reach2(const std::vector<Point>& train, const Point& q, const std::vector<std::size_t>& idx) {
    double r2 = 0.0;
    for (const std::size_t r : idx) r2 = std::max(r2, (train[r] - q).squaredNorm());
    return r2;
  }

  Eigen::VectorXd ks, yl;
  Eigen::MatrixXd Xl;  // the neighbours' points, one per row
  CholeskyResult chol;
  Eigen::VectorXd weights;          // K_y^-1 yl
  std::vector<std::size_t> rows;    // the neighbours chol and weights are of
  bool factored = false;
  std::string what;  // names the model in a factorisation error
};

// body(q, local) for q in [0, m), in parallel blocks of 1024 queries, each
// block with its own scratch.
template <class Body>
void for_each_query(Eigen::Index m, std::size_t k, const Body& body) {
  const Eigen::Index width = 1024;
  parallel_blocks(static_cast<std::size_t>((m + width - 1) / width), [&](std::size_t b) {
    const Eigen::Index q0 = static_cast<Eigen::Index>(b) * width, q1 = std::min(m, q0 + width);
    LocalSystem local(k);
    for (Eigen::Index q = q0; q < q1; ++q) body(q, local);
  });
}

}  // namespace

void update_local_means(const Kernel& kernel, double sn2, double jitter, const NearestNeighbours& index,
                        const Eigen::VectorXd& y, const std::vector<Point>& queries, std::size_t k,
                        const std::vector<char>& stale, LocalMeans& out) {
  const auto& train = index.points();
  k = std::min(k, train.size());
  const auto m = static_cast<Eigen::Index>(queries.size());
  if (stale.empty()) {
    out.mean.resize(m);
    out.rows.assign(queries.size() * k, 0);
    out.reach2.assign(queries.size(), 0.0);
    out.k = k;
  } else if (stale.size() != queries.size() || out.mean.size() != m || out.k != k) {
    throw std::invalid_argument("update_local_means: the kept means are not of these queries");
  }
  for_each_query(m, k, [&](Eigen::Index qi, LocalSystem& local) {
    const auto i = static_cast<std::size_t>(qi);
    if (!stale.empty() && !stale[i]) return;
    const Point& q = queries[i];
    const auto idx = index.nearest(q, k);
    local.build(kernel, sn2, jitter, train, y, q, idx);
    out.mean[qi] = local.mean();
    for (std::size_t a = 0; a < idx.size(); ++a) out.rows[i * k + a] = static_cast<std::uint32_t>(idx[a]);
    out.reach2[i] = LocalSystem::reach2(train, q, idx);
  });
}

Prediction predict_from_neighbours(const Kernel& kernel, double sn2, double jitter, const NearestNeighbours& index,
                                        const Eigen::VectorXd& y, const Eigen::MatrixXd& Xs, std::size_t k,
                                        bool with_variance) {
  const auto query = to_points(Xs, "query points");
  const auto& train = index.points();
  k = std::min(k, train.size());
  const Eigen::Index m = Xs.rows();
  Prediction out;
  out.mean.resize(m);
  if (with_variance) {
    out.var_latent.resize(m);
    out.var_noisy.resize(m);
  }
  for_each_query(m, k, [&](Eigen::Index qi, LocalSystem& local) {
    const Point& q = query[static_cast<std::size_t>(qi)];
    local.build(kernel, sn2, jitter, train, y, q, index.nearest(q, k));
    out.mean[qi] = local.mean();
    if (with_variance) {
      const double fs2 = local.latent_variance(kernel, q);
      out.var_latent[qi] = fs2;
      out.var_noisy[qi] = fs2 + sn2;
    }
  });
  return out;
}

Eigen::VectorXd local_latent_variance(const Regression& gp, const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                      const Eigen::MatrixXd& Xs, std::size_t k) {
  const NearestNeighbours index(X);
  return predict_from_neighbours(gp.kernel(), std::exp(2 * gp.log_sn()), gp.jitter(), index, y, Xs, k, true).var_latent;
}

Eigen::VectorXd LocalVarianceMemo::variance(const Regression& gp, const Eigen::MatrixXd& X, const Eigen::MatrixXd& Xs,
                                            std::size_t k) {
  const NearestNeighbours index(X);
  const auto& train = index.points();
  k = std::min(k, train.size());
  const double sn2 = std::exp(2 * gp.log_sn()), jitter = gp.jitter();
  const Eigen::VectorXd hyper = gp.hyper();
  std::vector<std::pair<double, double>> now(train.size());
  for (std::size_t i = 0; i < train.size(); ++i) now[i] = {train[i][0], train[i][1]};
  std::sort(now.begin(), now.end());
  const auto m = static_cast<std::size_t>(Xs.rows());
  bool keep = k > 0 && k == k_ && variance_.size() == Xs.rows() && queries_.rows() == Xs.rows() &&
              queries_.cols() == Xs.cols() && queries_ == Xs && hyper_.size() == hyper.size() && hyper_ == hyper &&
              sn2_ == sn2 && jitter_ == jitter;
  // What was added since: every position seen before must still be there.
  std::vector<Point> added;
  if (keep) {
    std::size_t a = 0;
    for (const auto& p : now) {
      if (a < seen_.size() && seen_[a] == p) {
        ++a;
      } else if (a < seen_.size() && seen_[a] < p) {
        keep = false;  // an observation went away or moved
        break;
      } else {
        added.emplace_back(p.first, p.second);
      }
    }
    keep = keep && a == seen_.size();
  }
  const auto query = to_points(Xs, "query points");
  std::vector<char> stale(m, 1);
  if (keep) {
    for (std::size_t q = 0; q < m; ++q) {
      // The margin keeps the test on the safe side of nanoflann's own
      // rounding of the distances: a query recomputed without need gets the same bits.
      const double edge = reach2_[q] * (1.0 + 1e-9) + 1e-300;
      stale[q] = std::any_of(added.begin(), added.end(), [&](const Point& p) { return (p - query[q]).squaredNorm() <= edge; });
    }
  } else {
    variance_.resize(Xs.rows());
    reach2_.assign(m, 0.0);
  }
  // The variance does not read the targets: zeros stand in for them.
  const Eigen::VectorXd no_targets = Eigen::VectorXd::Zero(X.rows());
  const Kernel& kernel = gp.kernel();
  for_each_query(Xs.rows(), k, [&](Eigen::Index qi, LocalSystem& local) {
    const auto i = static_cast<std::size_t>(qi);
    if (!stale[i]) return;
    const Point& q = query[i];
    const auto idx = index.nearest(q, k);
    local.build(kernel, sn2, jitter, train, no_targets, q, idx);
    variance_[qi] = local.latent_variance(kernel, q);  // as local_latent_variance forms it
    reach2_[i] = LocalSystem::reach2(train, q, idx);
  });
  recomputed_ = static_cast<std::size_t>(std::count(stale.begin(), stale.end(), 1));
  queries_ = Xs;
  hyper_ = hyper;
  sn2_ = sn2, jitter_ = jitter, k_ = k;
  seen_ = std::move(now);
  return variance_;
}

Eigen::VectorXd local_grid_sd(const Regression& gp, const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                              const GridGeometry& grid, std::size_t k) {
  return local_latent_variance(gp, X, y, grid.centers(), k).cwiseSqrt();
}

}  // namespace safepath::gp

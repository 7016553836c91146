#include "safepath/online/path_posterior.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "safepath/core/math.hpp"
#include "safepath/gp/linalg/lapack.hpp"
#include "safepath/plan/path_objective.hpp"
#include "safepath/core/random.hpp"

namespace safepath::online {

PathPoints path_points(const plan::Path& path, double spacing_m) {
  if (!(spacing_m > 0)) throw std::invalid_argument("path_points: spacing must be positive");
  // Arc length along the polyline, then points at equal steps of at most spacing_m.
  std::vector<double> at{0.0};
  for (std::size_t s = 1; s < path.size(); ++s)
    at.push_back(at.back() + std::hypot(path[s].x - path[s - 1].x, path[s].y - path[s - 1].y));
  PathPoints out;
  if (path.empty()) {
    out.xy.resize(0, 2);
    out.weight.resize(0);
    return out;
  }
  out.length = at.back();
  const int steps = out.length > 0 ? static_cast<int>(plan::segment_steps(out.length, spacing_m, 1e-9)) : 0;
  out.xy.resize(steps + 1, 2);
  out.weight = Eigen::VectorXd::Zero(steps + 1);
  std::size_t seg = 1;
  for (int k = 0; k <= steps; ++k) {
    const double s = steps > 0 ? out.length * k / steps : 0.0;
    while (seg + 1 < at.size() && at[seg] < s) ++seg;
    const std::size_t a = std::min(seg, path.size() - 1) - (path.size() > 1 ? 1 : 0), b = std::min(a + 1, path.size() - 1);
    const double len = at[b] - at[a], t = len > 0 ? std::clamp((s - at[a]) / len, 0.0, 1.0) : 0.0;
    out.xy(k, 0) = path[a].x + t * (path[b].x - path[a].x);
    out.xy(k, 1) = path[a].y + t * (path[b].y - path[a].y);
    if (k > 0) out.weight[k - 1] += out.length / steps / 2, out.weight[k] += out.length / steps / 2;
  }
  if (steps == 0) out.weight[0] = 0.0;
  return out;
}

Eigen::MatrixXd standard_normal(Eigen::Index rows, Eigen::Index cols, std::uint64_t seed) {
  core::SplitMixRng rng(seed);
  Eigen::MatrixXd z(rows, cols);
  double* v = z.data();
  const Eigen::Index n = z.size();
  for (Eigen::Index i = 0; i < n; i += 2) {
    const double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();  // u1 in (0, 1]
    const double r = std::sqrt(-2.0 * std::log(u1)), t = 2.0 * kPi * u2;
    v[i] = r * std::cos(t);
    if (i + 1 < n) v[i + 1] = r * std::sin(t);
  }
  return z;
}

PathPosterior corridor_of(const plan::Path& path, const field::Field& extent, const plan::CostSettings& planning,
                          const PosteriorOptions& o) {
  PathPosterior out;
  out.points = path_points(path, o.spacing_m);
  const Eigen::Index m = out.points.xy.rows();
  out.corridor.resize(0, 2);
  if (m == 0) return out;
  // The corridor: across the path at each point, the normal of the segment ahead.
  std::vector<field::Point> side;
  const double x1 = extent.x0() + extent.width(), y1 = extent.y0() + extent.height();
  for (Eigen::Index i = 0; i < m; ++i) {
    const Eigen::Index a = i + 1 < m ? i : i - 1, b = a + 1;
    if (a < 0) break;
    double dx = out.points.xy(b, 0) - out.points.xy(a, 0), dy = out.points.xy(b, 1) - out.points.xy(a, 1);
    const double len = std::hypot(dx, dy);
    if (!(len > 0)) continue;
    dx /= len, dy /= len;
    for (double off : {-planning.dilation_m, planning.dilation_m}) {
      const field::Point p{out.points.xy(i, 0) - off * dy, out.points.xy(i, 1) + off * dx};
      if (planning.dilation_m > 0 && p.x >= extent.x0() && p.x < x1 && p.y >= extent.y0() && p.y < y1) side.push_back(p);
    }
  }
  out.corridor.resize(static_cast<Eigen::Index>(side.size()), 2);
  for (std::size_t j = 0; j < side.size(); ++j)
    out.corridor(static_cast<Eigen::Index>(j), 0) = side[j].x, out.corridor(static_cast<Eigen::Index>(j), 1) = side[j].y;
  return out;
}

void draw_statistics(PathPosterior& out, const Eigen::MatrixXd& cov, const plan::CostSettings& planning,
                     const PosteriorOptions& o) {
  if (o.draws < 1) throw std::invalid_argument("path_posterior: at least one draw");
  const Eigen::Index m = out.points.xy.rows(), rows = out.mean.size();
  out.sd = cov.diagonal().cwiseMax(0.0).cwiseSqrt();
  // Neighbouring points are nearly collinear in the posterior: a jitter
  // relative to the largest variance, raised until the factor exists.
  const double scale = std::max(cov.diagonal().maxCoeff(), 1e-300);
  Eigen::MatrixXd L;
  for (double jitter = 1e-10;; jitter *= 10) {
    L = cov;
    L.diagonal().array() += jitter * scale;
    if (gp::lapack::cholesky_lower(L)) break;
    if (jitter > 1e-2) throw std::runtime_error("path_posterior: the path's posterior covariance is not positive");
  }
  // The factor and the draws L z on the BLAS (dpotrf, dtrmm), as the
  // covariance itself (GaussianProcess::posterior_covariance).
  Eigen::MatrixXd f = standard_normal(rows, o.draws, o.seed);
  gp::lapack::multiply_lower_in_place(L, f);
  f.colwise() += out.mean;
  const plan::PathObjective objective(planning.alpha, "path posterior");
  int crossing = 0, path_crossing = 0;
  double sum = 0, sum2 = 0;
  for (int d = 0; d < o.draws; ++d) {
    const auto draw = f.col(d);
    if (draw.maxCoeff() > planning.obstacle_threshold) ++crossing;
    if (draw.head(m).maxCoeff() > planning.obstacle_threshold) ++path_crossing;
    const double chi = out.points.weight.dot(draw.head(m).cwiseMax(0.0).cwiseMin(1.0));
    const double cost = objective.cost(out.points.length, chi);
    sum += cost, sum2 += cost * cost;
  }
  out.crossing_probability = static_cast<double>(crossing) / o.draws;
  out.path_crossing_probability = static_cast<double>(path_crossing) / o.draws;
  out.cost_mean = sum / o.draws;
  out.cost_sd = o.draws > 1 ? std::sqrt(std::max(0.0, (sum2 - sum * sum / o.draws) / (o.draws - 1))) : 0.0;
}

PathPosterior path_posterior(const gp::Regression& gp, const survey::Observations& data, const field::Field& extent,
                             const plan::Path& path, const plan::CostSettings& planning,
                             const PosteriorOptions& o) {
  if (o.draws < 1) throw std::invalid_argument("path_posterior: at least one draw");
  PathPosterior out = corridor_of(path, extent, planning, o);
  const Eigen::Index m = out.points.xy.rows();
  if (m == 0) return out;
  Eigen::MatrixXd Z(m + out.corridor.rows(), 2);
  Z << out.points.xy, out.corridor;
  // Condition on the observations within reach of some query point.
  std::vector<Eigen::Index> near;
  for (Eigen::Index r = 0; r < data.X.rows(); ++r) {
    if (!(o.reach_m > 0)) {
      near.push_back(r);
      continue;
    }
    const double reach2 = o.reach_m * o.reach_m;
    for (Eigen::Index q = 0; q < Z.rows(); ++q) {
      const double ex = Z(q, 0) - data.X(r, 0), ey = Z(q, 1) - data.X(r, 1);
      if (ex * ex + ey * ey <= reach2) {
        near.push_back(r);
        break;
      }
    }
  }
  Eigen::MatrixXd cov;
  if (near.empty()) {  // nothing within reach: the prior
    out.mean = Eigen::VectorXd::Zero(Z.rows());
    cov.resize(Z.rows(), Z.rows());
    const auto pts = gp::to_points(Z, "path points");
    for (Eigen::Index j = 0; j < Z.rows(); ++j)
      for (Eigen::Index i = 0; i < Z.rows(); ++i)
        cov(i, j) = gp.kernel().value(pts[static_cast<std::size_t>(i)], pts[static_cast<std::size_t>(j)]);
  } else {
    Eigen::MatrixXd Xs(static_cast<Eigen::Index>(near.size()), 2);
    Eigen::VectorXd ys(Xs.rows());
    for (Eigen::Index r = 0; r < Xs.rows(); ++r) Xs.row(r) = data.X.row(near[static_cast<std::size_t>(r)]), ys[r] = data.y[near[static_cast<std::size_t>(r)]];
    auto local = gp.unfitted_clone();
    local->fit(Xs, ys);
    out.mean = local->predict(Z, false).mean;
    cov = local->posterior_covariance(Z);
  }
  draw_statistics(out, cov, planning, o);
  return out;
}

}  // namespace safepath::online

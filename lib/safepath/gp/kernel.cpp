#include "safepath/gp/kernel.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "safepath/gp/parallel.hpp"

namespace safepath::gp {

std::vector<Point> to_points(const Eigen::MatrixXd& X, const char* what) {
  if (X.cols() != 2)
    throw std::invalid_argument(std::string("gp: ") + what + " must have 2 columns (x, y), found " +
                                std::to_string(X.cols()));
  std::vector<Point> p(static_cast<std::size_t>(X.rows()));
  for (Eigen::Index i = 0; i < X.rows(); ++i) p[static_cast<std::size_t>(i)] = Point(X(i, 0), X(i, 1));
  return p;
}

void Kernel::check_hyper(const Eigen::VectorXd& log_hyper) const {
  if (log_hyper.size() != num_hyper())
    throw std::invalid_argument("kernel '" + name() + "': expected " + std::to_string(num_hyper()) +
                                " log hyperparameters, got " + std::to_string(log_hyper.size()));
  for (Eigen::Index i = 0; i < log_hyper.size(); ++i)
    if (!std::isfinite(log_hyper[i]))
      throw std::invalid_argument("kernel '" + name() + "': hyperparameter " + std::to_string(i + 1) +
                                  " must be finite");
}

void Kernel::column(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z, Eigen::Ref<Eigen::VectorXd> out) const {
  for (Eigen::Index i = 0; i < X.rows(); ++i) out[i] = value(Point(X(i, 0), X(i, 1)), z);
}

void Kernel::column_grad(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z, Eigen::Ref<Eigen::VectorXd> values,
                         Eigen::Ref<Eigen::MatrixXd> grads) const {
  std::vector<double> g(static_cast<std::size_t>(num_hyper()));
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    values[i] = value_grad(Point(X(i, 0), X(i, 1)), z, g.data());
    for (int k = 0; k < num_hyper(); ++k) grads(i, k) = g[static_cast<std::size_t>(k)];
  }
}

void Kernel::lower_triangle(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::MatrixXd> C) const {
  const Eigen::Index q = X.rows();
  for (Eigen::Index j = 0; j < q; ++j) column(X.bottomRows(q - j), Point(X(j, 0), X(j, 1)), C.col(j).tail(q - j));
}

void Kernel::lower_triangle_grad(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::MatrixXd> C,
                                 PairGradients grads) const {
  const Eigen::Index q = X.rows();
  Eigen::MatrixXd column_grads(q, num_hyper());
  for (Eigen::Index j = 0, pair = 0; j < q; pair += q - j, ++j) {
    column_grad(X.bottomRows(q - j), Point(X(j, 0), X(j, 1)), C.col(j).tail(q - j), column_grads.topRows(q - j));
    grads.middleRows(pair, q - j) = column_grads.topRows(q - j);
  }
}

Eigen::MatrixXd Kernel::K(const Eigen::MatrixXd& X1, const Eigen::MatrixXd& X2) const {
  const auto b = to_points(X2, "second point set");
  if (X1.cols() != 2) to_points(X1, "first point set");  // throws the column-count error
  const Eigen::Index m = X1.rows();
  const auto n = static_cast<Eigen::Index>(b.size());
  Eigen::MatrixXd out(m, n);
  const Eigen::Index blocks = std::clamp<Eigen::Index>(n / 8, 1, 64);
  parallel_blocks(static_cast<std::size_t>(blocks), [&](std::size_t blk) {
    const Eigen::Index j0 = n * static_cast<Eigen::Index>(blk) / blocks;
    const Eigen::Index j1 = n * static_cast<Eigen::Index>(blk + 1) / blocks;
    for (Eigen::Index j = j0; j < j1; ++j) column(X1, b[static_cast<std::size_t>(j)], out.col(j));
  });
  return out;
}

Eigen::MatrixXd Kernel::K(const Eigen::MatrixXd& X) const {
  Eigen::MatrixXd out(X.rows(), X.rows());
  K_into(X, out);
  return out;
}

void Kernel::K_into(const Eigen::MatrixXd& X, Eigen::Ref<Eigen::MatrixXd> out) const {
  const auto p = to_points(X);
  const auto n = static_cast<Eigen::Index>(p.size());
  if (out.rows() != n || out.cols() != n)
    throw std::invalid_argument("kernel '" + name() + "': K_into needs an n x n matrix");
  const auto bounds = triangle_blocks(n, 64);
  // Lower triangle by columns, then mirrored, so K is exactly symmetric.
  parallel_blocks(bounds.size() - 1, [&](std::size_t blk) {
    for (Eigen::Index j = bounds[blk]; j < bounds[blk + 1]; ++j)
      column(X.bottomRows(n - j), p[static_cast<std::size_t>(j)], out.col(j).tail(n - j));
  });
  mirror_lower_triangle(out, bounds);
}

Eigen::VectorXd Kernel::diag(const Eigen::MatrixXd& X) const {
  const auto p = to_points(X);
  Eigen::VectorXd d(static_cast<Eigen::Index>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i) d[static_cast<Eigen::Index>(i)] = value(p[i], p[i]);
  return d;
}

Eigen::VectorXd Kernel::grad_contract(const Eigen::MatrixXd& X, const Eigen::MatrixXd& W) const {
  const auto p = to_points(X);
  const auto n = static_cast<Eigen::Index>(p.size());
  if (W.rows() != n || W.cols() != n)
    throw std::invalid_argument("kernel '" + name() + "': grad_contract needs an n x n weight matrix");
  const int h = num_hyper();
  const auto bounds = triangle_blocks(n, 64);
  const std::size_t blocks = bounds.size() - 1;
  // One partial sum per block, combined in block order (deterministic). Column
  // i contributes its diagonal pair once and each pair below it twice (W and
  // dK symmetric): acc += G' (2 w) - w_ii g_ii, G from one column_grad call.
  std::vector<Eigen::VectorXd> partial(blocks, Eigen::VectorXd::Zero(h));
  parallel_blocks(blocks, [&](std::size_t blk) {
    const Eigen::Index longest = n - bounds[blk];
    Eigen::VectorXd values(longest);
    Eigen::MatrixXd G(longest, h);
    Eigen::VectorXd& acc = partial[blk];
    for (Eigen::Index i = bounds[blk]; i < bounds[blk + 1]; ++i) {
      const Eigen::Index m = n - i;
      column_grad(X.bottomRows(m), p[static_cast<std::size_t>(i)], values.head(m), G.topRows(m));
      const auto w = W.col(i).tail(m);
      acc.noalias() += 2.0 * (G.topRows(m).transpose() * w);
      acc -= w[0] * G.row(0).transpose();
    }
  });
  Eigen::VectorXd out = Eigen::VectorXd::Zero(h);
  for (const auto& acc : partial) out += acc;
  return out;
}

Eigen::MatrixXd Kernel::dK(const Eigen::MatrixXd& X, int k) const {
  if (k < 0 || k >= num_hyper())
    throw std::invalid_argument("kernel '" + name() + "': no hyperparameter " + std::to_string(k));
  const auto p = to_points(X);
  const auto n = static_cast<Eigen::Index>(p.size());
  Eigen::MatrixXd out(n, n);
  std::vector<double> g(static_cast<std::size_t>(num_hyper()));
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      value_grad(p[static_cast<std::size_t>(i)], p[static_cast<std::size_t>(j)], g.data());
      out(i, j) = g[static_cast<std::size_t>(k)];
    }
  return out;
}

LeafKernel::LeafKernel(std::string name, std::vector<std::string> hyper_names, Eigen::VectorXd initial)
    : name_(std::move(name)), names_(std::move(hyper_names)), hyp_(std::move(initial)) {
  if (static_cast<Eigen::Index>(names_.size()) != hyp_.size())
    throw std::logic_error("kernel '" + name_ + "': hyperparameter names and values differ in count");
}

void LeafKernel::set_hyper(const Eigen::VectorXd& log_hyper) {
  check_hyper(log_hyper);
  hyp_ = log_hyper;
  on_hyper_changed();
}

}  // namespace safepath::gp

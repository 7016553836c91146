#include "safepath/gp/composite.hpp"

#include <cmath>
#include <stdexcept>

namespace safepath::gp {

Scaled::Scaled(std::unique_ptr<Kernel> inner, double log_sf, std::string name)
    : inner_(std::move(inner)), log_sf_(log_sf), sf2_(std::exp(2.0 * log_sf)), name_(std::move(name)) {
  if (!inner_) throw std::invalid_argument("Scaled: no inner kernel");
  if (name_.empty()) name_ = inner_->name();
  for (const auto& n : inner_->hyper_names())
    if (n == "log_sf")
      throw std::invalid_argument("Scaled: kernel '" + inner_->name() +
                                  "' has its own signal variance (log_sf); scale its unit-variance leaf instead");
}

Scaled::Scaled(const Scaled& other)
    : Kernel(other), inner_(other.inner_->clone()), log_sf_(other.log_sf_), sf2_(other.sf2_), name_(other.name_) {}

Eigen::VectorXd Scaled::hyper() const {
  Eigen::VectorXd h(num_hyper());
  h << inner_->hyper(), log_sf_;
  return h;
}

std::vector<std::string> Scaled::hyper_names() const {
  auto names = inner_->hyper_names();
  names.push_back("log_sf");
  return names;
}

void Scaled::set_hyper(const Eigen::VectorXd& log_hyper) {
  check_hyper(log_hyper);
  inner_->set_hyper(log_hyper.head(inner_->num_hyper()));
  log_sf_ = log_hyper[log_hyper.size() - 1];
  sf2_ = std::exp(2.0 * log_sf_);
}

double Scaled::value_grad(const Point& x, const Point& z, double* grad) const {
  const int m = inner_->num_hyper();
  const double k = sf2_ * inner_->value_grad(x, z, grad);
  for (int i = 0; i < m; ++i) grad[i] *= sf2_;
  grad[m] = 2.0 * k;  // d(sf^2 k)/d log sf
  return k;
}

void Scaled::column_grad(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z, Eigen::Ref<Eigen::VectorXd> values,
                         Eigen::Ref<Eigen::MatrixXd> grads) const {
  const int m = inner_->num_hyper();
  inner_->column_grad(X, z, values, grads.leftCols(m));
  grads.leftCols(m) *= sf2_;
  values *= sf2_;
  grads.col(m) = 2.0 * values;  // d(sf^2 k)/d log sf
}

void Scaled::lower_triangle(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::MatrixXd> C) const {
  inner_->lower_triangle(X, C);
  const Eigen::Index q = X.rows();
  for (Eigen::Index j = 0; j < q; ++j) C.col(j).tail(q - j) *= sf2_;
}

void Scaled::lower_triangle_grad(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::MatrixXd> C,
                                 PairGradients grads) const {
  const int m = inner_->num_hyper();
  const Eigen::Index q = X.rows(), stride = grads.outerStride();
  inner_->lower_triangle_grad(X, C, grads.leftCols(m));
  // One pass over the pairs; per-segment Eigen expressions on these short,
  // strided rows cost as much as the nn kernel's own pair loop. The value is
  // kept in a register (a reload after the store waits on it), so is sf^2
  // (the stores might alias this), and the common inner kernel of one
  // hyperparameter gets its own loop.
  const double sf2 = sf2_;
  const auto scale = [&](auto inner_hyper) {
    double* g = grads.data();
    for (Eigen::Index j = 0; j < q; ++j) {
      double* c = C.col(j).data();
      for (Eigen::Index r = j; r < q; ++r, g += stride) {
        const double value = c[r] * sf2;
        c[r] = value;
        for (int k = 0; k < inner_hyper(); ++k) g[k] *= sf2;
        g[inner_hyper()] = 2.0 * value;  // d(sf^2 k)/d log sf
      }
    }
  };
  if (m == 1)
    scale([] { return 1; });
  else
    scale([m] { return m; });
}

BinaryComposite::BinaryComposite(std::unique_ptr<Kernel> a, std::unique_ptr<Kernel> b, std::string name,
                                 const char* symbol, std::array<std::string, 2> prefixes)
    : a_(std::move(a)), b_(std::move(b)), name_(std::move(name)), prefixes_(std::move(prefixes)) {
  if (!a_ || !b_) throw std::invalid_argument(std::string(symbol) + " of kernels: both parts are needed");
  if (name_.empty()) name_ = a_->name() + symbol + b_->name();
  if (prefixes_[0].empty() && prefixes_[1].empty()) {
    prefixes_ = {a_->name(), b_->name()};
    if (prefixes_[0] == prefixes_[1]) prefixes_ = {"k1", "k2"};
  }
  if (prefixes_[0] == prefixes_[1] || prefixes_[0].empty() || prefixes_[1].empty())
    throw std::invalid_argument("kernel '" + name_ + "': its parts need two different, non-empty prefixes");
}

BinaryComposite::BinaryComposite(const BinaryComposite& other)
    : Kernel(other), a_(other.a_->clone()), b_(other.b_->clone()), name_(other.name_), prefixes_(other.prefixes_) {}

Eigen::VectorXd BinaryComposite::hyper() const {
  Eigen::VectorXd h(num_hyper());
  h << a_->hyper(), b_->hyper();
  return h;
}

std::vector<std::string> BinaryComposite::hyper_names() const {
  std::vector<std::string> names;
  for (const auto& n : a_->hyper_names()) names.push_back(prefixes_[0] + "." + n);
  for (const auto& n : b_->hyper_names()) names.push_back(prefixes_[1] + "." + n);
  return names;
}

void BinaryComposite::set_hyper(const Eigen::VectorXd& log_hyper) {
  check_hyper(log_hyper);
  a_->set_hyper(log_hyper.head(a_->num_hyper()));
  b_->set_hyper(log_hyper.tail(b_->num_hyper()));
}

void Sum::column(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z, Eigen::Ref<Eigen::VectorXd> out) const {
  a_->column(X, z, out);
  Eigen::VectorXd part(X.rows());
  b_->column(X, z, part);
  out += part;
}

void Sum::column_grad(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z, Eigen::Ref<Eigen::VectorXd> values,
                      Eigen::Ref<Eigen::MatrixXd> grads) const {
  a_->column_grad(X, z, values, grads.leftCols(a_->num_hyper()));
  Eigen::VectorXd part(X.rows());
  b_->column_grad(X, z, part, grads.rightCols(b_->num_hyper()));
  values += part;
}

std::unique_ptr<Kernel> scaled(std::unique_ptr<Kernel> inner, double log_sf, std::string name) {
  return std::make_unique<Scaled>(std::move(inner), log_sf, std::move(name));
}

std::unique_ptr<Kernel> sum(std::unique_ptr<Kernel> a, std::unique_ptr<Kernel> b, std::string name) {
  return std::make_unique<Sum>(std::move(a), std::move(b), std::move(name));
}

double Product::value_grad(const Point& x, const Point& z, double* grad) const {
  const int m = a_->num_hyper();
  const double ka = a_->value_grad(x, z, grad);
  const double kb = b_->value_grad(x, z, grad + m);
  for (int i = 0; i < m; ++i) grad[i] *= kb;
  for (int i = m; i < num_hyper(); ++i) grad[i] *= ka;
  return ka * kb;
}

void Product::column(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z, Eigen::Ref<Eigen::VectorXd> out) const {
  a_->column(X, z, out);
  Eigen::VectorXd part(X.rows());
  b_->column(X, z, part);
  out.array() *= part.array();
}

void Product::column_grad(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z, Eigen::Ref<Eigen::VectorXd> values,
                          Eigen::Ref<Eigen::MatrixXd> grads) const {
  const int m = a_->num_hyper();
  a_->column_grad(X, z, values, grads.leftCols(m));
  Eigen::VectorXd part(X.rows());
  b_->column_grad(X, z, part, grads.rightCols(b_->num_hyper()));
  grads.leftCols(m).array().colwise() *= part.array();
  grads.rightCols(b_->num_hyper()).array().colwise() *= values.array();
  values.array() *= part.array();
}

std::unique_ptr<Kernel> product(std::unique_ptr<Kernel> a, std::unique_ptr<Kernel> b, std::string name) {
  return std::make_unique<Product>(std::move(a), std::move(b), std::move(name));
}

}  // namespace safepath::gp

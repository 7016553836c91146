#include "safepath/gp/composite.hpp"

#include <cmath>
#include <stdexcept>

namespace safepath::gp {

Scaled::Scaled(std::unique_ptr<Kernel> inner, double log_sf, std::string name)
    : inner_(std::move(inner)), log_sf_(log_sf), sf2_(std::exp(2.0 * log_sf)), name_(std::move(name)) {
  if (!inner_) throw std::invalid_argument("Scaled: no inner kernel");
  if (name_.empty()) name_ = inner_->name();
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

Sum::Sum(std::unique_ptr<Kernel> a, std::unique_ptr<Kernel> b, std::string name)
    : a_(std::move(a)), b_(std::move(b)), name_(std::move(name)) {
  if (!a_ || !b_) throw std::invalid_argument("Sum: both parts are needed");
  if (name_.empty()) name_ = a_->name() + "+" + b_->name();
}

Sum::Sum(const Sum& other) : Kernel(other), a_(other.a_->clone()), b_(other.b_->clone()), name_(other.name_) {}

Eigen::VectorXd Sum::hyper() const {
  Eigen::VectorXd h(num_hyper());
  h << a_->hyper(), b_->hyper();
  return h;
}

std::vector<std::string> Sum::hyper_names() const {
  std::vector<std::string> names;
  for (const auto& n : a_->hyper_names()) names.push_back(a_->name() + "." + n);
  for (const auto& n : b_->hyper_names()) names.push_back(b_->name() + "." + n);
  return names;
}

void Sum::set_hyper(const Eigen::VectorXd& log_hyper) {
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

}  // namespace safepath::gp

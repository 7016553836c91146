#pragma once
// Generic kernel compositions. `Scaled` multiplies a kernel by sf^2 and appends
// log sf to its hyperparameters (GPML's covScale order: inner first, so a
// scaled Matern has [log ell, log sf] exactly like covMaterniso); `Sum` adds
// two kernels and concatenates their hyperparameters (GPML covSum order).
#include <memory>
#include <string>

#include "safepath/gp/kernel.hpp"

namespace safepath::gp {

class Scaled final : public Kernel {
 public:
  // `name` empty: the inner kernel's name.
  Scaled(std::unique_ptr<Kernel> inner, double log_sf = 0.0, std::string name = "");
  Scaled(const Scaled& other);

  std::string name() const override { return name_; }
  int num_hyper() const override { return inner_->num_hyper() + 1; }
  Eigen::VectorXd hyper() const override;
  std::vector<std::string> hyper_names() const override;
  void set_hyper(const Eigen::VectorXd& log_hyper) override;
  std::unique_ptr<Kernel> clone() const override { return std::make_unique<Scaled>(*this); }
  bool stationary() const override { return inner_->stationary(); }

  double value(const Point& x, const Point& z) const override { return sf2_ * inner_->value(x, z); }
  double value_grad(const Point& x, const Point& z, double* grad) const override;
  void column(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z, Eigen::Ref<Eigen::VectorXd> out) const override {
    inner_->column(X, z, out);
    out *= sf2_;
  }
  void column_grad(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z, Eigen::Ref<Eigen::VectorXd> values,
                   Eigen::Ref<Eigen::MatrixXd> grads) const override;

  const Kernel& inner() const { return *inner_; }

 private:
  std::unique_ptr<Kernel> inner_;
  double log_sf_;
  double sf2_;
  std::string name_;
};

class Sum final : public Kernel {
 public:
  // `name` empty: "<a>+<b>". Hyperparameter names get the part's name as a
  // prefix ("matern3.log_ell") so the two parts stay distinguishable.
  Sum(std::unique_ptr<Kernel> a, std::unique_ptr<Kernel> b, std::string name = "");
  Sum(const Sum& other);

  std::string name() const override { return name_; }
  int num_hyper() const override { return a_->num_hyper() + b_->num_hyper(); }
  Eigen::VectorXd hyper() const override;
  std::vector<std::string> hyper_names() const override;
  void set_hyper(const Eigen::VectorXd& log_hyper) override;
  std::unique_ptr<Kernel> clone() const override { return std::make_unique<Sum>(*this); }
  bool stationary() const override { return a_->stationary() && b_->stationary(); }

  double value(const Point& x, const Point& z) const override { return a_->value(x, z) + b_->value(x, z); }
  double value_grad(const Point& x, const Point& z, double* grad) const override {
    return a_->value_grad(x, z, grad) + b_->value_grad(x, z, grad + a_->num_hyper());
  }
  void column(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z, Eigen::Ref<Eigen::VectorXd> out) const override;
  void column_grad(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z, Eigen::Ref<Eigen::VectorXd> values,
                   Eigen::Ref<Eigen::MatrixXd> grads) const override;

 private:
  std::unique_ptr<Kernel> a_;
  std::unique_ptr<Kernel> b_;
  std::string name_;
};

std::unique_ptr<Kernel> scaled(std::unique_ptr<Kernel> inner, double log_sf = 0.0, std::string name = "");
std::unique_ptr<Kernel> sum(std::unique_ptr<Kernel> a, std::unique_ptr<Kernel> b, std::string name = "");

}  // namespace safepath::gp

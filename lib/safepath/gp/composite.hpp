#pragma once
// Generic kernel compositions. `Scaled` multiplies a kernel by sf^2 and appends
// log sf to its hyperparameters (GPML's covScale order: inner first, so a
// scaled Matern has [log ell, log sf] exactly like covMaterniso); `Sum` adds
// two kernels and `Product` multiplies them, both concatenating their parts'
// hyperparameters (GPML covSum / covProd order).
//
// Hyperparameter names stay unique: a sum's or product's part names are
// prefixed ("matern3.log_ell"), by default with the parts' names, or with
// their positions "k1" and "k2" where the two names coincide; and Scaled
// refuses a kernel that already has an unprefixed "log_sf" (two signal
// variances in a row cannot be told apart).
#include <array>
#include <memory>
#include <string>

#include "safepath/gp/kernel.hpp"

namespace safepath::gp {

class Scaled final : public Kernel {
 public:
  // `name` empty: the inner kernel's name. Throws std::invalid_argument if the
  // inner kernel has a hyperparameter named "log_sf" already.
  Scaled(std::unique_ptr<Kernel> inner, double log_sf = 0.0, std::string name = "");
  Scaled(const Scaled& other);

  std::string name() const override { return name_; }
  std::string expression() const override { return "scale(" + inner_->expression() + ")"; }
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
  void lower_triangle(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::MatrixXd> C) const override;
  void lower_triangle_grad(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::MatrixXd> C,
                           PairGradients grads) const override;

  const Kernel& inner() const { return *inner_; }

 private:
  std::unique_ptr<Kernel> inner_;
  double log_sf_;
  double sf2_;
  std::string name_;
};

// What Sum and Product share: two parts, their hyperparameters one after the
// other, each part's names behind its prefix.
class BinaryComposite : public Kernel {
 public:
  std::string name() const override { return name_; }
  int num_hyper() const override { return a_->num_hyper() + b_->num_hyper(); }
  Eigen::VectorXd hyper() const override;
  std::vector<std::string> hyper_names() const override;
  void set_hyper(const Eigen::VectorXd& log_hyper) override;
  bool stationary() const override { return a_->stationary() && b_->stationary(); }

 protected:
  // `name` empty: "<a><symbol><b>". `prefixes` empty: as the header says.
  BinaryComposite(std::unique_ptr<Kernel> a, std::unique_ptr<Kernel> b, std::string name, const char* symbol,
                  std::array<std::string, 2> prefixes);
  BinaryComposite(const BinaryComposite& other);

  std::unique_ptr<Kernel> a_;
  std::unique_ptr<Kernel> b_;

 private:
  std::string name_;
  std::array<std::string, 2> prefixes_;
};

class Sum final : public BinaryComposite {
 public:
  Sum(std::unique_ptr<Kernel> a, std::unique_ptr<Kernel> b, std::string name = "",
      std::array<std::string, 2> prefixes = {})
      : BinaryComposite(std::move(a), std::move(b), std::move(name), "+", std::move(prefixes)) {}

  std::string expression() const override { return "sum(" + a_->expression() + "," + b_->expression() + ")"; }
  std::unique_ptr<Kernel> clone() const override { return std::make_unique<Sum>(*this); }

  double value(const Point& x, const Point& z) const override { return a_->value(x, z) + b_->value(x, z); }
  double value_grad(const Point& x, const Point& z, double* grad) const override {
    return a_->value_grad(x, z, grad) + b_->value_grad(x, z, grad + a_->num_hyper());
  }
  void column(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z, Eigen::Ref<Eigen::VectorXd> out) const override;
  void column_grad(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z, Eigen::Ref<Eigen::VectorXd> values,
                   Eigen::Ref<Eigen::MatrixXd> grads) const override;
};

// k = ka kb; by the product rule dk/dtheta_a = kb dka/dtheta_a and
// dk/dtheta_b = ka dkb/dtheta_b.
class Product final : public BinaryComposite {
 public:
  Product(std::unique_ptr<Kernel> a, std::unique_ptr<Kernel> b, std::string name = "",
          std::array<std::string, 2> prefixes = {})
      : BinaryComposite(std::move(a), std::move(b), std::move(name), "*", std::move(prefixes)) {}

  std::string expression() const override { return "prod(" + a_->expression() + "," + b_->expression() + ")"; }
  std::unique_ptr<Kernel> clone() const override { return std::make_unique<Product>(*this); }

  double value(const Point& x, const Point& z) const override { return a_->value(x, z) * b_->value(x, z); }
  double value_grad(const Point& x, const Point& z, double* grad) const override;
  void column(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z, Eigen::Ref<Eigen::VectorXd> out) const override;
  void column_grad(const Eigen::Ref<const Eigen::MatrixXd>& X, const Point& z, Eigen::Ref<Eigen::VectorXd> values,
                   Eigen::Ref<Eigen::MatrixXd> grads) const override;
};

std::unique_ptr<Kernel> scaled(std::unique_ptr<Kernel> inner, double log_sf = 0.0, std::string name = "");
std::unique_ptr<Kernel> sum(std::unique_ptr<Kernel> a, std::unique_ptr<Kernel> b, std::string name = "");
std::unique_ptr<Kernel> product(std::unique_ptr<Kernel> a, std::unique_ptr<Kernel> b, std::string name = "");

}  // namespace safepath::gp

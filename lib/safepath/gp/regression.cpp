#include "safepath/gp/regression.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace safepath::gp {

Regression::Regression(std::unique_ptr<Kernel> kernel, double log_sn) : kernel_(std::move(kernel)), log_sn_(log_sn) {
  if (!kernel_) throw std::invalid_argument("GP: no kernel");
  if (!std::isfinite(log_sn)) throw std::invalid_argument("GP: log sn must be finite");
}

Regression::~Regression() = default;
Regression::Regression(const Regression& o) : kernel_(o.kernel_->clone()), log_sn_(o.log_sn_) {}
Regression& Regression::operator=(const Regression& o) {
  if (this != &o) {
    kernel_ = o.kernel_->clone();
    log_sn_ = o.log_sn_;
  }
  return *this;
}
Regression::Regression(Regression&&) noexcept = default;
Regression& Regression::operator=(Regression&&) noexcept = default;

Eigen::VectorXd Regression::hyper() const {
  Eigen::VectorXd h(num_hyper());
  h << kernel_->hyper(), log_sn_;
  return h;
}

std::vector<std::string> Regression::hyper_names() const {
  auto names = kernel_->hyper_names();
  names.push_back("log_sn");
  return names;
}

void Regression::set_hyper(const Eigen::VectorXd& log_hyper) {
  if (log_hyper.size() != num_hyper())
    throw std::invalid_argument("GP with kernel '" + kernel_->name() + "': expected " + std::to_string(num_hyper()) +
                                " log hyperparameters (kernel's, then log sn), got " +
                                std::to_string(log_hyper.size()));
  if (!std::isfinite(log_hyper[log_hyper.size() - 1]))
    throw std::invalid_argument("GP with kernel '" + kernel_->name() + "': log sn must be finite");
  kernel_->set_hyper(log_hyper.head(kernel_->num_hyper()));
  log_sn_ = log_hyper[log_hyper.size() - 1];
  on_hyper_changed();
}

double Regression::nlml_and_gradient(Eigen::VectorXd& gradient) const {
  gradient = nlml_gradient();
  return nlml();
}

void Regression::check_data(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const char* who) {
  const std::string w(who);
  if (X.cols() != 2) throw std::invalid_argument(w + ": X must be n x 2 (x, y metres)");
  if (X.rows() != y.size())
    throw std::invalid_argument(w + ": X has " + std::to_string(X.rows()) + " rows but y has " +
                                std::to_string(y.size()) + " values");
  if (X.rows() == 0) throw std::invalid_argument(w + ": no observations");
  if (!X.allFinite() || !y.allFinite()) throw std::invalid_argument(w + ": non-finite data");
}

std::string Regression::describe() const {
  std::ostringstream s;
  s.precision(6);
  s << "kernel '" << kernel_->name() << "', log hyperparameters [";
  const Eigen::VectorXd h = hyper();
  for (Eigen::Index i = 0; i < h.size(); ++i) s << (i ? " " : "") << h[i];
  s << ']';
  return s.str();
}

Eigen::MatrixXd Regression::posterior_covariance(const Eigen::MatrixXd&) const {
  throw std::invalid_argument("posterior_covariance: the joint posterior needs exact inference, not " + inference());
}

}  // namespace safepath::gp

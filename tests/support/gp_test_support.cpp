#include "support/gp_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "safepath/gp/registry.hpp"
#include "safepath/core/atomic_file.hpp"
#include "safepath/io/csv.hpp"

namespace safepath::gp::testing {

void expect_gradient_matches_central_differences(Regression& model, const Eigen::VectorXd& h, const std::string& what) {
  model.set_hyper(h);
  const Eigen::VectorXd g = model.nlml_gradient();
  for (Eigen::Index k = 0; k < h.size(); ++k) {
    const double step = 1e-5;
    Eigen::VectorXd hp = h, hm = h;
    hp[k] += step;
    hm[k] -= step;
    model.set_hyper(hp);
    const double fp = model.nlml();
    model.set_hyper(hm);
    const double fm = model.nlml();
    const double fd = (fp - fm) / (2 * step);
    EXPECT_NEAR(g[k], fd, 1e-6 * std::max(1.0, std::abs(fd))) << what << ": hyper " << k << " at " << h.transpose();
  }
  model.set_hyper(h);
}

Eigen::MatrixXd read_matrix(const std::string& path) {
  const auto t = io::read_numeric_csv(path, io::Header::Absent);
  Eigen::MatrixXd m(static_cast<Eigen::Index>(t.rows.size()), static_cast<Eigen::Index>(t.width()));
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    for (std::size_t c = 0; c < t.rows[r].size(); ++c)
      m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = t.rows[r][c];
  return m;
}

std::map<std::string, double> read_key_values(const std::string& path) {
  std::istringstream in(core::read_file(path));
  std::map<std::string, double> kv;
  std::string line;
  while (std::getline(in, line)) {
    const auto comma = line.find(',');
    if (comma == std::string::npos) continue;
    // Numeric values only (gp_fit's fit.csv also has a header and text rows).
    const std::string text = line.substr(comma + 1);
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (!text.empty() && end == text.c_str() + text.size()) kv[line.substr(0, comma)] = v;
  }
  if (kv.empty()) throw std::runtime_error(path + ": no key,value rows");
  return kv;
}

std::string oracle(const std::string& file) { return std::string(SAFEPATH_ORACLE_DIR) + "/" + file; }

std::vector<std::string> shipped_kernel_names() {
  std::vector<std::string> names;
  for (const auto& n : kernel_names())
    if (n != kTestOnlyKernel) names.push_back(n);
  return names;
}

std::vector<std::string> kernel_specs_under_test() {
  std::vector<std::string> specs = kernel_names();
  for (const char* e : {"sum(scale(matern3),scale(matern5))", "prod(scale(se),matern1)",
                        "sum(scale(nn),prod(scale(matern5),se))", "scale(prod(matern3,matern3))"})
    specs.push_back(e);
  return specs;
}

std::string spec_test_name(const std::string& spec) {
  std::string name = kernel_info(spec).name;
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
}

Eigen::MatrixXd random_points(Eigen::Index n, std::uint64_t seed, double side) {
  std::mt19937_64 rng(seed);
  Eigen::MatrixXd X(n, 2);
  for (Eigen::Index i = 0; i < n; ++i)
    for (int c = 0; c < 2; ++c) X(i, c) = side * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
  return X;
}

Eigen::VectorXd step_field(const Eigen::MatrixXd& X, std::uint64_t seed, double noise) {
  std::mt19937_64 rng(seed);
  Eigen::VectorXd y(X.rows());
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5;
    y[i] = 0.6 * (X(i, 0) > 50.0) + 0.2 * (1.0 + std::sin(X(i, 1) / 15.0)) + 2.0 * noise * u;
  }
  return y;
}

double max_rel_diff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double floor) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return INFINITY;
  double worst = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    worst = std::max(worst, std::abs(a.data()[i] - b.data()[i]) / std::max(std::abs(b.data()[i]), floor));
  return worst;
}

std::string step_asc() {
  std::ostringstream asc;
  asc << "ncols 40\nnrows 40\nxllcorner 0\nyllcorner 0\ncellsize 1\n";
  for (int r = 39; r >= 0; --r) {
    for (int c = 0; c < 40; ++c) asc << (c ? " " : "") << (c < 20 ? "0.2" : "0.7");
    asc << '\n';
  }
  return asc.str();
}

}  // namespace safepath::gp::testing

// The GP against GPML 4.1 (tests/data/gpml, set A): kernel matrices,
// NLML, its gradient, predictions, and the optimum GPML's minimize reached.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "safepath/gp/exact/gaussian_process.hpp"
#include "safepath/gp/fit/hyper_fit.hpp"
#include "safepath/gp/registry.hpp"
#include "support/gp_test_support.hpp"

namespace safepath::gp {
namespace {

using testing::max_rel_diff;
using testing::oracle;
using testing::read_key_values;
using testing::read_matrix;

struct OracleCase {
  std::map<std::string, double> kv;
  Eigen::VectorXd hyper;     // [cov..., lik]
  Eigen::VectorXd gradient;  // [dnlZ_cov..., dnlZ_lik]
};

OracleCase read_case(const std::string& file, int p) {
  OracleCase c;
  c.kv = read_key_values(oracle(file));
  c.hyper.resize(p + 1);
  c.gradient.resize(p + 1);
  for (int i = 0; i < p; ++i) {
    c.hyper[i] = c.kv.at("cov_" + std::to_string(i + 1));
    c.gradient[i] = c.kv.at("dnlZ_cov_" + std::to_string(i + 1));
  }
  c.hyper[p] = c.kv.at("lik");
  c.gradient[p] = c.kv.at("dnlZ_lik");
  return c;
}

class Gpml : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    X = read_matrix(oracle("X.csv"));
    y = read_matrix(oracle("y.csv")).col(0);
    Xs = read_matrix(oracle("Xs.csv"));
    ASSERT_EQ(X.rows(), 300);
    ASSERT_EQ(Xs.rows(), 100);
    kernel = make_kernel(GetParam());
    fixed = read_case(GetParam() + "_fixed.csv", kernel->num_hyper());
  }
  GaussianProcess fitted_gp() const {
    GaussianProcess gp(kernel->clone(), 0.0);
    gp.set_hyper(fixed.hyper);
    gp.fit(X, y);
    return gp;
  }
  Eigen::MatrixXd X, Xs;
  Eigen::VectorXd y;
  std::unique_ptr<Kernel> kernel;
  OracleCase fixed;
};

TEST_P(Gpml, KernelMatrixMatches) {
  kernel->set_hyper(fixed.hyper.head(kernel->num_hyper()));
  const Eigen::MatrixXd expected = read_matrix(oracle("K_" + GetParam() + ".csv"));
  const Eigen::MatrixXd X5 = X.topRows(5);
  EXPECT_LT(max_rel_diff(kernel->K(X5), expected), 1e-12);
  EXPECT_LT(max_rel_diff(kernel->K(X5, X5), expected), 1e-12);
  EXPECT_LT(max_rel_diff(kernel->diag(X5), expected.diagonal()), 1e-12);
}

TEST_P(Gpml, NlmlAndGradientMatch) {
  const GaussianProcess gp = fitted_gp();
  EXPECT_EQ(gp.jitter(), 0.0);
  const double nlz = fixed.kv.at("nlZ");
  EXPECT_LT(std::abs(gp.nlml() - nlz) / std::abs(nlz), 1e-10) << gp.nlml() << " vs " << nlz;
  const Eigen::VectorXd g = gp.nlml_gradient();
  ASSERT_EQ(g.size(), fixed.gradient.size());
  for (Eigen::Index i = 0; i < g.size(); ++i)
    EXPECT_LT(std::abs(g[i] - fixed.gradient[i]) / std::abs(fixed.gradient[i]), 1e-8)
        << "component " << i << ": " << g[i] << " vs " << fixed.gradient[i];
}

TEST_P(Gpml, PredictionsMatch) {
  const Eigen::MatrixXd expected = read_matrix(oracle(GetParam() + "_pred.csv"));
  const Prediction p = fitted_gp().predict(Xs);
  ASSERT_EQ(expected.rows(), p.mean.size());
  // mu relative to the data's scale (GPML's values cross zero).
  EXPECT_LT(max_rel_diff(p.mean, expected.col(0), 1e-3), 1e-10);
  EXPECT_LT((p.var_latent - expected.col(1)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(max_rel_diff(p.var_noisy, expected.col(2)), 1e-10);
  // Mean-only prediction gives the same mean.
  EXPECT_EQ(fitted_gp().predict(Xs, false).mean, p.mean);
}

TEST_P(Gpml, OptimisationReachesGpmlsOptimum) {
  const OracleCase opt = read_case(GetParam() + "_opt.csv", kernel->num_hyper());
  GaussianProcess start(kernel->clone(), 0.0);
  start.set_hyper(fixed.hyper);
  FitOptions wide;
  wide.max_factor = 0.0;  // no box: compare with GPML's unconstrained minimize
  wide.max_iterations = 500;
  wide.max_evaluations = 1000;
  wide.epsilon = 1e-7;
  wide.delta = 1e-12;  // the solver polished to GPML's digits; the studies stop earlier (below)
  const FitResult r = fit_hyperparameters(start, X, y, wide);
  // GPML's own optimum (CG, 100 evaluations); L-BFGS-B gets as low or lower.
  EXPECT_LE(r.nlml, opt.kv.at("nlZ") + 1e-6) << "stop: " << r.stop << ", evaluations " << r.evaluations;
  EXPECT_LT((r.hyper - opt.hyper).cwiseAbs().maxCoeff(), 1e-3) << r.hyper.transpose() << " vs " << opt.hyper.transpose();
  EXPECT_LE(r.nlml, r.start_nlml);
  // The reported optimum is what the GP gives at the reported hyperparameters.
  GaussianProcess check(kernel->clone(), 0.0);
  check.set_hyper(r.hyper);
  check.fit(X, y);
  EXPECT_DOUBLE_EQ(check.nlml(), r.nlml);
  // The studies' stopping rule (FitOptions::delta) ends within a small share
  // of the likelihood's resolution (0.5 in NLML) of the optimum.
  FitOptions studies;
  studies.max_factor = 0.0;
  const FitResult s = fit_hyperparameters(start, X, y, studies);
  EXPECT_LE(s.nlml, opt.kv.at("nlZ") + 1e-3) << "stop: " << s.stop << ", evaluations " << s.evaluations;
}

// The reference data ship inside the tree; a missing or empty file fails here
// (and in the cases above), it is never a reason to skip.
TEST(GpmlData, EveryReferenceFileIsPresent) {
  std::vector<std::string> files = {"X.csv", "y.csv", "Xs.csv"};
  for (const std::string k : {"se", "matern3", "matern5", "nn", "matern_add"})
    for (const std::string part : {"_fixed.csv", "_pred.csv", "_opt.csv"}) files.push_back(k + part);
  for (const std::string k : {"se", "matern3", "matern5", "nn", "matern_add"}) files.push_back("K_" + k + ".csv");
  for (const auto& f : files) {
    std::ifstream in(oracle(f), std::ios::binary | std::ios::ate);
    ASSERT_TRUE(in.good()) << oracle(f) << " is missing";
    EXPECT_GT(static_cast<long long>(in.tellg()), 0) << oracle(f) << " is empty";
  }
}

INSTANTIATE_TEST_SUITE_P(AllKernels, Gpml, ::testing::Values("se", "matern3", "matern5", "nn", "matern_add"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace safepath::gp

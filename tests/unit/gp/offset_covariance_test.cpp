// The offset table's K and gradient contraction against the kernel's own
// pairwise forms, on survey-like bins, and when it must decline or, unlike the
// lattice shortcuts, need not.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <random>

#include "safepath/gp/exact/gaussian_process.hpp"
#include "safepath/gp/exact/lattice.hpp"
#include "safepath/gp/exact/offset_covariance.hpp"
#include "safepath/gp/parallel.hpp"
#include "safepath/gp/registry.hpp"
#include "support/gp_test_support.hpp"

namespace safepath::gp {
namespace {

using testing::max_rel_diff;
using testing::step_field;

// Bin centres of 5 m bins over a 64 x 48 m extent, as a survey bins them:
// the last column and row of bins are narrower (4 m and 3 m), so their centres
// are off the 5 m lattice. A random subset of `n` of the 13 x 10 bins,
// in random order, like a refit's random half.
Eigen::MatrixXd survey_bins(Eigen::Index n, std::uint64_t seed) {
  std::vector<Eigen::Vector2d> centres;
  for (int r = 0; r < 10; ++r)
    for (int c = 0; c < 13; ++c) {
      const double xa = 5.0 * c, ya = 5.0 * r;
      centres.emplace_back(0.5 * (xa + std::min(xa + 5.0, 64.0)), 0.5 * (ya + std::min(ya + 5.0, 48.0)));
    }
  std::mt19937_64 rng(seed);
  std::shuffle(centres.begin(), centres.end(), rng);
  Eigen::MatrixXd X(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) X.row(i) = centres[static_cast<std::size_t>(i)].transpose();
  return X;
}

// A symmetric weight matrix with entries of both signs.
Eigen::MatrixXd symmetric_weights(Eigen::Index n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd W(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j; i < n; ++i) W(i, j) = W(j, i) = u(rng);
  return W;
}

std::vector<std::string> stationary_specs() {
  std::vector<std::string> out;
  for (const auto& spec : testing::kernel_specs_under_test())
    if (make_kernel(spec)->stationary()) out.push_back(spec);
  return out;
}

// Hyperparameters away from the defaults, so that no term is special.
void perturb(Kernel& k) {
  Eigen::VectorXd h = k.hyper();
  for (Eigen::Index i = 0; i < h.size(); ++i) h[i] += 0.3 + 0.1 * static_cast<double>(i);
  k.set_hyper(h);
}

class OffsetCovarianceOf : public ::testing::TestWithParam<std::string> {};

TEST_P(OffsetCovarianceOf, KEqualsThePairwiseK) {
  auto kernel = make_kernel(GetParam());
  perturb(*kernel);
  const Eigen::MatrixXd X = survey_bins(120, 3);
  const auto table = OffsetCovariance::of(*kernel, X);
  ASSERT_TRUE(table.has_value());
  Eigen::MatrixXd K(X.rows(), X.rows());
  table->K_into(*kernel, K);
  EXPECT_LT(max_rel_diff(K, kernel->K(X), 1e-300), 1e-13);
  EXPECT_EQ(K, K.transpose());
}

TEST_P(OffsetCovarianceOf, ContractionEqualsThePairwiseOne) {
  auto kernel = make_kernel(GetParam());
  perturb(*kernel);
  const Eigen::MatrixXd X = survey_bins(120, 4);
  const Eigen::MatrixXd W = symmetric_weights(X.rows(), 5);
  const auto table = OffsetCovariance::of(*kernel, X);
  ASSERT_TRUE(table.has_value());
  const Eigen::VectorXd expected = kernel->grad_contract(X, W);
  const Eigen::VectorXd g = table->grad_contract(*kernel, W);
  // Relative to the sum of magnitudes: the terms cancel, so the sum itself can be small.
  Eigen::MatrixXd Wabs = W.cwiseAbs();
  const Eigen::VectorXd scale = kernel->grad_contract(X, Wabs).cwiseAbs();
  for (Eigen::Index k = 0; k < g.size(); ++k)
    EXPECT_LE(std::abs(g[k] - expected[k]), 1e-13 * std::max(scale[k], 1e-300)) << "component " << k;
}

INSTANTIATE_TEST_SUITE_P(StationaryKernels, OffsetCovarianceOf, ::testing::ValuesIn(stationary_specs()),
                         [](const auto& info) { return testing::spec_test_name(info.param); });

TEST(OffsetCovariance, ContractionDoesNotDependOnTheThreadCount) {
  auto kernel = make_kernel("matern_add");
  const Eigen::MatrixXd X = survey_bins(130, 6);
  const Eigen::MatrixXd W = symmetric_weights(X.rows(), 7);
  const auto table = OffsetCovariance::of(*kernel, X);
  ASSERT_TRUE(table.has_value());
  set_threads(1);
  const Eigen::VectorXd one = table->grad_contract(*kernel, W);
  set_threads(2);
  const Eigen::VectorXd two = table->grad_contract(*kernel, W);
  set_threads(0);
  EXPECT_EQ(one, two);
}

TEST(OffsetCovariance, RepeatedPointsAddUp) {
  // Unbinned samples may repeat a position: several rows of a column then
  // share an offset, and each must still count.
  auto kernel = make_kernel("se");
  Eigen::MatrixXd X = survey_bins(120, 8);
  X.bottomRows(20) = X.topRows(20);
  const Eigen::MatrixXd W = symmetric_weights(X.rows(), 9);
  const auto table = OffsetCovariance::of(*kernel, X);
  ASSERT_TRUE(table.has_value());
  Eigen::MatrixXd K(X.rows(), X.rows());
  table->K_into(*kernel, K);
  EXPECT_LT(max_rel_diff(K, kernel->K(X), 1e-300), 1e-13);
  const Eigen::VectorXd expected = kernel->grad_contract(X, W);
  EXPECT_LT(max_rel_diff(table->grad_contract(*kernel, W), expected, expected.cwiseAbs().maxCoeff()), 1e-12);
}

TEST(OffsetCovariance, DeclinesWhereThePairwiseLoopsCostLess) {
  const Eigen::MatrixXd X = survey_bins(120, 10);
  EXPECT_FALSE(OffsetCovariance::of(*make_kernel("nn"), X).has_value());  // not stationary
  EXPECT_FALSE(OffsetCovariance::of(*make_kernel("se"), testing::random_points(400, 11)).has_value());
  EXPECT_FALSE(OffsetCovariance::of(*make_kernel("se"), X.topRows(20)).has_value());  // more offsets than pairs
  EXPECT_FALSE(OffsetCovariance::of(*make_kernel("se"), Eigen::MatrixXd(1, 2)).has_value());
}

TEST(OffsetCovariance, TableHoldsEachDistinctOffsetOnce) {
  // 13 x 10 bins: the x values 2.5, 7.5, ..., 57.5 differ by the multiples
  // of 5 from -55 to 55 (23 values), and 62 minus each of them and its
  // negative add 24: 47. The y values 2.5, ..., 42.5 and 46.5: 17 + 18 = 35.
  const auto table = OffsetCovariance::of(*make_kernel("se"), survey_bins(130, 12));
  ASSERT_TRUE(table.has_value());
  EXPECT_EQ(table->offsets(), 47 * 35);
}

TEST(OffsetCovariance, TakesBinsThatSitOnNoOneLattice) {
  // The narrower edge bins put the bins on no lattice (x gaps 5 and 4.5),
  // yet their few distinct values are all the table needs.
  const Eigen::MatrixXd X = survey_bins(130, 12);
  EXPECT_FALSE(coarsest_lattice(X).has_value());
  EXPECT_TRUE(OffsetCovariance::of(*make_kernel("se"), X).has_value());
  // A few distinct values in no ratio at all, likewise.
  Eigen::MatrixXd odd(60, 2);
  for (Eigen::Index i = 0; i < odd.rows(); ++i)
    odd.row(i) << std::sqrt(2.0) * static_cast<double>(i % 3 == 2) + static_cast<double>(i % 3 == 1),
        std::acos(-1.0) * static_cast<double>(i / 3 % 4);
  EXPECT_FALSE(coarsest_lattice(odd).has_value());
  EXPECT_TRUE(OffsetCovariance::of(*make_kernel("se"), odd).has_value());
}

TEST(OffsetCovariance, ExactGpOnBinsMatchesItsPairwiseLikelihood) {
  // The GP takes the table on bins; its NLML and gradient must be those of K
  // built pair by pair, and the gradient that of its own NLML.
  const Eigen::MatrixXd X = survey_bins(130, 13);
  const Eigen::VectorXd y = step_field(X, 14);
  GaussianProcess gp(make_kernel("matern_add"), std::log(0.1));
  Eigen::VectorXd h = gp.hyper();
  h.head(h.size() - 1).array() += 0.3;
  gp.set_hyper(h);
  ASSERT_TRUE(OffsetCovariance::of(gp.kernel(), X).has_value()) << "the GP takes the table on these bins";
  gp.fit(X, y);
  Eigen::MatrixXd Ky = gp.kernel().K(X);
  Ky.diagonal().array() += std::exp(2.0 * std::log(0.1));
  const Eigen::LLT<Eigen::MatrixXd> llt(Ky);
  const Eigen::VectorXd alpha = llt.solve(y);
  const double nlml = 0.5 * y.dot(alpha) + Eigen::MatrixXd(llt.matrixL()).diagonal().array().log().sum() +
                      0.5 * static_cast<double>(y.size()) * std::log(2.0 * M_PI);
  EXPECT_LT(std::abs(gp.nlml() - nlml) / std::abs(nlml), 1e-12);

  const Eigen::MatrixXd inverse = llt.solve(Eigen::MatrixXd::Identity(X.rows(), X.rows()));
  const Eigen::MatrixXd W = inverse - alpha * alpha.transpose();
  const Eigen::VectorXd g = gp.nlml_gradient();
  const Eigen::VectorXd pairwise = 0.5 * gp.kernel().grad_contract(X, W);
  EXPECT_LT(max_rel_diff(g.head(pairwise.size()), pairwise, pairwise.cwiseAbs().maxCoeff()), 1e-10);
  testing::expect_gradient_matches_central_differences(gp, gp.hyper(), "matern_add on bins");
}

TEST(OffsetCovariance, ExtendedGpOnBinsEqualsAFreshFit) {
  // A survey turn adds bins to a fitted GP: the table is rebuilt for the new
  // rows, so the next likelihood and gradient are those of a fresh fit.
  const Eigen::MatrixXd X = survey_bins(130, 15);
  const Eigen::VectorXd y = step_field(X, 16);
  GaussianProcess grown(make_kernel("matern5"), std::log(0.1));
  grown.fit(X.topRows(110), y.head(110));
  grown.fit(X, y);
  ASSERT_TRUE(grown.last_fit_extended());
  GaussianProcess fresh(make_kernel("matern5"), std::log(0.1));
  fresh.fit(X, y);
  EXPECT_LT(std::abs(grown.nlml() - fresh.nlml()) / std::abs(fresh.nlml()), 1e-12);
  const Eigen::VectorXd g = grown.nlml_gradient(), expected = fresh.nlml_gradient();
  EXPECT_LT(max_rel_diff(g, expected, expected.cwiseAbs().maxCoeff()), 1e-10);
  // New hyperparameters refactorise the grown data through its table.
  Eigen::VectorXd h = fresh.hyper();
  h[0] += 0.2;
  grown.set_hyper(h);
  fresh.set_hyper(h);
  EXPECT_EQ(grown.nlml(), fresh.nlml());
}

}  // namespace
}  // namespace safepath::gp

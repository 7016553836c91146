// The Vecchia GP: exact when every earlier point is a neighbour (any
// ordering, every kernel), its own gradient against finite differences, the
// ordering and conditioning sets against brute force, accuracy at m = 30
// against the exact GP, determinism over thread counts, and bad input.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "safepath/gp/exact/gaussian_process.hpp"
#include "safepath/gp/exact/lattice.hpp"
#include "safepath/gp/exact/offset_table.hpp"
#include "safepath/gp/fit/hyper_fit.hpp"
#include "safepath/gp/inference.hpp"
#include "safepath/gp/parallel.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/gp/vecchia/vecchia.hpp"
#include "support/gp_test_support.hpp"

namespace safepath::gp {
namespace {

using testing::max_rel_diff;
using testing::random_points;
using testing::step_field;

// n points on the whole-metre lattice, 20 to a row: the stationary kernels'
// lookup path.
Eigen::MatrixXd metre_lattice(Eigen::Index n) {
  Eigen::MatrixXd X(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) X.row(i) << static_cast<double>(i % 20), static_cast<double>(i / 20);
  return X;
}

VecchiaOptions with(int m, VecchiaOrdering ordering = VecchiaOrdering::MaxMin, std::uint64_t seed = 1) {
  VecchiaOptions o;
  o.neighbours = m;
  o.ordering = ordering;
  o.seed = seed;
  return o;
}

// Hyperparameters away from the defaults, so that no term is special.
Eigen::VectorXd perturbed(const Regression& gp, double by) {
  Eigen::VectorXd h = gp.hyper();
  for (Eigen::Index i = 0; i < h.size(); ++i) h[i] += by * (i % 2 == 0 ? 1.0 : -0.5);
  return h;
}

class EveryVecchiaKernel : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryVecchiaKernel, AllEarlierPointsAsNeighboursIsTheExactGp) {
  const Eigen::Index n = 45;
  const Eigen::MatrixXd X = random_points(n, 51);
  const Eigen::VectorXd y = step_field(X, 52);
  const Eigen::MatrixXd Xs = random_points(30, 53);
  GaussianProcess exact(make_kernel(GetParam()), std::log(0.1));
  exact.set_hyper(perturbed(exact, 0.3));
  exact.fit(X, y);
  const Prediction pe = exact.predict(Xs);
  for (const auto ordering : {VecchiaOrdering::MaxMin, VecchiaOrdering::Random}) {
    // m = n - 1 conditions every point on all before it; m = n also lets
    // every query see every observation.
    for (const int m : {static_cast<int>(n) - 1, static_cast<int>(n)}) {
      VecchiaGp v(make_kernel(GetParam()), std::log(0.1), with(m, ordering, 7));
      v.set_hyper(exact.hyper());
      v.fit(X, y);
      EXPECT_NEAR(v.nlml(), exact.nlml(), 1e-9 * std::abs(exact.nlml())) << to_string(ordering) << " m " << m;
      EXPECT_LT(max_rel_diff(v.nlml_gradient(), exact.nlml_gradient(), 1e-6), 1e-9) << to_string(ordering);
      if (m < n) continue;
      const Prediction pv = v.predict(Xs);
      EXPECT_LT(max_rel_diff(pv.mean, pe.mean, 1e-6), 1e-9);
      EXPECT_LT(max_rel_diff(pv.var_latent, pe.var_latent, 1e-6), 1e-9);
      EXPECT_LT(max_rel_diff(pv.var_noisy, pe.var_noisy, 1e-6), 1e-9);
    }
  }
}

// Points on a 2 m lattice over 100 m: a stationary kernel's likelihood then
// reads k from the offset table within 16 steps and evaluates it beyond.
Eigen::MatrixXd lattice_points(Eigen::Index n, std::uint64_t seed) {
  Eigen::MatrixXd X = random_points(n, seed);
  for (Eigen::Index i = 0; i < n; ++i)
    for (int c = 0; c < 2; ++c) X(i, c) = 1.0 + 2.0 * std::floor(X(i, c) / 2.0);
  return X;
}

TEST_P(EveryVecchiaKernel, OnALatticeAllEarlierPointsAsNeighboursIsTheExactGpToo) {
  const Eigen::MatrixXd X = lattice_points(60, 54);
  ASSERT_TRUE(coarsest_lattice(X).has_value());
  const Eigen::VectorXd y = step_field(X, 55);
  GaussianProcess exact(make_kernel(GetParam()), std::log(0.1));
  exact.set_hyper(perturbed(exact, 0.3));
  exact.fit(X, y);
  VecchiaGp v(make_kernel(GetParam()), std::log(0.1), with(59));
  v.set_hyper(exact.hyper());
  v.fit(X, y);
  EXPECT_NEAR(v.nlml(), exact.nlml(), 1e-9 * std::abs(exact.nlml()));
  EXPECT_LT(max_rel_diff(v.nlml_gradient(), exact.nlml_gradient(), 1e-6), 1e-9);
}

TEST_P(EveryVecchiaKernel, NlmlGradientMatchesCentralDifferences) {
  for (const bool lattice : {false, true}) {
    const Eigen::MatrixXd X = lattice ? lattice_points(120, 61) : random_points(120, 61);
    VecchiaGp v(make_kernel(GetParam()), std::log(0.1), with(8));
    v.fit(X, step_field(X, 62));
    for (const double by : {0.0, 0.4})
      testing::expect_gradient_matches_central_differences(v, perturbed(v, by),
                                                           GetParam() + (lattice ? " on a lattice" : " scattered"));
  }
}

// The definition, term by term: -log N(y_i | the conditional mean and
// variance given its conditioning set), from a dense block and Eigen's LLT.
// With m = 6 of 150 points nearly every term is factorised four blocks side
// by side (small_spd's lanes), which the exactness tests above (all counts
// distinct) never reach; the central-difference test below checks the
// gradient on that path.
TEST_P(EveryVecchiaKernel, FewNeighboursGiveTheDefinitionsLikelihood) {
  for (const bool lattice : {false, true}) {
    const Eigen::MatrixXd X = lattice ? lattice_points(150, 63) : random_points(150, 63);
    const Eigen::VectorXd y = step_field(X, 64);
    VecchiaGp v(make_kernel(GetParam()), std::log(0.1), with(6));
    v.set_hyper(perturbed(v, 0.3));
    v.fit(X, y);
    const auto kernel = make_kernel(GetParam());
    kernel->set_hyper(v.hyper().head(kernel->num_hyper()));
    const double sn2 = std::exp(2.0 * v.log_sn());
    const ConditioningSets& sets = v.conditioning_sets();
    double nlml = 0.0;
    for (Eigen::Index i = 0; i < sets.size(); ++i) {
      std::vector<Eigen::Index> rows;
      for (int a = 0; a < sets.count(i); ++a) rows.push_back(v.order()[static_cast<std::size_t>(sets.of(i)[a])]);
      const Eigen::Index self = v.order()[static_cast<std::size_t>(i)], c = sets.count(i);
      Eigen::MatrixXd A(c, c);
      Eigen::VectorXd b(c), yn(c);
      for (Eigen::Index r = 0; r < c; ++r) {
        yn[r] = y[rows[static_cast<std::size_t>(r)]];
        b[r] = kernel->value(X.row(rows[static_cast<std::size_t>(r)]).transpose(), X.row(self).transpose());
        for (Eigen::Index s = 0; s < c; ++s)
          A(r, s) = kernel->value(X.row(rows[static_cast<std::size_t>(r)]).transpose(),
                                  X.row(rows[static_cast<std::size_t>(s)]).transpose()) + (r == s ? sn2 : 0.0);
      }
      const Eigen::LLT<Eigen::MatrixXd> llt(A);
      const double mean = c > 0 ? b.dot(llt.solve(yn)) : 0.0;
      const double var = kernel->value(X.row(self).transpose(), X.row(self).transpose()) + sn2 -
                         (c > 0 ? b.dot(llt.solve(b)) : 0.0);
      nlml += 0.5 * std::log(2.0 * std::acos(-1.0) * var) + 0.5 * (y[self] - mean) * (y[self] - mean) / var;
    }
    EXPECT_NEAR(v.nlml(), nlml, 1e-10 * std::abs(nlml)) << GetParam() << (lattice ? " on a lattice" : " scattered");
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryVecchiaKernel, ::testing::ValuesIn(testing::kernel_specs_under_test()),
                         [](const auto& info) { return testing::spec_test_name(info.param); });

// The definition, in O(n^2) per step.
std::vector<Eigen::Index> brute_maxmin(const Eigen::MatrixXd& X) {
  const Eigen::Index n = X.rows();
  const Eigen::RowVector2d c = X.colwise().mean();
  Eigen::Index first = 0;
  for (Eigen::Index i = 1; i < n; ++i)
    if ((X.row(i) - c).squaredNorm() < (X.row(first) - c).squaredNorm()) first = i;
  std::vector<Eigen::Index> order{first};
  std::vector<bool> chosen(static_cast<std::size_t>(n), false);
  chosen[static_cast<std::size_t>(first)] = true;
  while (static_cast<Eigen::Index>(order.size()) < n) {
    Eigen::Index best = -1;
    double best_d = -1;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (chosen[static_cast<std::size_t>(i)]) continue;
      double d = std::numeric_limits<double>::infinity();
      for (const Eigen::Index j : order) d = std::min(d, (X.row(i) - X.row(j)).squaredNorm());
      if (d > best_d) best_d = d, best = i;  // strict: ties to the lowest row
    }
    chosen[static_cast<std::size_t>(best)] = true;
    order.push_back(best);
  }
  return order;
}

// A lattice with repeated points: ties in distance everywhere.
Eigen::MatrixXd lattice_with_repeats() {
  Eigen::MatrixXd X(0, 2);
  for (int r = 0; r < 3; ++r)
    for (int i = 0; i < 12; ++i)
      for (int j = 0; j < 10; ++j) {
        if ((i + j + r) % 3 == 0 && r > 0) continue;
        X.conservativeResize(X.rows() + 1, 2);
        X.row(X.rows() - 1) << 0.5 + i, 0.5 + j;
      }
  return X;
}

TEST(VecchiaOrdering, MaxMinEqualsTheDefinitionOnRandomPointsAndOnALatticeWithRepeats) {
  for (const Eigen::MatrixXd& X : {random_points(300, 71), lattice_with_repeats()})
    EXPECT_EQ(maxmin_order(X), brute_maxmin(X)) << X.rows() << " points";
}

TEST(VecchiaOrdering, ConditioningSetsAreTheNearestEarlierPoints) {
  // Beyond the scan threshold (256 points), so the prefix trees are used.
  for (const Eigen::MatrixXd& X0 : {random_points(1500, 81), lattice_with_repeats()}) {
    for (const bool random : {false, true}) {
      const auto order = random ? random_permutation(X0.rows(), 3) : maxmin_order(X0);
      const Eigen::MatrixXd Xo = select_rows(X0, order);
      for (const int m : {1, 7, 30}) {
        const ConditioningSets sets = nearest_earlier(Xo, m);
        ASSERT_EQ(sets.size(), Xo.rows());
        for (Eigen::Index i = 0; i < Xo.rows(); ++i) {
          std::vector<std::pair<double, int>> all;
          for (Eigen::Index j = 0; j < i; ++j) all.emplace_back((Xo.row(i) - Xo.row(j)).squaredNorm(), static_cast<int>(j));
          std::sort(all.begin(), all.end());
          all.resize(std::min<std::size_t>(all.size(), static_cast<std::size_t>(m)));
          std::vector<int> want;
          for (const auto& a : all) want.push_back(a.second);
          std::sort(want.begin(), want.end());
          const std::vector<int> got(sets.of(i), sets.of(i) + sets.count(i));
          ASSERT_EQ(got, want) << "point " << i << " m " << m << (random ? " random" : " maxmin");
        }
      }
    }
  }
}

// Which points take the table is lattice_test.cpp's (coarsest_lattice).
TEST(VecchiaLattice, OffsetTableHoldsTheKernelAtWholeSteps) {
  const OffsetTable t(*make_kernel("matern_add"), 2.0, 3, true);
  EXPECT_TRUE(t.contains(-3, 3));
  EXPECT_FALSE(t.contains(4, 0));
  double grad[4];
  const auto k = make_kernel("matern_add");
  EXPECT_EQ(t.at(2, -1)[0], k->value_grad(Point(4.0, -2.0), Point(0.0, 0.0), grad));
  EXPECT_EQ(t.at(2, -1)[3], grad[2]);
  EXPECT_THROW(OffsetTable(*make_kernel("nn"), 1.0, 2, false), std::invalid_argument);
}

TEST(Vecchia, ThirtyNeighboursAreWithinHalfAPercentOfTheExactNlmlAndOnePercentOfItsRmse) {
  const Eigen::MatrixXd X = random_points(2000, 91);
  const Eigen::VectorXd y = step_field(X, 92, 0.02);
  Eigen::MatrixXd grid(50 * 50, 2);
  for (int r = 0; r < 50; ++r)
    for (int c = 0; c < 50; ++c) grid.row(r * 50 + c) << 1.0 + 2.0 * c, 1.0 + 2.0 * r;
  const Eigen::VectorXd truth = step_field(grid, 92, 0.0);
  GaussianProcess exact(make_kernel("matern3"), std::log(0.02));
  exact.fit(X, y);
  VecchiaGp v(make_kernel("matern3"), std::log(0.02), with(30));
  v.fit(X, y);
  EXPECT_LT(std::abs(v.nlml() - exact.nlml()), 0.005 * std::abs(exact.nlml()));
  const auto rmse = [&](const Eigen::VectorXd& p) { return std::sqrt((p - truth).squaredNorm() / truth.size()); };
  const double re = rmse(exact.predict(grid, false).mean), rv = rmse(v.predict(grid, false).mean);
  EXPECT_LT(std::abs(rv - re), 0.01 * re) << "exact " << re << " vecchia " << rv;
}

TEST(Vecchia, ResultsDoNotDependOnTheThreadCount) {
  const Eigen::MatrixXd X = random_points(3000, 101);
  const Eigen::VectorXd y = step_field(X, 102);
  const Eigen::MatrixXd Xs = random_points(500, 103);
  double nlml[2];
  Eigen::VectorXd grad[2], mean[2];
  for (const int t : {1, 2}) {
    set_threads(t);
    VecchiaGp v(make_kernel("matern_add"), std::log(0.1), with(20));
    v.fit(X, y);
    nlml[t - 1] = v.nlml();
    grad[t - 1] = v.nlml_gradient();
    mean[t - 1] = v.predict(Xs, false).mean;
  }
  set_threads(0);
  EXPECT_EQ(nlml[0], nlml[1]);
  EXPECT_EQ(grad[0], grad[1]);
  EXPECT_EQ(mean[0], mean[1]);
}

TEST(Vecchia, HyperparameterFitLowersItsNlmlAndIsDeterministic) {
  const Eigen::MatrixXd X = random_points(800, 111);
  const Eigen::VectorXd y = step_field(X, 112);
  const VecchiaGp v(make_kernel("matern5"), std::log(0.1), with(15));
  const FitResult a = fit_hyperparameters(v, X, y), b = fit_hyperparameters(v, X, y);
  EXPECT_LT(a.nlml, a.start_nlml - 1.0);
  EXPECT_GT(a.evaluations, 2);
  EXPECT_EQ(a.hyper, b.hyper);
  EXPECT_EQ(a.nlml, b.nlml);
  VecchiaGp at(v);
  at.set_hyper(a.hyper);
  at.fit(X, y);
  // The fit reports the model's own NLML (up to the round-off between a
  // kernel's value-only and value-and-gradient columns).
  EXPECT_NEAR(at.nlml(), a.nlml, 1e-12 * std::abs(a.nlml));
}

// Kernels compared on one survey share the ordering and conditioning sets:
// the model so made is the one a fit with that kernel gives, bit for bit.
TEST(Vecchia, AnotherKernelOnTheSameStructureEqualsItsOwnFit) {
  VecchiaOptions o;
  o.neighbours = 12;
  for (const Eigen::MatrixXd& X : {random_points(400, 61), metre_lattice(400)}) {
    const Eigen::VectorXd y = step_field(X, 62);
    VecchiaGp first(make_kernel("nn"), std::log(0.1), o);  // not stationary: builds no lattice
    first.fit(X, y);
    for (const auto& name : kernel_names()) {
      const VecchiaGp shared = first.with_kernel(make_kernel(name), std::log(0.2));
      VecchiaGp own(make_kernel(name), std::log(0.2), o);
      own.fit(X, y);
      EXPECT_EQ(shared.nlml(), own.nlml()) << name;
      EXPECT_EQ(shared.nlml_gradient(), own.nlml_gradient()) << name;
      const Eigen::MatrixXd Xs = random_points(30, 63);
      EXPECT_EQ(shared.predict(Xs).mean, own.predict(Xs).mean) << name;
      EXPECT_EQ(shared.order(), own.order()) << name;
    }
  }
  EXPECT_THROW(VecchiaGp(make_kernel("se"), 0.0, o).with_kernel(make_kernel("nn"), 0.0), std::logic_error);
}

// A fit starts its optimiser at the point fit() conditioned on, without
// conditioning again: the NLML fit() computed (a pass without gradients) must
// be the one the pass with gradients gives, bit for bit.
TEST(Vecchia, TheNlmlOfAFitIsTheNlmlOfTheGradientPass) {
  VecchiaOptions o;
  o.neighbours = 10;
  for (const Eigen::MatrixXd& X : {random_points(300, 64), metre_lattice(300)}) {
    const Eigen::VectorXd y = step_field(X, 65);
    for (const auto& name : kernel_names()) {
      VecchiaGp v(make_kernel(name), std::log(0.1), o);
      v.fit(X, y);
      Eigen::VectorXd g;
      const double start = v.nlml_and_gradient(g);
      v.set_hyper(v.hyper());  // conditions again, gradient and NLML in one pass
      EXPECT_EQ(start, v.nlml()) << name;
      EXPECT_EQ(g, v.nlml_gradient()) << name;
    }
  }
}

TEST(Vecchia, ChoosesThroughTheInferenceOptions) {
  InferenceOptions o;
  o.method = parse_inference("vecchia");
  o.vecchia = with(12, parse_ordering("random"), 4);
  const auto model = make_regression(make_kernel("se"), std::log(0.1), o);
  EXPECT_EQ(model->inference(), "vecchia(m=12, random, seed 4)");
  const auto unfitted = model->unfitted_clone();  // what a fit starts from
  EXPECT_EQ(unfitted->inference(), model->inference());
  EXPECT_EQ(unfitted->hyper(), model->hyper());
  EXPECT_FALSE(unfitted->fitted());
  EXPECT_EQ(make_regression(make_kernel("se"), std::log(0.1), {})->inference(), "exact");
}

TEST(Vecchia, BadInputIsRefusedWithAClearError) {
  EXPECT_THROW(VecchiaGp(make_kernel("se"), 0.0, with(0)), std::invalid_argument);
  EXPECT_THROW(parse_inference("laplace"), std::invalid_argument);
  EXPECT_THROW(parse_ordering("morton"), std::invalid_argument);
  VecchiaGp v(make_kernel("se"), std::log(0.1), with(5));
  EXPECT_THROW(v.nlml(), std::logic_error);
  EXPECT_THROW(v.predict(random_points(3, 1)), std::logic_error);
  EXPECT_THROW(v.fit(Eigen::MatrixXd(0, 2), Eigen::VectorXd(0)), std::invalid_argument);
  EXPECT_THROW(v.fit(random_points(4, 1), Eigen::VectorXd::Zero(3)), std::invalid_argument);
  Eigen::MatrixXd bad = random_points(4, 1);
  bad(2, 1) = std::nan("");
  EXPECT_THROW(v.fit(bad, Eigen::VectorXd::Zero(4)), std::invalid_argument);
  EXPECT_THROW(v.set_hyper(Eigen::VectorXd::Zero(7)), std::invalid_argument);
  EXPECT_THROW(v.conditioning_sets(), std::logic_error);
}

TEST(Vecchia, SingularBlocksGetTheExactGpsJitterEscalation) {
  // Two copies of each point and next to no noise: a copy conditioned on its
  // twin alone (m = 1) has a pivot of exactly 0 without jitter.
  Eigen::MatrixXd twice(20, 2);
  twice << random_points(10, 2), random_points(10, 2);
  const Eigen::VectorXd y = step_field(twice, 3);
  VecchiaGp v(make_kernel("se"), -40.0, with(1));
  v.fit(twice, y);
  EXPECT_GT(v.jitter(), 0.0);
  EXPECT_LE(v.jitter(), 1e-4 * (1.0 + 1e-12));
  EXPECT_TRUE(std::isfinite(v.nlml()));
  EXPECT_TRUE(v.nlml_gradient().allFinite());
  VecchiaGp clean(make_kernel("se"), std::log(0.1), with(1));
  clean.fit(twice, y);
  EXPECT_EQ(clean.jitter(), 0.0);
}

}  // namespace
}  // namespace safepath::gp

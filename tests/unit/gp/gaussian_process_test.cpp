// Exact and local GP: NLML gradient against finite differences, the inverse,
// jitter escalation and its error, local prediction against brute force.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

#include "safepath/gp/exact/gaussian_process.hpp"
#include "safepath/gp/parallel.hpp"
#include "safepath/gp/registry.hpp"
#include "support/gp_test_support.hpp"

namespace safepath::gp {
namespace {

using testing::random_points;
using testing::step_field;

class EveryGpKernel : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryGpKernel, NlmlGradientMatchesCentralDifferences) {
  const Eigen::MatrixXd X = random_points(60, 21);
  const Eigen::VectorXd y = step_field(X, 22);
  GaussianProcess gp(make_kernel(GetParam()), std::log(0.1));
  const Eigen::VectorXd base = gp.hyper();
  std::mt19937_64 rng(23);
  for (int s = 0; s < 4; ++s) {
    Eigen::VectorXd h = base;
    if (s > 0)
      for (Eigen::Index i = 0; i < h.size(); ++i) h[i] += 2.0 * (static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5);
    gp.set_hyper(h);
    gp.fit(X, y);
    testing::expect_gradient_matches_central_differences(gp, h, GetParam());
  }
}

TEST_P(EveryGpKernel, LocalPredictionWithAllNeighboursIsTheExactGp) {
  const Eigen::MatrixXd X = random_points(50, 31);
  const Eigen::VectorXd y = step_field(X, 32);
  const Eigen::MatrixXd Xs = random_points(40, 33);
  GaussianProcess exact(make_kernel(GetParam()), std::log(0.1));
  exact.fit(X, y);
  GaussianProcess local = exact;
  local.set_local_neighbours(50);
  const Prediction a = exact.predict(Xs), b = local.predict(Xs);
  EXPECT_LT((a.mean - b.mean).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((a.var_latent - b.var_latent).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((a.var_noisy - b.var_noisy).cwiseAbs().maxCoeff(), 1e-9);
  local.set_local_neighbours(500);  // more than n: all of them
  EXPECT_LT((a.mean - local.predict(Xs).mean).cwiseAbs().maxCoeff(), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryGpKernel, ::testing::ValuesIn(testing::kernel_specs_under_test()),
                         [](const auto& info) { return testing::spec_test_name(info.param); });

TEST(LocalGp, EachQueryIsAnExactGpOnItsTenNearestObservations) {
  const Eigen::MatrixXd X = random_points(80, 41);
  const Eigen::VectorXd y = step_field(X, 42);
  const Eigen::MatrixXd Xs = random_points(12, 43);
  GaussianProcess local(make_kernel("nn"), std::log(0.1));
  local.set_local_neighbours(10);
  local.fit(X, y);
  const Prediction p = local.predict(Xs);
  for (Eigen::Index q = 0; q < Xs.rows(); ++q) {
    // Brute-force nearest ten.
    std::vector<Eigen::Index> order(static_cast<std::size_t>(X.rows()));
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
      return (X.row(a) - Xs.row(q)).squaredNorm() < (X.row(b) - Xs.row(q)).squaredNorm();
    });
    order.resize(10);
    Eigen::MatrixXd Xn(10, 2);
    Eigen::VectorXd yn(10);
    for (int i = 0; i < 10; ++i) {
      Xn.row(i) = X.row(order[static_cast<std::size_t>(i)]);
      yn[i] = y[order[static_cast<std::size_t>(i)]];
    }
    GaussianProcess small(make_kernel("nn"), std::log(0.1));
    small.fit(Xn, yn);
    const Prediction e = small.predict(Xs.row(q));
    EXPECT_NEAR(p.mean[q], e.mean[0], 1e-10);
    EXPECT_NEAR(p.var_latent[q], e.var_latent[0], 1e-10);
  }
  // And it is a different (local) answer from the exact GP.
  GaussianProcess exact(make_kernel("nn"), std::log(0.1));
  exact.fit(X, y);
  EXPECT_GT((exact.predict(Xs).mean - p.mean).cwiseAbs().maxCoeff(), 1e-4);
}

// Neighbouring queries on a fine grid mostly share their ten neighbours, and a
// query whose neighbours are the previous query's reuses its factor: that must
// be what a fresh local GP gives, bit for bit, where the neighbours change too.
TEST(LocalGp, QueriesSharingNeighboursGiveWhatEachQueryAloneGives) {
  Eigen::MatrixXd X(64, 2);  // a 5 m lattice of bins, as the survey's
  for (int i = 0; i < 64; ++i) X.row(i) << 2.5 + 5.0 * (i % 8), 2.5 + 5.0 * (i / 8);
  const Eigen::VectorXd y = step_field(X, 44);
  Eigen::MatrixXd Xs(400, 2);  // a 2.1 m grid of queries, several a bin, over the lattice and past its edge
  for (int i = 0; i < 400; ++i) Xs.row(i) << 0.5 + 2.1 * (i % 20), 0.5 + 2.1 * (i / 20);
  for (const char* spec : {"nn", "matern3"}) {
    GaussianProcess gp(make_kernel(spec), std::log(0.1));
    gp.set_local_neighbours(10);
    gp.fit(X, y);
    const Prediction all = gp.predict(Xs);
    for (Eigen::Index q = 0; q < Xs.rows(); ++q) {
      const Prediction one = gp.predict(Xs.row(q));
      ASSERT_EQ(all.mean[q], one.mean[0]) << spec << " query " << q;
      ASSERT_EQ(all.var_latent[q], one.var_latent[0]) << spec << " query " << q;
    }
  }
}

TEST(Cholesky, BlockedFactorEqualsEigensAndSolves) {
  for (Eigen::Index n : {1, 7, 128, 129, 300}) {  // around the 128 panel width
    const Eigen::MatrixXd X = random_points(n, 50 + static_cast<std::uint64_t>(n));
    Eigen::MatrixXd Ky = make_kernel("matern5")->K(X);
    Ky.diagonal().array() += 0.01;
    CholeskyFactor f;
    ASSERT_TRUE(f.compute(Ky)) << n;
    const Eigen::LLT<Eigen::MatrixXd> ref(Ky);
    const Eigen::MatrixXd L = f.matrixL();
    const Eigen::MatrixXd Lref = ref.matrixL();
    EXPECT_LT((L - Lref).cwiseAbs().maxCoeff(), 1e-12) << n;
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
    EXPECT_LT((Ky * f.solve(b) - b).cwiseAbs().maxCoeff(), 1e-9) << n;
    EXPECT_NEAR(f.log_det(), 2.0 * Lref.diagonal().array().log().sum(), 1e-10 * n);
  }
  // Indefinite and non-finite matrices are refused.
  CholeskyFactor f;
  EXPECT_FALSE(f.compute(Eigen::Matrix2d(Eigen::Vector2d(1.0, -1.0).asDiagonal())));
  Eigen::MatrixXd big = Eigen::MatrixXd::Identity(200, 200);
  big(150, 150) = -1.0;  // fails in the second panel
  EXPECT_FALSE(f.compute(big));
  big(150, 150) = NAN;
  EXPECT_FALSE(f.compute(big));
}

TEST(ExactGp, InverseFromFactorIsTheInverse) {
  const Eigen::MatrixXd X = random_points(150, 51);  // > one 64-column block
  Eigen::MatrixXd Ky = make_kernel("matern5")->K(X);
  Ky.diagonal().array() += 0.01;
  CholeskyFactor f;
  ASSERT_TRUE(f.compute(Ky));
  const Eigen::MatrixXd inv = inverse_from_factor_lower(f);
  const Eigen::MatrixXd ref = Eigen::LLT<Eigen::MatrixXd>(Ky).solve(Eigen::MatrixXd::Identity(150, 150));
  EXPECT_LT((inv.triangularView<Eigen::Lower>().toDenseMatrix() - ref.triangularView<Eigen::Lower>().toDenseMatrix())
                .cwiseAbs()
                .maxCoeff(),
            1e-9 * ref.cwiseAbs().maxCoeff());
}

// LAPACK's parallel factorisation blocks its work by the thread count, so a
// rerun at the same count is bit-identical, and another count agrees to
// round-off only.
TEST(ExactGp, ResultsAreBitIdenticalAtAFixedThreadCount) {
  const Eigen::MatrixXd X = random_points(300, 55);  // past the LAPACK threshold
  const Eigen::VectorXd y = step_field(X, 56);
  const Eigen::MatrixXd Xs = random_points(600, 57);
  auto run = [&](int threads) {
    set_threads(threads);
    GaussianProcess gp(make_kernel("matern_add"), std::log(0.1));
    gp.fit(X, y);
    const Prediction p = gp.predict(Xs);
    return std::make_tuple(gp.nlml(), gp.nlml_gradient(), p.mean, p.var_latent);
  };
  for (const int threads : {1, 2, 3}) {
    const auto first = run(threads), again = run(threads);
    EXPECT_EQ(std::get<0>(first), std::get<0>(again)) << threads << " threads";
    EXPECT_EQ(std::get<1>(first), std::get<1>(again)) << threads << " threads";
    EXPECT_EQ(std::get<2>(first), std::get<2>(again)) << threads << " threads";
    EXPECT_EQ(std::get<3>(first), std::get<3>(again)) << threads << " threads";
  }
  const auto one = run(1), three = run(3);
  set_threads(0);
  EXPECT_NEAR(std::get<0>(one), std::get<0>(three), 1e-12 * std::abs(std::get<0>(one)));
  EXPECT_LT(testing::max_rel_diff(std::get<1>(one), std::get<1>(three)), 1e-10);
  EXPECT_LT((std::get<2>(one) - std::get<2>(three)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((std::get<3>(one) - std::get<3>(three)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ExactGp, NoisyVarianceIsLatentPlusNoiseAndVarianceShrinksAtData) {
  const Eigen::MatrixXd X = random_points(40, 61);
  const Eigen::VectorXd y = step_field(X, 62);
  GaussianProcess gp(make_kernel("matern3"), std::log(0.2));
  gp.fit(X, y);
  const Prediction at_data = gp.predict(X);
  EXPECT_LT((at_data.var_noisy - at_data.var_latent).array().abs().maxCoeff() - 0.04, 1e-12);
  const Prediction far = gp.predict(Eigen::RowVector2d(1e4, 1e4));
  EXPECT_NEAR(far.var_latent[0], 1.0, 1e-12);  // prior variance sf^2 = 1 far away
  EXPECT_NEAR(far.mean[0], 0.0, 1e-12);
  EXPECT_LT(at_data.var_latent.maxCoeff(), 1.0);
}

TEST(ExactGp, CopiesAreIndependentAndSetHyperRefits) {
  const Eigen::MatrixXd X = random_points(30, 71);
  const Eigen::VectorXd y = step_field(X, 72);
  GaussianProcess a(make_kernel("se"), std::log(0.1));
  a.fit(X, y);
  GaussianProcess b = a;
  Eigen::VectorXd h = a.hyper();
  h[0] += 0.5;
  b.set_hyper(h);
  EXPECT_NE(a.nlml(), b.nlml());
  GaussianProcess c(make_kernel("se"), std::log(0.1));
  c.set_hyper(h);
  c.fit(X, y);
  EXPECT_DOUBLE_EQ(b.nlml(), c.nlml());
  EXPECT_EQ(a.hyper_names().back(), "log_sn");
}

// What a hyperparameter fit starts from: the settings without the data.
TEST(ExactGp, AnUnfittedCloneKeepsKernelHyperparametersAndLocalPrediction) {
  const Eigen::MatrixXd X = random_points(40, 73);
  const Eigen::VectorXd y = step_field(X, 74);
  GaussianProcess a(make_kernel("nn"), std::log(0.2));
  a.set_local_neighbours(10);
  Eigen::VectorXd h = a.hyper();
  h[0] += 0.3;
  a.set_hyper(h);
  a.fit(X, y);
  const std::unique_ptr<Regression> b = a.unfitted_clone();
  EXPECT_FALSE(b->fitted());
  EXPECT_EQ(b->size(), 0);
  EXPECT_EQ(b->hyper(), a.hyper());
  EXPECT_EQ(dynamic_cast<const GaussianProcess&>(*b).local_neighbours(), 10);
  b->fit(X, y);
  EXPECT_EQ(b->nlml(), a.nlml());
  const Eigen::MatrixXd Xs = random_points(25, 75);
  EXPECT_EQ(b->predict(Xs).mean, a.predict(Xs).mean);
  EXPECT_TRUE(a.fitted());  // the original is untouched
}

TEST(ExactGp, NearlySingularMatrixIsRescuedByJitter) {
  // Duplicate inputs with almost no noise: plain Cholesky fails, jitter saves it.
  Eigen::MatrixXd X = random_points(20, 81);
  X.bottomRows(10) = X.topRows(10);
  const Eigen::VectorXd y = step_field(X, 82, 0.0);
  GaussianProcess gp(make_kernel("se"), -30.0);
  gp.fit(X, y);
  EXPECT_GT(gp.jitter(), 0.0);
  EXPECT_LE(gp.jitter(), 1e-4 * 1.0 + 1e-12);
  EXPECT_TRUE(std::isfinite(gp.nlml()));
}

// Not a covariance at all: -|x - z| has a zero diagonal and is indefinite.
class NegativeDistance final : public LeafKernel {
 public:
  NegativeDistance() : LeafKernel("negdist", {}, Eigen::VectorXd(0)) {}
  std::unique_ptr<Kernel> clone() const override { return std::make_unique<NegativeDistance>(*this); }
  double value(const Point& x, const Point& z) const override { return -(x - z).norm(); }
  double value_grad(const Point& x, const Point& z, double*) const override { return value(x, z); }
};

TEST(ExactGp, CholeskyFailureIsAClearOneLineError) {
  const Eigen::MatrixXd X = random_points(10, 91);
  GaussianProcess gp(std::make_unique<NegativeDistance>(), std::log(0.01));
  try {
    gp.fit(X, step_field(X, 92));
    FAIL() << "no error";
  } catch (const CholeskyError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("Cholesky"), std::string::npos) << msg;
    EXPECT_NE(msg.find("negdist"), std::string::npos) << msg;
    EXPECT_NE(msg.find("n = 10"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
  EXPECT_FALSE(gp.fitted());
  EXPECT_THROW(gp.nlml(), std::logic_error);
  // Non-finite covariance (sf^2 overflows) is reported too.
  GaussianProcess huge(make_kernel("se"), 0.0);
  huge.set_hyper(Eigen::Vector3d(1.0, 400.0, 0.0));
  try {
    huge.fit(X, step_field(X, 92));
    FAIL() << "no error";
  } catch (const CholeskyError& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
  }
}

// Finiteness is checked only once a factorisation fails: one non-finite pair
// of entries, anywhere, on LAPACK's path (n >= 64) and on Eigen's, must still
// fail with the non-finite message, not be factorised or jittered.
TEST(Cholesky, ANonFiniteEntryAnywhereIsReportedAsSuch) {
  for (const Eigen::Index n : {Eigen::Index{10}, Eigen::Index{40}, Eigen::Index{200}}) {  // Eigen unblocked, blocked; LAPACK
    const Eigen::MatrixXd K = make_kernel("se")->K(random_points(n, 93)) + 0.01 * Eigen::MatrixXd::Identity(n, n);
    for (const double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
      for (const auto& [i, j] : {std::pair<Eigen::Index, Eigen::Index>{n - 1, 0}, {n / 2, n / 2 - 1}, {3, 2}}) {
        CholeskyFactor f;
        f.prepare(n) = K;
        f.prepare(n)(i, j) = f.prepare(n)(j, i) = bad;
        try {
          f.factorize("test");
          FAIL() << "n = " << n << ", (" << i << ", " << j << ") = " << bad << " was factorised";
        } catch (const CholeskyError& e) {
          EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
        }
      }
      CholeskyFactor f;
      f.prepare(n) = K;
      f.prepare(n)(n - 1, n - 1) = bad;
      EXPECT_THROW(f.factorize("test"), CholeskyError) << "diagonal " << bad;
    }
  }
}

TEST(ExactGp, BadInputsAreRejected) {
  GaussianProcess gp(make_kernel("se"), 0.0);
  EXPECT_THROW(gp.predict(Eigen::MatrixXd::Zero(2, 2)), std::logic_error);
  EXPECT_THROW(gp.fit(Eigen::MatrixXd::Zero(3, 2), Eigen::VectorXd::Zero(2)), std::invalid_argument);
  EXPECT_THROW(gp.fit(Eigen::MatrixXd::Zero(3, 3), Eigen::VectorXd::Zero(3)), std::invalid_argument);
  EXPECT_THROW(gp.fit(Eigen::MatrixXd::Zero(0, 2), Eigen::VectorXd::Zero(0)), std::invalid_argument);
  EXPECT_THROW(gp.set_hyper(Eigen::VectorXd::Zero(2)), std::invalid_argument);
  EXPECT_THROW(gp.set_local_neighbours(-1), std::invalid_argument);
  EXPECT_THROW(GaussianProcess(make_kernel("se"), NAN), std::invalid_argument);
  gp.fit(random_points(5, 1), Eigen::VectorXd::Zero(5));
  EXPECT_THROW(gp.predict(Eigen::MatrixXd::Zero(2, 3)), std::invalid_argument);
}

}  // namespace
}  // namespace safepath::gp

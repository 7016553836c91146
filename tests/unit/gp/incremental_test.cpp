// Incremental conditioning: extending the Cholesky factor by new rows gives
// the GP a refactorisation would (to round-off), with and without jitter,
// across the LAPACK threshold; and the survey-time model that relies on it
// records the same RMSE curve as one that refactorises every turn.
#include <gtest/gtest.h>

#include <cmath>

#include "safepath/gp/linalg/cholesky.hpp"
#include "safepath/gp/exact/gaussian_process.hpp"
#include "safepath/gp/fit/survey_model.hpp"
#include "safepath/gp/fit/hyper_fit.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/scenario/scenario.hpp"
#include "safepath/gp/fit/surveyed_gp.hpp"
#include "support/gp_test_support.hpp"

namespace safepath::gp {
namespace {

using testing::max_rel_diff;
using testing::random_points;
using testing::step_field;

void expect_same_gp(const GaussianProcess& a, const GaussianProcess& b, const Eigen::MatrixXd& Xs) {
  EXPECT_NEAR(a.nlml(), b.nlml(), 1e-10 * std::abs(b.nlml()));
  EXPECT_LT(max_rel_diff(a.nlml_gradient(), b.nlml_gradient()), 1e-8);
  const Prediction pa = a.predict(Xs), pb = b.predict(Xs);
  EXPECT_LT((pa.mean - pb.mean).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT((pa.var_latent - pb.var_latent).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(CholeskyExtend, GrowsTheFactorOfTheBorderedMatrix) {
  for (const Eigen::Index n0 : {0, 5, 70, 150}) {   // empty, Eigen-sized, LAPACK-sized
    for (const Eigen::Index k : {1, 13, 80}) {
      const Eigen::MatrixXd X = random_points(n0 + k, static_cast<std::uint64_t>(n0 * 100 + k));
      Eigen::MatrixXd A = make_kernel("matern5")->K(X);
      A.diagonal().array() += 0.01;
      CholeskyFactor grown;
      ASSERT_TRUE(grown.compute(A.topLeftCorner(n0, n0)));
      ASSERT_TRUE(grown.extend(A.topRightCorner(n0, k), A.bottomRightCorner(k, k)));
      CholeskyFactor whole;
      ASSERT_TRUE(whole.compute(A));
      const Eigen::MatrixXd Lg = grown.matrixL(), Lw = whole.matrixL();
      EXPECT_LT((Lg - Lw).cwiseAbs().maxCoeff(), 1e-12) << "n0 " << n0 << " k " << k;
      EXPECT_LT((Lg * Lg.transpose() - A).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

TEST(CholeskyExtend, RefusesANonPositiveDefiniteBorderAndKeepsTheFactor) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(3, 3);
  CholeskyFactor f;
  ASSERT_TRUE(f.compute(A));
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(3, 1);
  B(0, 0) = 2.0;  // [I b; b' 1] with |b| > 1 is indefinite
  EXPECT_FALSE(f.extend(B, Eigen::MatrixXd::Identity(1, 1)));
  EXPECT_EQ(f.size(), 3);
  EXPECT_EQ(Eigen::MatrixXd(f.matrixL()), Eigen::MatrixXd::Identity(3, 3));
  EXPECT_THROW(f.extend(Eigen::MatrixXd::Zero(2, 1), Eigen::MatrixXd::Identity(1, 1)), std::invalid_argument);
}

TEST(IncrementalGp, AddingRowsEqualsAFreshFit) {
  const Eigen::MatrixXd X = random_points(400, 71);
  const Eigen::VectorXd y = step_field(X, 72);
  const Eigen::MatrixXd Xs = random_points(50, 73);
  for (const char* kernel : {"matern_add", "nn", "se"}) {
    GaussianProcess grown(make_kernel(kernel), std::log(0.1));
    grown.fit(X.topRows(250), y.head(250));
    EXPECT_FALSE(grown.last_fit_extended());
    grown.fit(X.topRows(320), y.head(320));
    EXPECT_TRUE(grown.last_fit_extended()) << kernel;
    grown.fit(X, y);
    EXPECT_TRUE(grown.last_fit_extended()) << kernel;
    GaussianProcess fresh(make_kernel(kernel), std::log(0.1));
    fresh.fit(X, y);
    expect_same_gp(grown, fresh, Xs);
  }
}

TEST(IncrementalGp, NewTargetsOnTheSamePointsReuseTheFactor) {
  const Eigen::MatrixXd X = random_points(200, 74);
  const Eigen::VectorXd y1 = step_field(X, 75), y2 = step_field(X, 76);
  GaussianProcess gp(make_kernel("matern3"), std::log(0.1));
  gp.fit(X, y1);
  gp.fit(X, y2);
  EXPECT_TRUE(gp.last_fit_extended());
  GaussianProcess fresh(make_kernel("matern3"), std::log(0.1));
  fresh.fit(X, y2);
  expect_same_gp(gp, fresh, random_points(20, 77));
}

TEST(IncrementalGp, OtherRowsOrHyperparametersRefactorise) {
  const Eigen::MatrixXd X = random_points(120, 78);
  const Eigen::VectorXd y = step_field(X, 79);
  GaussianProcess gp(make_kernel("se"), std::log(0.1));
  gp.fit(X.topRows(100), y.head(100));
  Eigen::MatrixXd moved = X;
  moved(3, 0) += 1.0;  // an earlier row changed: not an extension
  gp.fit(moved, y);
  EXPECT_FALSE(gp.last_fit_extended());
  GaussianProcess fresh(make_kernel("se"), std::log(0.1));
  fresh.fit(moved, y);
  EXPECT_EQ(gp.nlml(), fresh.nlml());
  gp.forget_data();
  EXPECT_FALSE(gp.fitted());
  gp.set_hyper(gp.hyper().array() + 0.1);  // unfitted: nothing to refactorise
  gp.fit(X, y);
  EXPECT_FALSE(gp.last_fit_extended());
}

TEST(IncrementalGp, KeepsTheJitterOfAnIllConditionedFactor) {
  // Repeated points at almost no noise need jitter; the added rows carry it too.
  Eigen::MatrixXd X = random_points(50, 80);
  X.middleRows(20, 10) = X.topRows(10);
  const Eigen::VectorXd y = step_field(X, 81, 0.0);
  GaussianProcess grown(make_kernel("se"), -30.0);
  grown.fit(X.topRows(30), y.head(30));
  ASSERT_GT(grown.jitter(), 0.0);
  grown.fit(X, y);
  GaussianProcess fresh(make_kernel("se"), -30.0);
  fresh.fit(X, y);
  EXPECT_TRUE(grown.last_fit_extended());
  EXPECT_EQ(grown.jitter(), fresh.jitter());
  EXPECT_LT((grown.predict(X, false).mean - fresh.predict(X, false).mean).cwiseAbs().maxCoeff(), 1e-6);
}

// The kernel study's RMSE curve: incremental conditioning between refits
// against refactorising every turn, on a scenario's survey.
TEST(IncrementalGp, SlowSurveyRmseCurveEqualsRefactorisingEveryTurn) {
  const scenario::Scenario sc = scenario::load_scenario("b", SAFEPATH_SCENARIO_DIR);
  const GridGeometry grid = gp::grid_of(sc.truth);
  const Eigen::Map<const Eigen::VectorXd> truth(sc.truth.values().data(), static_cast<Eigen::Index>(sc.truth.size()));
  for (const char* kernel : {"matern_add", "nn"}) {
    gp::SurveyedGp a(sc.truth, {}, 3, kernel), b(sc.truth, {}, 3, kernel);
    SurveyModelOptions reference;
    reference.seed = 3;
    reference.incremental = false;
    b.model = SurveyModel(kernel, reference);
    int extended = 0;
    for (int t = 1; t <= 10; ++t) {
      a.survey.advance();
      b.survey.advance();
      const survey::Observations oa = a.survey.observations(), ob = b.survey.observations();
      const TurnUpdate ua = a.model.update(t, oa.X, oa.y), ub = b.model.update(t, ob.X, ob.y);
      extended += dynamic_cast<const gp::GaussianProcess&>(a.model.regression()).last_fit_extended();
      EXPECT_FALSE(dynamic_cast<const gp::GaussianProcess&>(b.model.regression()).last_fit_extended());
      const double ra = std::sqrt((a.model.predict_grid_mean(grid) - truth).squaredNorm() / truth.size());
      const double rb = std::sqrt((b.model.predict_grid_mean(grid) - truth).squaredNorm() / truth.size());
      EXPECT_NEAR(ra, rb, 1e-9 * rb) << kernel << " turn " << t;
      EXPECT_NEAR(ua.nlml, ub.nlml, 1e-9 * std::abs(ub.nlml)) << kernel << " turn " << t;
      EXPECT_LT((ua.hyper - ub.hyper).cwiseAbs().maxCoeff(), 1e-9) << kernel << " turn " << t;
    }
    EXPECT_EQ(extended, 7) << kernel << ": turns 2, 3, 5, 6, 7, 9, 10 extend (1, 4, 8 refit)";
  }
}

// The local GP's grid mean keeps the cells whose neighbourhood did not change
// between calls; it must be, bit for bit, the full pass of predict(): over a
// survey (bins added, bins' values changing, refits), for new targets on the
// same points, for rows in another order and in a copy.
TEST(LocalGridMean, EqualsAFullPassBitForBitTurnAfterTurn) {
  const scenario::Scenario sc = scenario::load_scenario("b", SAFEPATH_SCENARIO_DIR);
  const GridGeometry grid = gp::grid_of(sc.truth);
  const Eigen::MatrixXd centres = grid.centers();
  gp::SurveyedGp a(sc.truth, {}, 3, "nn");
  int changed_targets = 0;
  Eigen::VectorXd last_y;
  for (int t = 1; t <= 9; ++t) {
    a.survey.advance();
    const survey::Observations obs = a.survey.observations();
    a.model.update(t, obs.X, obs.y);
    const auto& gp = dynamic_cast<const gp::GaussianProcess&>(a.model.regression());
    ASSERT_EQ(gp.local_neighbours(), 10);
    const Eigen::VectorXd mean = a.model.predict_grid_mean(grid);
    EXPECT_EQ(mean, gp.predict(centres, false).mean) << "turn " << t;
    if (t > 1 && obs.size() >= last_y.size())
      changed_targets += (obs.y.head(last_y.size()).array() != last_y.array()).count() > 0;
    last_y = obs.y;
  }
  // The turns checked above must include changed bin values, or the check of
  // neighbours' targets went untested.
  EXPECT_GT(changed_targets, 0) << "the survey never changed a bin's value: the test lost its point";

  const Eigen::MatrixXd X = random_points(300, 81);
  Eigen::VectorXd y = step_field(X, 82);
  GaussianProcess gp(make_kernel("nn"), std::log(0.1));
  gp.set_local_neighbours(10);
  gp.fit(X.topRows(250), y.head(250));
  const GridGeometry small{30, 20, 3.0, 0.0, 0.0};
  const Eigen::MatrixXd cells = small.centers();
  EXPECT_EQ(gp.predict_grid_mean(small), gp.predict(cells, false).mean);
  gp.fit(X, y);  // 50 rows added
  EXPECT_EQ(gp.predict_grid_mean(small), gp.predict(cells, false).mean);
  y[7] += 0.5;  // one target changed, no row added
  gp.fit(X, y);
  EXPECT_EQ(gp.predict_grid_mean(small), gp.predict(cells, false).mean);
  const GaussianProcess copy = gp;
  EXPECT_EQ(copy.predict_grid_mean(small), gp.predict_grid_mean(small));
  gp.fit(X.colwise().reverse(), y.reverse());  // other order: every cell again
  EXPECT_EQ(gp.predict_grid_mean(small), gp.predict(cells, false).mean);
}

// On a lattice distances tie everywhere, and a new point often lies exactly at
// a cell's farthest-neighbour distance: observations at the cell centres,
// added a few at a time in a seeded order, then fewer neighbours.
TEST(LocalGridMean, EqualsAFullPassWhereDistancesTie) {
  const GridGeometry grid{12, 10, 1.0, 0.0, 0.0};
  const Eigen::MatrixXd centres = grid.centers();
  const std::vector<Eigen::Index> order = random_permutation(centres.rows(), 84);
  const Eigen::MatrixXd X = select_rows(centres, order);
  const Eigen::VectorXd y = step_field(X, 85);
  GaussianProcess gp(make_kernel("nn"), std::log(0.1));
  gp.set_local_neighbours(10);
  for (Eigen::Index n = 3; n <= X.rows(); n += 7) {
    gp.fit(X.topRows(n), y.head(n));
    EXPECT_EQ(gp.predict_grid_mean(grid), gp.predict(centres, false).mean) << "n = " << n;
  }
  gp.set_local_neighbours(5);
  EXPECT_EQ(gp.predict_grid_mean(grid), gp.predict(centres, false).mean) << "k = 5";
}

}  // namespace
}  // namespace safepath::gp

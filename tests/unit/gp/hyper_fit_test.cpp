// Hyperparameter re-estimation: the +-200 % box on every update, the refit
// schedule, the seeded random half, and the survey-time SurveyModel sequence.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <set>
#include <stdexcept>

#include "safepath/gp/fit/survey_model.hpp"
#include "safepath/gp/fit/hyper_fit.hpp"
#include "safepath/gp/fit/refit_schedule.hpp"
#include "safepath/core/seeds.hpp"
#include "safepath/gp/registry.hpp"
#include "support/gp_test_support.hpp"

namespace safepath::gp {
namespace {

using testing::random_points;
using testing::step_field;

TEST(RefitSchedule, EveryFourthTurnFiresAfterTurnOneAndEveryMultipleOfFour) {
  const EveryFourthTurn s;
  std::vector<int> fired;
  for (int t = 0; t <= 40; ++t)
    if (s.should_refit(t)) fired.push_back(t);
  EXPECT_EQ(fired, (std::vector<int>{1, 4, 8, 12, 16, 20, 24, 28, 32, 36, 40}));
  EXPECT_FALSE(NeverRefit().should_refit(4));
  EXPECT_TRUE(EveryTurn().should_refit(3));
}

TEST(RandomHalf, IsASeededSortedHalfOfDistinctRows) {
  const auto a = random_half(101, 5);
  EXPECT_EQ(a.size(), 50u);
  EXPECT_TRUE(std::is_sorted(a.begin(), a.end()));
  EXPECT_EQ(std::set<Eigen::Index>(a.begin(), a.end()).size(), a.size());
  EXPECT_GE(a.front(), 0);
  EXPECT_LT(a.back(), 101);
  EXPECT_EQ(a, random_half(101, 5));
  EXPECT_NE(a, random_half(101, 6));
  EXPECT_EQ(random_half(1, 3).size(), 1u);
  EXPECT_TRUE(random_half(0, 3).empty());
  // Roughly uniform: each row is picked about half the time over many seeds.
  std::vector<int> count(20, 0);
  for (std::uint64_t s = 0; s < 2000; ++s)
    for (auto i : random_half(20, s)) ++count[static_cast<std::size_t>(i)];
  for (int c : count) EXPECT_NEAR(c, 1000, 120);
}

TEST(RandomSubset, IsThePermutationsSortedPrefixSoSubsetsOfOneSeedNest) {
  const auto half = random_half(1000, 9);
  EXPECT_EQ(random_subset(1000, 500, 9), half);
  const auto small = random_subset(1000, 64, 9);
  EXPECT_EQ(small.size(), 64u);
  EXPECT_TRUE(std::is_sorted(small.begin(), small.end()));
  EXPECT_TRUE(std::includes(half.begin(), half.end(), small.begin(), small.end()));
  EXPECT_NE(small, random_subset(1000, 64, 10));
  EXPECT_TRUE(random_subset(5, 0, 1).empty());
  EXPECT_THROW(random_subset(5, 6, 1), std::invalid_argument);
  EXPECT_THROW(random_subset(5, -1, 1), std::invalid_argument);
}

TEST(HyperFit, BoxIsPlusMinusLogThree) {
  Eigen::VectorXd lo, hi;
  box_around(Eigen::Vector3d(std::log(10.0), 0.0, std::log(0.1)), 3.0, lo, hi);
  EXPECT_NEAR(std::exp(lo[0]), 10.0 / 3.0, 1e-12);
  EXPECT_NEAR(std::exp(hi[0]), 30.0, 1e-12);
  EXPECT_NEAR(std::exp(hi[2]), 0.3, 1e-12);
}

TEST(HyperFit, EveryUpdateStaysInsideTheBoxAndTheBoxBinds) {
  // Data whose likelihood wants far shorter length scales and less noise than
  // the start, so the box is hit; every refit must still stay inside it.
  const Eigen::MatrixXd X = random_points(200, 101);
  Eigen::VectorXd y = step_field(X, 102, 0.001);
  for (Eigen::Index i = 0; i < y.size(); ++i) y[i] += 0.3 * std::sin(X(i, 0) / 1.5);
  for (const std::string name : {"se", "matern_add", "nn"}) {
    SurveyModelOptions options;
    options.schedule = std::make_shared<EveryTurn>();
    SurveyModel model(name, options);
    Eigen::VectorXd previous = model.regression().hyper();
    bool bound_hit = false;
    for (int turn = 1; turn <= 4; ++turn) {
      const TurnUpdate u = model.update(turn, X, y);
      ASSERT_TRUE(u.refitted);
      const Eigen::VectorXd change = u.hyper - previous;
      EXPECT_LE(change.cwiseAbs().maxCoeff(), std::log(3.0) + 1e-12) << name << " turn " << turn;
      EXPECT_LE(u.fit.nlml, u.fit.start_nlml);
      bound_hit = bound_hit || change.cwiseAbs().maxCoeff() > std::log(3.0) - 1e-9;
      previous = u.hyper;
    }
    // (nn cannot follow the short wave at all, so its optimum may lie inside.)
    if (name != "nn") {
      EXPECT_TRUE(bound_hit) << name << ": test data did not exercise the box";
    }
  }
}

TEST(HyperFit, StopsAtTheEvaluationLimitWithTheBestPointSoFar) {
  const Eigen::MatrixXd X = random_points(80, 111);
  const Eigen::VectorXd y = step_field(X, 112);
  GaussianProcess gp(make_kernel("matern5"), std::log(0.1));
  FitOptions opt;
  opt.max_evaluations = 3;
  const FitResult r = fit_hyperparameters(gp, X, y, opt);
  EXPECT_EQ(r.stop, "evaluation limit");
  EXPECT_EQ(r.evaluations, 3);
  EXPECT_LT(r.nlml, r.start_nlml);
  GaussianProcess check(make_kernel("matern5"), 0.0);
  check.set_hyper(r.hyper);
  check.fit(X, y);
  EXPECT_DOUBLE_EQ(check.nlml(), r.nlml);
  EXPECT_FALSE(gp.fitted());  // the model passed in is untouched
}

// SE with its length-scale derivative negated: the solver's first direction
// goes uphill and LBFGSpp throws from its line search.
class WrongGradientSe final : public LeafKernel {
 public:
  WrongGradientSe() : LeafKernel("wrong_se", {"log_ell"}, Eigen::VectorXd::Constant(1, std::log(10.0))) {}
  std::unique_ptr<Kernel> clone() const override { return std::make_unique<WrongGradientSe>(*this); }
  double value(const Point& x, const Point& z) const override {
    return std::exp(-0.5 * (x - z).squaredNorm() * std::exp(-2.0 * hyp()[0]));
  }
  double value_grad(const Point& x, const Point& z, double* grad) const override {
    const double s = (x - z).squaredNorm() * std::exp(-2.0 * hyp()[0]);
    grad[0] = -std::exp(-0.5 * s) * s;
    return std::exp(-0.5 * s);
  }
};

TEST(HyperFit, SolverExceptionsKeepTheBestPointFound) {
  const Eigen::MatrixXd X = random_points(60, 141);
  const Eigen::VectorXd y = step_field(X, 142);
  GaussianProcess gp(std::make_unique<WrongGradientSe>(), std::log(0.1));
  const FitResult r = fit_hyperparameters(gp, X, y);
  EXPECT_EQ(r.stop.rfind("solver stopped: ", 0), 0u) << r.stop;
  EXPECT_LE(r.nlml, r.start_nlml);
  GaussianProcess check(gp);
  check.set_hyper(r.hyper);
  check.fit(X, y);
  EXPECT_DOUBLE_EQ(check.nlml(), r.nlml);
  EXPECT_LE((r.hyper - r.start).cwiseAbs().maxCoeff(), std::log(3.0) + 1e-12);
}

TEST(HyperFit, ConvergedFitIsAStationaryPointOrOnTheBox) {
  const Eigen::MatrixXd X = random_points(120, 121);
  const Eigen::VectorXd y = step_field(X, 122);
  GaussianProcess gp(make_kernel("matern3"), std::log(0.1));
  const FitResult r = fit_hyperparameters(gp, X, y);
  GaussianProcess at(gp);
  at.set_hyper(r.hyper);
  at.fit(X, y);
  const Eigen::VectorXd g = at.nlml_gradient();
  // The bound-constrained optimum's conditions, component by component (so
  // no component goes unchecked): inside the box the gradient vanishes; on
  // its lower face the NLML may only rise inwards (g >= 0), on its upper face
  // likewise (g <= 0). And some component of this problem's optimum lies
  // inside (here the signal and noise levels; the length scale is on its
  // upper face), so the stationarity check always has something to test.
  int interior = 0;
  for (Eigen::Index i = 0; i < g.size(); ++i) {
    const bool at_lower = std::abs(r.hyper[i] - r.lower[i]) < 1e-9, at_upper = std::abs(r.hyper[i] - r.upper[i]) < 1e-9;
    if (at_lower)
      EXPECT_GT(g[i], -1e-3) << "component " << i << " on its lower bound (" << r.stop << ")";
    else if (at_upper)
      EXPECT_LT(g[i], 1e-3) << "component " << i << " on its upper bound (" << r.stop << ")";
    else {
      EXPECT_LT(std::abs(g[i]), 1e-3) << "component " << i << " (" << r.stop << ")";
      ++interior;
    }
  }
  EXPECT_GT(interior, 0) << "every component on the box: nothing stationary was tested (" << r.stop << ")";
}

TEST(SurveyModel, RefitsOnScheduledTurnsAndConditionsOnAllData) {
  const Eigen::MatrixXd X = random_points(120, 131);
  const Eigen::VectorXd y = step_field(X, 132);
  SurveyModel model("matern3");
  Eigen::VectorXd previous = model.regression().hyper();
  for (int turn = 1; turn <= 9; ++turn) {
    const Eigen::Index n = 12 * turn + 10;  // data grows turn by turn
    const TurnUpdate u = model.update(turn, X.topRows(n), y.head(n));
    EXPECT_EQ(u.refitted, turn == 1 || turn % 4 == 0) << turn;
    if (!u.refitted) {
      EXPECT_EQ(u.hyper, previous) << turn;
    }
    EXPECT_EQ(model.regression().size(), n);
    EXPECT_DOUBLE_EQ(u.nlml, model.regression().nlml());
    previous = u.hyper;
  }
  // Deterministic: the same sequence gives the same hyperparameters.
  SurveyModel again("matern3");
  for (int turn = 1; turn <= 9; ++turn) again.update(turn, X.topRows(12 * turn + 10), y.head(12 * turn + 10));
  EXPECT_EQ(again.regression().hyper(), model.regression().hyper());
  EXPECT_EQ(model.predict(X).mean.size(), X.rows());
}

TEST(SurveyModel, EstimationCapFitsOnThatManyPointsOfTheHalfAndConditionsOnAll) {
  const Eigen::MatrixXd X = random_points(240, 141);
  const Eigen::VectorXd y = step_field(X, 142);
  SurveyModelOptions capped;
  capped.max_estimation_points = 40;
  SurveyModel model("matern3", capped);
  const TurnUpdate u = model.update(1, X, y);
  ASSERT_TRUE(u.refitted);
  EXPECT_EQ(model.regression().size(), X.rows());  // every point is conditioned on
  // The estimate is the fit on exactly the capped subset the seed picks.
  const auto rows = random_subset(X.rows(), 40, seeds::refit_subsample(capped.seed, 1));
  const FitResult direct = fit_hyperparameters(SurveyModel("matern3").regression(), select_rows(X, rows), select_rows(y, rows));
  EXPECT_EQ(u.fit.hyper, direct.hyper);
  EXPECT_NE(u.fit.hyper, SurveyModel("matern3").update(1, X, y).fit.hyper);  // the cap bound: another estimate
  // A cap at or above the half changes nothing, bit for bit.
  SurveyModelOptions loose;
  loose.max_estimation_points = 120;
  EXPECT_EQ(SurveyModel("matern3", loose).update(1, X, y).fit.hyper, SurveyModel("matern3").update(1, X, y).fit.hyper);
  SurveyModelOptions bad;
  bad.max_estimation_points = -1;
  EXPECT_THROW(SurveyModel("matern3", bad).update(1, X, y), std::invalid_argument);
}

int local_k(const SurveyModel& model) { return dynamic_cast<const GaussianProcess&>(model.regression()).local_neighbours(); }

TEST(SurveyModel, NnPredictsLocallyByDefaultOthersExactly) {
  EXPECT_EQ(local_k(SurveyModel("nn")), 10);
  EXPECT_EQ(local_k(SurveyModel("matern_add")), 0);
  // From kernels.def, so an expression with an nn part predicts locally too.
  EXPECT_EQ(local_k(SurveyModel("sum(scale(nn),scale(matern3))")), 10);
  EXPECT_EQ(local_k(SurveyModel("prod(scale(se),matern1)")), 0);
  SurveyModelOptions o;
  o.local_neighbours = 7;
  EXPECT_EQ(local_k(SurveyModel("se", o)), 7);
  EXPECT_DOUBLE_EQ(SurveyModel("se").regression().log_sn(), std::log(0.1));
  EXPECT_EQ(SurveyModel("se").regression().inference(), "exact");
  o.inference = InferenceMethod::Vecchia;
  o.vecchia.neighbours = 12;
  EXPECT_EQ(SurveyModel("nn", o).regression().inference(), "vecchia(m=12, maxmin)");
}

TEST(SurveyModel, VecchiaInferenceRunsTheSurveyTimeSchedule) {
  const Eigen::MatrixXd X = testing::random_points(600, 5);
  const Eigen::VectorXd y = testing::step_field(X, 6);
  SurveyModelOptions o;
  o.inference = InferenceMethod::Vecchia;
  o.vecchia.neighbours = 10;
  SurveyModel model("matern3", o);
  const TurnUpdate first = model.update(1, X.topRows(300), y.head(300));
  EXPECT_TRUE(first.refitted);
  EXPECT_LE(first.fit.nlml, first.fit.start_nlml);
  const TurnUpdate second = model.update(2, X, y);
  EXPECT_FALSE(second.refitted);
  EXPECT_EQ(second.hyper, first.hyper);
  VecchiaGp same(make_kernel("matern3"), 0.0, o.vecchia);
  same.set_hyper(first.hyper);
  same.fit(X, y);
  EXPECT_EQ(second.nlml, same.nlml());
}

}  // namespace
}  // namespace safepath::gp

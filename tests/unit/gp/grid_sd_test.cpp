// The posterior sd on a grid for the risk-aware plans (plan/risk.hpp), each
// cell conditioned on its nearest observations: never below the exact GP's sd
// (conditioning on a subset cannot lower a Gaussian posterior's variance),
// equal to it once the neighbours are all the data, and close with the
// default neighbours.
#include "safepath/gp/exact/local_gp.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "safepath/gp/fit/survey_model.hpp"
#include "safepath/scenario/generator.hpp"
#include "safepath/gp/fit/surveyed_gp.hpp"

namespace safepath::gp {
namespace {

// The exact GP's own prediction (no local neighbourhoods) as the reference.
SurveyModelOptions exact_prediction() {
  SurveyModelOptions o;
  o.local_neighbours = 0;
  return o;
}

struct Fitted {
  field::Field truth;
  gp::SurveyedGp run;
  survey::Observations obs;
  GridGeometry grid;
  Eigen::VectorXd exact;  // sqrt of the exact latent variance at every cell centre
  explicit Fitted(const char* kernel, int turns)
      : truth(scenario::generate_scenario('c', 64, 64, 1.0)),
        run(truth, {}, 2, kernel, exact_prediction()),
        grid(gp::grid_of(truth)) {
    for (int t = 1; t <= turns; ++t) {
      run.survey.advance();
      obs = run.survey.observations();
      run.model.update(t, obs.X, obs.y);
    }
    exact = run.model.predict(grid.centers(), true).var_latent.cwiseSqrt();
  }
};

TEST(LocalGridSd, NeverBelowTheExactSdAndEqualToItGivenAllTheData) {
  for (const char* kernel : {"matern3", "se", "matern_add"}) {
    const Fitted f(kernel, 3);
    ASSERT_GT(f.exact.maxCoeff(), 3 * f.exact.minCoeff()) << kernel;  // surveyed and unsurveyed ground
    const Eigen::VectorXd local = local_grid_sd(f.run.model.regression(), f.obs.X, f.obs.y, f.grid);
    const Eigen::VectorXd all =
        local_grid_sd(f.run.model.regression(), f.obs.X, f.obs.y, f.grid, static_cast<std::size_t>(f.obs.size()));
    ASSERT_EQ(local.size(), f.exact.size());
    EXPECT_GE((local - f.exact).minCoeff(), -1e-9) << kernel;
    EXPECT_LT((all - f.exact).cwiseAbs().maxCoeff(), 1e-7) << kernel;
    EXPECT_LT((local - f.exact).maxCoeff(), 0.05) << kernel;
    EXPECT_GT((local - f.exact).maxCoeff(), 0.0) << kernel;  // the subset does condition less somewhere
  }
}

// In the grid's own order (row r, column c at r * cols + c), found by place,
// not by centers(): the cell under an observation is nearly known, a corner no
// leg has come near is as uncertain as the prior.
TEST(LocalGridSd, IsSmallUnderTheDataAndThePriorsFarFromIt) {
  const Fitted f("matern3", 2);
  const Eigen::VectorXd sd = local_grid_sd(f.run.model.regression(), f.obs.X, f.obs.y, f.grid);
  const auto at = [&](double x, double y) {
    return sd[static_cast<Eigen::Index>(std::floor(y)) * f.grid.cols + static_cast<Eigen::Index>(std::floor(x))];
  };
  const double prior = std::sqrt(f.run.model.regression().kernel().value({0, 0}, {0, 0}));
  EXPECT_LT(at(f.obs.X(0, 0), f.obs.X(0, 1)), 0.5 * prior);
  // The survey's first two legs run north-south at the west edge: the east edge is unseen.
  EXPECT_GT(at(63.5, 0.5), 0.9 * prior);
  EXPECT_GT(at(63.5, 63.5), 0.9 * prior);
}

// The memo's variances are local_latent_variance's, bit for bit, turn after
// turn of a survey; between refits it recomputes only the cells the new
// leg's bins reach, at a refit every cell, and with a bin gone every cell.
TEST(LocalVarianceMemo, KeepsWhatNoNewBinReachesWithTheSameBits) {
  const field::Field truth = scenario::generate_scenario('c', 64, 64, 1.0);
  gp::SurveyedGp run(truth, {}, 2, "matern3", exact_prediction());
  const Eigen::MatrixXd cells = gp::grid_of(truth).centers();
  const auto m = static_cast<std::size_t>(cells.rows());
  LocalVarianceMemo memo;
  Eigen::VectorXd hyper;
  int kept_turns = 0;
  for (int t = 1; t <= 6; ++t) {
    run.survey.advance();
    const survey::Observations obs = run.survey.observations();
    run.model.update(t, obs.X, obs.y);
    const Regression& gp = run.model.regression();
    const Eigen::VectorXd v = memo.variance(gp, obs.X, cells);
    const Eigen::VectorXd ref = local_latent_variance(gp, obs.X, obs.y, cells);
    ASSERT_EQ(v.size(), ref.size());
    EXPECT_TRUE((v.array() == ref.array()).all()) << "turn " << t;
    if (hyper.size() > 0 && gp.hyper() == hyper) {
      // The new leg's own cells always; early on, when the nearest bins are
      // far, every cell can be within reach of the new leg.
      EXPECT_GT(memo.last_recomputed(), 0u) << "turn " << t;
      if (memo.last_recomputed() < m) ++kept_turns;
    } else {
      EXPECT_EQ(memo.last_recomputed(), m) << "turn " << t;
    }
    hyper = gp.hyper();
  }
  EXPECT_GE(kept_turns, 2);  // of turns 2, 3, 5 and 6, which keep the hyperparameters (refits at 1 and 4)
  // A bin gone (not a growing survey): every cell again, the same bits.
  const survey::Observations obs = run.survey.observations();
  const Eigen::MatrixXd fewer = obs.X.bottomRows(obs.X.rows() - 1);
  const Eigen::VectorXd v = memo.variance(run.model.regression(), fewer, cells);
  EXPECT_EQ(memo.last_recomputed(), m);
  EXPECT_TRUE((v.array() == local_latent_variance(run.model.regression(), fewer, obs.y.tail(fewer.rows()), cells).array()).all());
}

}  // namespace
}  // namespace safepath::gp

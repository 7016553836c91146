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

}  // namespace
}  // namespace safepath::gp

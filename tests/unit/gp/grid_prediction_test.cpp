// The offset-table grid mean must equal the ordinary exact computation at the
// cell centres, for every stationary kernel and the lattices survey bins make.
#include "safepath/gp/exact/grid_prediction.hpp"

#include <gtest/gtest.h>

#include <random>

#include "safepath/gp/exact/gaussian_process.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/scenario/generator.hpp"
#include "safepath/survey/lawnmower.hpp"

namespace safepath::gp {
namespace {

const std::vector<std::string> kStationary{"se", "matern1", "matern3", "matern5", "matern_add"};

survey::Observations binned(const field::Field& truth, double bin, int turns) {
  survey::SurveyConfig cfg;
  cfg.bin_size_m = bin;
  survey::LawnmowerSurvey sv(truth, cfg);
  sv.advance_to(turns);
  return sv.observations();
}

double max_abs(const Eigen::VectorXd& v) { return v.cwiseAbs().maxCoeff(); }

TEST(GridPrediction, LatticeSumEqualsTheKernelMatrixProduct) {
  // 64 × 48 cells of 2 m with the origin off zero; bins of 5, 10 and 3 cells.
  field::Field truth = scenario::generate_scenario('b', 64, 48, 2.0);
  truth = field::Field(truth.cols(), truth.rows(), 2.0, 100.0, -40.0);
  const GridGeometry grid{truth.cols(), truth.rows(), truth.cell_size(), truth.x0(), truth.y0()};
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal;
  for (double bin : {10.0, 20.0, 6.0}) {
    const survey::Observations obs = binned(truth, bin, 7);
    ASSERT_TRUE(on_lattice(obs.X, grid)) << "bin " << bin;
    Eigen::VectorXd w(obs.size());
    for (Eigen::Index i = 0; i < w.size(); ++i) w(i) = normal(rng);
    for (const auto& name : kStationary) {
      const auto k = make_kernel(name);
      const Eigen::VectorXd brute = k->K(grid.centers(), obs.X) * w;
      const Eigen::VectorXd fast = lattice_mean(*k, obs.X, w, grid);
      EXPECT_LT((fast - brute).cwiseAbs().maxCoeff(), 1e-12 * max_abs(brute)) << name << ", bin " << bin;
    }
  }
}

// The sum runs over observations four at a time, then one at a time: every
// remainder, and the first observations alone, give the same as the product.
TEST(GridPrediction, EveryCountOfObservationsSumsLikeTheKernelMatrixProduct) {
  const field::Field truth = scenario::generate_scenario('d', 40, 36);
  const GridGeometry grid{truth.cols(), truth.rows(), truth.cell_size(), truth.x0(), truth.y0()};
  const survey::Observations obs = binned(truth, 5.0, 4);
  ASSERT_GE(obs.size(), 12);
  const auto k = make_kernel("matern5");
  for (Eigen::Index n = 1; n <= 12; ++n) {
    const Eigen::MatrixXd X = obs.X.topRows(n);
    const Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(n, 1.0, -2.0);
    const Eigen::VectorXd brute = k->K(grid.centers(), X) * w;
    EXPECT_LT((lattice_mean(*k, X, w, grid) - brute).cwiseAbs().maxCoeff(), 1e-12 * max_abs(brute)) << "n = " << n;
  }
}

TEST(GridPrediction, GridMeanEqualsExactPrediction) {
  const field::Field truth = scenario::generate_scenario('c', 64, 48);
  const GridGeometry grid{truth.cols(), truth.rows(), truth.cell_size(), truth.x0(), truth.y0()};
  const survey::Observations obs = binned(truth, 5.0, 6);
  for (const auto& name : kStationary) {
    GaussianProcess gp(make_kernel(name), std::log(0.1));
    gp.fit(obs.X, obs.y);
    const Eigen::VectorXd exact = gp.predict(grid.centers(), false).mean;
    EXPECT_LT((gp.predict_grid_mean(grid) - exact).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, max_abs(exact))) << name;
  }
}

TEST(GridPrediction, FallsBackOffTheLatticeAndForLocalOrNonStationaryModels) {
  const field::Field truth = scenario::generate_scenario('a', 40, 40);
  const GridGeometry grid{truth.cols(), truth.rows(), truth.cell_size(), truth.x0(), truth.y0()};
  survey::Observations obs = binned(truth, 5.0, 4);
  obs.X(0, 0) += 0.3;  // one point off the lattice
  EXPECT_FALSE(on_lattice(obs.X, grid));
  EXPECT_THROW(lattice_mean(*make_kernel("se"), obs.X, obs.y, grid), std::invalid_argument);
  EXPECT_THROW(lattice_mean(*make_kernel("nn"), binned(truth, 5.0, 4).X, obs.y, grid), std::invalid_argument);
  EXPECT_FALSE(make_kernel("nn")->stationary());
  for (const std::string name : {"se", "nn"}) {
    GaussianProcess gp(make_kernel(name), std::log(0.1));
    if (name == "nn") gp.set_local_neighbours(10);
    gp.fit(obs.X, obs.y);
    EXPECT_EQ(gp.predict_grid_mean(grid), gp.predict(grid.centers(), false).mean) << name;
  }
}

}  // namespace
}  // namespace safepath::gp

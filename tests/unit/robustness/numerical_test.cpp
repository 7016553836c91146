// Numerical robustness (issue 9): degenerate but legal inputs give a sane
// result or a clear error, never NaN, a hang or a crash. GP: duplicate
// training points, all-equal and all-zero targets (Ky near singular, jitter
// escalation). Planners: a one-cell-wide passage, a goal on the field's edge
// or corner, fields of all zeros and all ones. Studies: the same fields end to end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "safepath/field/esri_ascii.hpp"
#include "safepath/gp/exact/gaussian_process.hpp"
#include "safepath/gp/fit/hyper_fit.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"
#include "safepath/metrics/path_metrics.hpp"
#include "safepath/plan/astar.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/rrtstar.hpp"
#include "support/temp_dir.hpp"

namespace safepath::testing {
namespace {

bool all_finite(const Eigen::VectorXd& v) { return v.allFinite(); }

// n points on a jittered grid over 40 m, deterministic.
Eigen::MatrixXd grid_points(int side) {
  Eigen::MatrixXd X(side * side, 2);
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) {
      X(i * side + j, 0) = 2.0 + 36.0 * i / (side - 1) + 0.3 * std::sin(7.0 * j);
      X(i * side + j, 1) = 2.0 + 36.0 * j / (side - 1) + 0.3 * std::cos(5.0 * i);
    }
  return X;
}

double smooth(double x, double y) { return 0.5 + 0.3 * std::sin(x / 6.0) * std::cos(y / 9.0); }

class GpDegenerateData : public ::testing::TestWithParam<std::string> {};

TEST_P(GpDegenerateData, DuplicatePointsPredictTheMeanOfTheirValues) {
  // Every location observed three times with values f-d, f, f+d and almost no
  // noise: Ky has rank n/3, so only jitter makes it factorisable.
  const Eigen::MatrixXd U = grid_points(6);
  Eigen::MatrixXd X(3 * U.rows(), 2);
  Eigen::VectorXd y(3 * U.rows());
  for (Eigen::Index i = 0; i < U.rows(); ++i)
    for (int k = 0; k < 3; ++k) {
      X.row(3 * i + k) = U.row(i);
      y(3 * i + k) = smooth(U(i, 0), U(i, 1)) + 0.01 * (k - 1);
    }
  gp::GaussianProcess model(gp::make_kernel(GetParam()), std::log(1e-6));
  ASSERT_NO_THROW(model.fit(X, y));
  EXPECT_TRUE(std::isfinite(model.nlml()));
  EXPECT_TRUE(all_finite(model.nlml_gradient()));
  const gp::Prediction p = model.predict(U);
  ASSERT_TRUE(all_finite(p.mean) && all_finite(p.var_latent));
  for (Eigen::Index i = 0; i < U.rows(); ++i)
    EXPECT_NEAR(p.mean(i), smooth(U(i, 0), U(i, 1)), 0.02) << "point " << i;

  // Fitting the hyperparameters on such data stays finite and never worsens.
  const gp::FitResult fit = gp::fit_hyperparameters(model, X, y);
  EXPECT_TRUE(all_finite(fit.hyper));
  EXPECT_TRUE(std::isfinite(fit.nlml));
  EXPECT_LE(fit.nlml, fit.start_nlml);
}

TEST_P(GpDegenerateData, ConstantTargetsGiveThatConstant) {
  const Eigen::MatrixXd X = grid_points(7);
  for (double level : {0.0, 0.7, 1.0}) {
    const Eigen::VectorXd y = Eigen::VectorXd::Constant(X.rows(), level);
    gp::GaussianProcess model(gp::make_kernel(GetParam()), std::log(0.01));
    const gp::FitResult fit = gp::fit_hyperparameters(model, X, y);
    ASSERT_TRUE(all_finite(fit.hyper)) << "level " << level;
    ASSERT_TRUE(std::isfinite(fit.nlml)) << "level " << level;
    model.set_hyper(fit.hyper);
    model.fit(X, y);
    // Inside the data's hull the zero-mean GP reproduces the constant.
    Eigen::MatrixXd Xs(3, 2);
    Xs << 20, 20, 10.5, 31.2, 33, 7;
    const gp::Prediction p = model.predict(Xs);
    ASSERT_TRUE(all_finite(p.mean) && all_finite(p.var_noisy));
    for (Eigen::Index i = 0; i < Xs.rows(); ++i) EXPECT_NEAR(p.mean(i), level, 0.02) << "level " << level;
    EXPECT_TRUE((p.var_latent.array() >= 0).all());
  }
}

INSTANTIATE_TEST_SUITE_P(Kernels, GpDegenerateData, ::testing::Values("se", "matern3", "matern_add", "nn"));

// A 41 m field with a wall down column 20 and a one-cell gap at row 20.
field::Field passage_field() {
  field::Field f(41, 41, 1.0, 0, 0, 0.1);
  for (int r = 0; r < 41; ++r) f.at(20, r) = r == 20 ? 0.1 : 1.0;
  return f;
}

void expect_free_path(const plan::CostField& cost, const plan::Path& path, const field::Field& f) {
  for (const auto& p : path) {
    EXPECT_TRUE(f.contains(p.x, p.y)) << p.x << "," << p.y;
    EXPECT_FALSE(cost.is_blocked(p.x, p.y)) << p.x << "," << p.y;
  }
}

TEST(PlannerEdgeCases, OneCellPassageIsFoundWithoutDilationAndClosedWithIt) {
  const field::Field f = passage_field();
  const plan::Pose start{5.5, 5.5, 0}, goal{35.5, 35.5, 0};
  const plan::CostField open = plan::cost_field(f, 0.0, 0.9);
  const plan::PlanResult r = plan::plan_astar(open, start, goal, {});
  ASSERT_EQ(r.status, plan::PlanStatus::Solved);
  expect_free_path(open, r.path, f);
  bool through_gap = false;
  for (const auto& p : r.path) through_gap = through_gap || (p.x >= 20 && p.x <= 21 && p.y >= 20 && p.y <= 21);
  EXPECT_TRUE(through_gap) << "the only way across is the gap";
  // The polyline never cuts a corner of the wall between consecutive waypoints.
  for (std::size_t i = 1; i < r.path.size(); ++i)
    for (int k = 1; k < 10; ++k) {
      const double t = k / 10.0;
      EXPECT_FALSE(open.is_blocked(r.path[i - 1].x + t * (r.path[i].x - r.path[i - 1].x),
                                   r.path[i - 1].y + t * (r.path[i].y - r.path[i - 1].y)));
    }

  const plan::CostField dilated = plan::cost_field(f, 2.0, 0.9);
  EXPECT_EQ(plan::plan_astar(dilated, start, goal, {}).status, plan::PlanStatus::NoPath);

  plan::RrtStarOptions rrt;
  rrt.turning_radius = 2.0;
  rrt.iterations = 1500;
  rrt.goal_radius = 2.0;
  const plan::PlanResult rr = plan::plan_rrtstar(open, start, goal, rrt);
  if (rr.status == plan::PlanStatus::Solved) expect_free_path(open, rr.path, f);
  else EXPECT_EQ(rr.status, plan::PlanStatus::BudgetExhausted);
  EXPECT_EQ(plan::plan_rrtstar(dilated, start, goal, rrt).status, plan::PlanStatus::BudgetExhausted);
}

TEST(PlannerEdgeCases, GoalOnTheEdgeAndCornerOfTheField) {
  const field::Field f(40, 40, 1.0, 0, 0, 0.2);
  const plan::CostField cost = plan::cost_field(f, 5.0, 0.9);
  // RRT* ends at the goal pose, so each heading points along a way in: at the
  // north-west corner, northwards along the west edge (heading east there
  // could only be reached from outside the field).
  for (const plan::Pose goal : {plan::Pose{40, 20, 0}, plan::Pose{40, 40, 0}, plan::Pose{0, 40, M_PI / 2}}) {
    const plan::Pose start{0, 0, 0.7};
    const plan::PlanResult r = plan::plan_astar(cost, start, goal, {});
    ASSERT_EQ(r.status, plan::PlanStatus::Solved) << goal.x << "," << goal.y;
    EXPECT_DOUBLE_EQ(r.path.back().x, goal.x);
    EXPECT_DOUBLE_EQ(r.path.back().y, goal.y);
    expect_free_path(cost, r.path, f);
    // A uniform field: the path is close to the straight line.
    const double straight = std::hypot(goal.x - start.x, goal.y - start.y);
    EXPECT_LE(field::polyline_length(r.path), 1.09 * straight);

    plan::RrtStarOptions rrt;
    rrt.turning_radius = 4.0;
    rrt.iterations = 800;
    const plan::PlanResult rr = plan::plan_rrtstar(cost, start, goal, rrt);
    ASSERT_EQ(rr.status, plan::PlanStatus::Solved) << goal.x << "," << goal.y;
    EXPECT_LE(std::hypot(rr.path.back().x - goal.x, rr.path.back().y - goal.y), 1e-9);
    expect_free_path(cost, rr.path, f);
  }
  // A goal pose reachable only from outside the field is no path, not a path ending elsewhere.
  plan::RrtStarOptions rrt;
  rrt.turning_radius = 4.0;
  rrt.iterations = 400;
  const plan::PlanResult outward = plan::plan_rrtstar(cost, {0, 0, 0.7}, {0, 40, 0}, rrt);
  EXPECT_EQ(outward.status, plan::PlanStatus::BudgetExhausted);
  EXPECT_TRUE(outward.path.empty());
  // Just outside is an error naming the goal.
  EXPECT_THROW(plan::plan_astar(cost, {0, 0, 0}, {40.01, 20, 0}, {}), core::InputError);
}

TEST(PlannerEdgeCases, AllZeroFieldIsStraightAllOneFieldIsAClearError) {
  const field::Field zeros(40, 40, 1.0, 0, 0, 0.0), ones(40, 40, 1.0, 0, 0, 1.0);
  const plan::Pose start{5, 5, 0}, goal{35, 35, 0};
  const plan::CostField free_cost = plan::cost_field(zeros, 5.0, 0.9);
  for (double alpha : {0.0, 1000.0}) {
    plan::AStarOptions opt;
    opt.alpha = alpha;
    const plan::PlanResult r = plan::plan_astar(free_cost, start, goal, opt);
    ASSERT_EQ(r.status, plan::PlanStatus::Solved);
    EXPECT_NEAR(field::polyline_length(r.path), std::hypot(30, 30), 1e-9);
    // The grid cost runs between the first and last cells' centres, (5.5, 5.5)
    // and (34.5, 34.5): the cells that touch the corner endpoints nearest each other.
    EXPECT_NEAR(r.cost, std::hypot(29, 29), 1e-9) << "zero complexity adds nothing for any alpha";
  }
  const plan::CostField blocked = plan::cost_field(ones, 5.0, 0.9);
  try {
    plan::plan_astar(blocked, start, goal, {});
    ADD_FAILURE() << "start in an obstacle must be an error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("obstacle"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace safepath::testing

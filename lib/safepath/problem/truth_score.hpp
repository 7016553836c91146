#pragma once
// A path held to the ground truth, safety first (docs/design.md §4.8): the one
// scorer of every plan, executed track and baseline in the studies, so that a
// straight line with no survey and a plan on the GP are judged alike.
//   safety   = "unsafe" if the path crosses a truth cell above the obstacle
//              threshold (unsafe_m > 0, undilated truth); "margin" if it
//              crosses none but enters the dilated truth's obstacles, which
//              the oracle keeps out of; "safe" otherwise.
//   unsafe_m, margin_m = metres inside obstacles of the truth, of the dilated truth.
#include <string>

#include "safepath/field/field.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/path.hpp"
#include "safepath/plan/plan_result.hpp"

namespace safepath::problem {

// A plan is good when it is safe on the truth and its cost is within this
// share of the oracle's (docs/design.md §4.11): the survey goal's measure,
// and what makes a query hard (its straight line is not good).
inline constexpr double kRegretGoal = 0.02;

struct TruthScore {
  std::string safety;  // "safe", "margin" or "unsafe"
  double unsafe_m = 0.0, margin_m = 0.0;
};

// `cost` is the path's objective on the dilated truth (infinite through an
// obstacle there): "unsafe" if unsafe_m > 0, else "safe" if the cost is
// finite, else "margin".
TruthScore score_on_truth(const plan::Path& path, const field::Field& truth, const plan::CostField& truth_cost,
                          double cost);

// Safe, and relative regret at most kRegretGoal (a rounding hair above counts).
bool is_good(const std::string& safety, double relative_regret);

// A path held to the truth in the polyline form of l + alpha * chi on the
// dilated truth (plan::polyline_search_cost, infinite through an obstacle
// there), the form executed tracks and the query baselines are held to.
struct PolylineScore {
  TruthScore truth;
  double length_m = 0.0, cost = 0.0;
};
PolylineScore score_polyline(const plan::Path& path, const field::Field& truth, const plan::CostField& truth_cost,
                             double alpha);

// The `prior` baseline: the plan on the GP before any data. The GP's prior
// mean is 0 everywhere, so every cell of `grid`'s extent is free and
// cheapest: A* (8-connected) on it is the shortest grid path.
plan::PlanResult prior_plan(const field::Field& grid, const plan::Pose& start, const plan::Pose& goal, double alpha,
                            double dilation_m = plan::kDilationRadiusM,
                            double obstacle_threshold = plan::kObstacleThreshold);

}  // namespace safepath::problem

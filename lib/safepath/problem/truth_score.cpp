#include "safepath/problem/truth_score.hpp"

#include <cmath>

#include "safepath/metrics/path_metrics.hpp"
#include "safepath/plan/astar.hpp"
#include "safepath/plan/planner.hpp"

namespace safepath::problem {

TruthScore score_on_truth(const plan::Path& path, const field::Field& truth, const plan::CostField& truth_cost,
                          double cost) {
  const double threshold = truth_cost.obstacle_threshold();
  TruthScore s;
  s.unsafe_m = metrics::length_above(path, truth, threshold);
  s.margin_m = metrics::length_above(path, truth_cost.dilated(), threshold);
  s.safety = s.unsafe_m > 0 ? "unsafe" : std::isfinite(cost) ? "safe" : "margin";
  return s;
}

bool is_good(const std::string& safety, double relative_regret) {
  return safety == "safe" && relative_regret <= kRegretGoal + 1e-12;
}

PolylineScore score_polyline(const plan::Path& path, const field::Field& truth, const plan::CostField& truth_cost,
                             double alpha) {
  PolylineScore s;
  s.length_m = field::polyline_length(path);
  s.cost = plan::polyline_search_cost(truth_cost, path, alpha);
  s.truth = score_on_truth(path, truth, truth_cost, s.cost);
  return s;
}

plan::PlanResult prior_plan(const field::Field& grid, const plan::Pose& start, const plan::Pose& goal, double alpha,
                            double dilation_m, double obstacle_threshold) {
  field::Field prior = grid;
  for (double& v : prior.values()) v = 0.0;
  return plan::plan_astar(plan::CostField(prior, dilation_m, obstacle_threshold), start, goal, {alpha, 8});
}

}  // namespace safepath::problem

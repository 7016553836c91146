#include "safepath/problem/truth_score.hpp"

#include <cmath>

#include "safepath/metrics/path_metrics.hpp"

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

}  // namespace safepath::problem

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

}  // namespace safepath::problem

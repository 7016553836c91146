#include "safepath/plan/plan_result.hpp"

#include <cmath>

#include "safepath/core/text.hpp"
#include "safepath/core/error.hpp"

namespace safepath::plan {

std::string to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::Solved: return "solved";
    case PlanStatus::NoPath: return "no_path";
    case PlanStatus::BudgetExhausted: return "budget_exhausted";
  }
  return "unknown";
}

void check_endpoint(const CostField& cost, const Pose& pose, const std::string& name) {
  const std::string at = "(x, y) = (" + core::format_number(pose.x) + ", " + core::format_number(pose.y) + ")";
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.heading))
    throw core::InputError(name, at, "finite coordinates and heading");
  const field::Field& f = cost.dilated();
  if (!f.contains(pose.x, pose.y))
    throw core::InputError(name, at,
                         "a point inside the field [" + core::format_number(f.x0()) + ", " +
                             core::format_number(f.x0() + f.width()) + "] x [" + core::format_number(f.y0()) + ", " +
                             core::format_number(f.y0() + f.height()) + "] m");
  if (cost.is_blocked(pose.x, pose.y)) {
    const double v = f.at(f.col_of(pose.x), f.row_of(pose.y));
    throw core::InputError(name, at + " is in an obstacle (dilated complexity " + core::format_number(v) + ")",
                         "a point whose dilated complexity is <= " + core::format_number(cost.obstacle_threshold()));
  }
}

}  // namespace safepath::plan

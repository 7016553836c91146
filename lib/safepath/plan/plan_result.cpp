#include "safepath/plan/plan_result.hpp"

#include <cmath>

#include "safepath/io/csv.hpp"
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
  const std::string at = "(x, y) = (" + io::format_number(pose.x) + ", " + io::format_number(pose.y) + ")";
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.heading))
    throw core::InputError(name, at, "finite coordinates and heading");
  const field::Field& f = cost.dilated();
  if (!f.contains(pose.x, pose.y))
    throw core::InputError(name, at,
                         "a point inside the field [" + io::format_number(f.x0()) + ", " +
                             io::format_number(f.x0() + f.width()) + "] x [" + io::format_number(f.y0()) + ", " +
                             io::format_number(f.y0() + f.height()) + "] m");
  if (cost.is_blocked(pose.x, pose.y)) {
    const double v = f.at(f.col_of(pose.x), f.row_of(pose.y));
    throw core::InputError(name, at + " is in an obstacle (dilated complexity " + io::format_number(v) + ")",
                         "a point whose dilated complexity is <= " + io::format_number(cost.obstacle_threshold()));
  }
}

}  // namespace safepath::plan

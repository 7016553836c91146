#pragma once
// What every planner returns. Impossible requests that the caller could have
// avoided (start outside the field, negative alpha) throw core::InputError; a
// search that legitimately finds nothing is a status, not an exception.
#include <string>

#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/path.hpp"
#include "safepath/plan/path_objective.hpp"  // check_alpha, for the planners' callers

namespace safepath::plan {

enum class PlanStatus {
  Solved,             // path from start to the goal (A*: goal cell; RRT*: within the goal radius)
  NoPath,             // the search space was exhausted: no path exists (A*)
  BudgetExhausted,    // no path found within the iteration budget (RRT*)
};

// "solved", "no_path", "budget_exhausted" (the CSV spelling).
std::string to_string(PlanStatus status);

struct PlanResult {
  Path path;                 // empty unless status == Solved
  PlanStatus status = PlanStatus::NoPath;
  double plan_s = 0.0;       // wall-clock planning time, seconds
  long iterations = 0;       // A*: nodes expanded; RRT*: planner iterations run
  double cost = 0.0;         // the planner's own objective l + alpha*chi on the dilated field (inf if unsolved)
};

// Throws core::InputError(name, ...) if `pose` is outside the field, in an
// obstacle of `cost`, or not finite. `name` is what the user called it
// ("start", "--goal"), so the message points at the right input.
void check_endpoint(const CostField& cost, const Pose& pose, const std::string& name);

}  // namespace safepath::plan

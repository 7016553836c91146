#pragma once
// The studies' one way to run a planner by name ("astar", "rrtstar") on a
// cost field, with the settings they share.
#include <cstdint>
#include <string>
#include <vector>

#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/path.hpp"
#include "safepath/plan/plan_result.hpp"

namespace safepath::study {

struct PlannerSettings {
  double turning_radius = 15.0;   // m, RRT*'s Dubins radius
  unsigned rrt_iterations = 5000;
  std::uint64_t seed = 1;         // RRT*'s sampling
};

plan::PlanResult plan_path(const std::string& planner, const plan::CostField& cost, const plan::Pose& start,
                           const plan::Pose& goal, double alpha, const PlannerSettings& settings);

// "A*", "RRT*": how tables and findings name a planner (other names as they are).
const char* planner_title(const std::string& planner);

// Throws io::InputError(flag, ...) for an unknown planner name.
void check_planners(const std::vector<std::string>& planners, const std::string& flag);

}  // namespace safepath::study

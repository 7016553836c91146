#include "safepath/study/planning.hpp"

#include "safepath/io/error.hpp"
#include "safepath/plan/astar.hpp"
#include "safepath/plan/rrtstar.hpp"

namespace safepath::study {

plan::PlanResult plan_path(const std::string& planner, const plan::CostField& cost, const plan::Pose& start,
                           const plan::Pose& goal, double alpha, const PlannerSettings& settings) {
  if (planner == "astar") {
    plan::AStarOptions o;
    o.alpha = alpha;
    return plan::plan_astar(cost, start, goal, o);
  }
  check_planners({planner}, "planner");
  plan::RrtStarOptions o;
  o.alpha = alpha;
  o.turning_radius = settings.turning_radius;
  o.iterations = settings.rrt_iterations;
  o.seed = settings.seed;
  return plan::plan_rrtstar(cost, start, goal, o);
}

const char* planner_title(const std::string& p) { return p == "astar" ? "A*" : p == "rrtstar" ? "RRT*" : p.c_str(); }

void check_planners(const std::vector<std::string>& planners, const std::string& flag) {
  for (const auto& p : planners)
    if (p != "astar" && p != "rrtstar") throw io::InputError(flag, "'" + p + "'", "astar or rrtstar");
}

}  // namespace safepath::study

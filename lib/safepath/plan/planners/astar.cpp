// Grid A* (astar.hpp) behind the planner interface.
#include "safepath/plan/astar.hpp"
#include "safepath/plan/planner.hpp"

namespace safepath::plan::planners {
namespace {

class AStarPlanner final : public Planner {
 public:
  PlanResult plan(const CostField& cost, const Pose& start, const Pose& goal, double alpha,
                  const PlannerSettings& settings) const override {
    return plan_astar(cost, start, goal, options(alpha, settings));
  }
  double search_cost(const CostField& cost, const Path& path, double alpha,
                     const PlannerSettings& settings) const override {
    return astar_path_cost(cost, path, options(alpha, settings));
  }

 private:
  static AStarOptions options(double alpha, const PlannerSettings& settings) {
    AStarOptions o;
    o.alpha = alpha;
    o.connectivity = settings.connectivity;
    return o;
  }
};

}  // namespace

std::unique_ptr<Planner> make_astar() { return std::make_unique<AStarPlanner>(); }

}  // namespace safepath::plan::planners

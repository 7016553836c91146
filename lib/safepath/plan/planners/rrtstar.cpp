// RRT* on Dubins curves (rrtstar.hpp) behind the planner interface.
#include "safepath/plan/planner.hpp"
#include "safepath/plan/rrtstar.hpp"

namespace safepath::plan::planners {
namespace {

class RrtStarPlanner final : public Planner {
 public:
  PlanResult plan(const CostField& cost, const Pose& start, const Pose& goal, double alpha,
                  const PlannerSettings& settings) const override {
    return plan_rrtstar(cost, start, goal, rrtstar_options(alpha, settings));
  }
};

}  // namespace

std::unique_ptr<Planner> make_rrtstar() { return std::make_unique<RrtStarPlanner>(); }

}  // namespace safepath::plan::planners

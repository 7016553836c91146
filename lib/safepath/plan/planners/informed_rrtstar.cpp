// Informed RRT* (Gammell et al. 2014) on Dubins curves: RRT* with the same
// state space, validity checker, objective, seeds and goal rule, drawing its
// samples from the set that can still improve the best path (rrtstar.hpp,
// RrtSampling::Informed).
#include "safepath/plan/planner.hpp"
#include "safepath/plan/rrtstar.hpp"

namespace safepath::plan::planners {
namespace {

class InformedRrtStarPlanner final : public Planner {
 public:
  PlanResult plan(const CostField& cost, const Pose& start, const Pose& goal, double alpha,
                  const PlannerSettings& settings) const override {
    RrtStarOptions o = rrtstar_options(alpha, settings);
    o.sampling = RrtSampling::Informed;
    return plan_rrtstar(cost, start, goal, o);
  }
};

}  // namespace

std::unique_ptr<Planner> make_informed_rrtstar() { return std::make_unique<InformedRrtStarPlanner>(); }

}  // namespace safepath::plan::planners

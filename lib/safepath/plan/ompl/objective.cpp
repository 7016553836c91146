#include "safepath/plan/ompl/objective.hpp"

#include <cmath>
#include <memory>

#include <ompl/util/Exception.h>

#include "safepath/plan/dubins.hpp"
#include "safepath/plan/ompl/space.hpp"

namespace safepath::plan::ompl_adapters {

ComplexityObjective::ComplexityObjective(const ob::SpaceInformationPtr& si, const CostField& cost, double alpha,
                                         double rho, double spacing, std::optional<InformedSetting> informed)
    : ob::OptimizationObjective(si), cost_(cost), objective_(alpha), rho_(rho), spacing_(spacing), informed_(informed) {
  description_ = "Dubins length + alpha * accumulated complexity";
  setCostThreshold(ob::Cost(0.0));  // never "satisfied": run the whole budget
}

ob::Cost ComplexityObjective::motionCost(const ob::State* a, const ob::State* b) const {
  return ob::Cost(objective_.curve(dubins_shortest(pose_of(a), pose_of(b), rho_), cost_.dilated(), spacing_));
}

ob::Cost ComplexityObjective::motionCostHeuristic(const ob::State* a, const ob::State* b) const {
  const Pose p = pose_of(a), q = pose_of(b);
  return ob::Cost(std::hypot(q.x - p.x, q.y - p.y));
}

ob::InformedSamplerPtr ComplexityObjective::allocInformedStateSampler(const ob::ProblemDefinitionPtr& pdef,
                                                                      unsigned int max_calls) const {
  if (!informed_) throw ompl::Exception("ComplexityObjective: informed sampling was not configured");
  return std::make_shared<SeededEllipseSampler>(pdef, max_calls, *informed_, cost_.dilated());
}

}  // namespace safepath::plan::ompl_adapters

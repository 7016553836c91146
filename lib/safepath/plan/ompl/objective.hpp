#pragma once
// safepath: internal (an OMPL OptimizationObjective; not installed)
// The paper's cost as OMPL's objective: a motion costs the PathObjective of
// its Dubins curve on the dilated field (path_objective.hpp: trapezoid, steps
// <= cost spacing). It also hands Informed RRT* its seeded sampler
// (samplers.hpp), which OMPL asks the objective for.
#include <optional>

#include <ompl/base/OptimizationObjective.h>

#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/ompl/samplers.hpp"
#include "safepath/plan/path_objective.hpp"

namespace safepath::plan::ompl_adapters {

class ComplexityObjective : public ompl::base::OptimizationObjective {
 public:
  // `informed` is set for Informed RRT* only; without it, asking for an
  // informed sampler throws.
  ComplexityObjective(const ompl::base::SpaceInformationPtr& si, const CostField& cost, double alpha, double rho,
                      double spacing, std::optional<InformedSetting> informed);
  ompl::base::Cost stateCost(const ompl::base::State*) const override { return identityCost(); }
  ompl::base::Cost motionCost(const ompl::base::State* a, const ompl::base::State* b) const override;
  // Admissible: the Dubins length is at least the chord and c >= 0.
  ompl::base::Cost motionCostHeuristic(const ompl::base::State* a, const ompl::base::State* b) const override;
  ompl::base::InformedSamplerPtr allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr& pdef,
                                                           unsigned int max_calls) const override;

 private:
  const CostField& cost_;
  PathObjective objective_;
  double rho_;
  double spacing_;
  std::optional<InformedSetting> informed_;
};

}  // namespace safepath::plan::ompl_adapters

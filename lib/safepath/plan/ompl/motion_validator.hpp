#pragma once
// safepath: internal (an OMPL MotionValidator; not installed)
// A motion is valid if the Dubins curve itself is: its points at equal steps
// of at most `spacing` (segment_steps, path_objective.hpp), start and end
// included, are all unblocked. OMPL's default validator would interpolate
// through the space instead, one state per validSegmentCount.
#include <utility>

#include <ompl/base/MotionValidator.h>

#include "safepath/plan/cost_field.hpp"

namespace safepath::plan::ompl_adapters {

class DubinsCurveValidator : public ompl::base::MotionValidator {
 public:
  DubinsCurveValidator(const ompl::base::SpaceInformationPtr& si, const CostField& cost, double rho, double spacing)
      : ompl::base::MotionValidator(si), cost_(cost), rho_(rho), spacing_(spacing) {}

  bool checkMotion(const ompl::base::State* a, const ompl::base::State* b) const override {
    return check(a, b, nullptr);
  }
  // On failure, last_valid is the last checked point before the first blocked one.
  bool checkMotion(const ompl::base::State* a, const ompl::base::State* b,
                   std::pair<ompl::base::State*, double>& last_valid) const override {
    return check(a, b, &last_valid);
  }

 private:
  bool check(const ompl::base::State* a, const ompl::base::State* b,
             std::pair<ompl::base::State*, double>* last_valid) const;
  const CostField& cost_;
  double rho_;
  double spacing_;
};

}  // namespace safepath::plan::ompl_adapters

#pragma once
// safepath: internal (an OMPL StateValidityChecker; not installed)
// A state is valid where the cost field does not block its position
// (outside the field or in an obstacle cell; any heading).
#include <ompl/base/StateValidityChecker.h>

#include "safepath/plan/cost_field.hpp"

namespace safepath::plan::ompl_adapters {

class FieldValidity : public ompl::base::StateValidityChecker {
 public:
  FieldValidity(const ompl::base::SpaceInformationPtr& si, const CostField& cost)
      : ompl::base::StateValidityChecker(si), cost_(cost) {}
  bool isValid(const ompl::base::State* s) const override;

 private:
  const CostField& cost_;
};

}  // namespace safepath::plan::ompl_adapters

#include "safepath/plan/ompl/validity.hpp"

#include "safepath/plan/ompl/space.hpp"

namespace safepath::plan::ompl_adapters {

bool FieldValidity::isValid(const ompl::base::State* s) const {
  const Pose p = pose_of(s);
  return !cost_.is_blocked(p.x, p.y);
}

}  // namespace safepath::plan::ompl_adapters

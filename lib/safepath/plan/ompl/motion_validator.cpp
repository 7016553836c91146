#include "safepath/plan/ompl/motion_validator.hpp"

#include "safepath/plan/dubins.hpp"
#include "safepath/plan/ompl/space.hpp"
#include "safepath/plan/path_objective.hpp"

namespace safepath::plan::ompl_adapters {

bool DubinsCurveValidator::check(const ob::State* a, const ob::State* b,
                                 std::pair<ob::State*, double>* last_valid) const {
  const DubinsCurve c = dubins_shortest(pose_of(a), pose_of(b), rho_);
  const double len = c.length();
  const long steps = segment_steps(len, spacing_);
  long first_bad = -1, i = 0;
  c.walk(steps, [&](double x, double y) {
    if (cost_.is_blocked(x, y)) {
      first_bad = i;
      return false;
    }
    ++i;
    return true;
  });
  if (first_bad < 0) {
    ++valid_;
    return true;
  }
  if (last_valid) {
    const double tv = first_bad == 0 ? 0.0 : static_cast<double>(first_bad - 1) / steps;
    if (last_valid->first) set_pose(last_valid->first, c.at(tv * len));
    last_valid->second = tv;
  }
  ++invalid_;
  return false;
}

}  // namespace safepath::plan::ompl_adapters

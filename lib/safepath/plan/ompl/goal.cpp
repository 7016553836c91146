#include "safepath/plan/ompl/goal.hpp"

#include <cmath>
#include <limits>

#include "safepath/field/angles.hpp"
#include "safepath/plan/ompl/space.hpp"

namespace safepath::plan::ompl_adapters {

GoalDisc::GoalDisc(const ob::SpaceInformationPtr& si, const Pose& goal, double radius, std::uint_fast32_t seed)
    : ob::GoalSampleableRegion(si), goal_(goal), rng_(seed) {
  setThreshold(radius);
}

double GoalDisc::distanceGoal(const ob::State* s) const {
  const Pose p = pose_of(s);
  return std::hypot(p.x - goal_.x, p.y - goal_.y);
}

void GoalDisc::sampleGoal(ob::State* s) const {
  // sqrt of a uniform radius fraction: uniform in area.
  const double r = threshold_ * std::sqrt(rng_.uniform01());
  const double a = rng_.uniformReal(-kPi, kPi);
  set_pose(s, {goal_.x + r * std::cos(a), goal_.y + r * std::sin(a), rng_.uniformReal(-kPi, kPi)});
}

unsigned int GoalDisc::maxSampleCount() const { return std::numeric_limits<unsigned int>::max(); }

}  // namespace safepath::plan::ompl_adapters

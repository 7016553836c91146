#pragma once
// safepath: internal (an OMPL goal region; not installed)
// The goal RRT* grows towards: within `radius` of the goal position, any
// heading. It only tells the tree it has arrived; the path still ends at the
// goal pose (SeededRRTstar::connect_to_goal). Sampleable, so RRTstar's goal
// bias draws from the disc, with its own seeded RNG.
#include <cstdint>

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/RandomNumbers.h>

#include "safepath/plan/path.hpp"

namespace safepath::plan::ompl_adapters {

class GoalDisc : public ompl::base::GoalSampleableRegion {
 public:
  GoalDisc(const ompl::base::SpaceInformationPtr& si, const Pose& goal, double radius, std::uint_fast32_t seed);
  double distanceGoal(const ompl::base::State* s) const override;
  // Uniform in the disc, any heading.
  void sampleGoal(ompl::base::State* s) const override;
  unsigned int maxSampleCount() const override;

 private:
  Pose goal_;
  mutable ompl::RNG rng_;
};

}  // namespace safepath::plan::ompl_adapters

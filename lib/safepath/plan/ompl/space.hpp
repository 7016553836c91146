#pragma once
// safepath: internal (exposes OMPL's state types; not installed)
// The state space RRT* searches: OMPL's Dubins space with every curve
// computation replaced by the suite's robust solver (dubins.hpp), so none of
// OMPL 1.5.2's aborting asserts (in dubins() and DubinsPath's constructor) is
// reachable through distance or interpolation (docs/design.md §3.1).
#include <ompl/base/spaces/DubinsStateSpace.h>

#include "safepath/plan/dubins.hpp"
#include "safepath/plan/path.hpp"

namespace safepath::plan::ompl_adapters {

namespace ob = ompl::base;

// An SE2 state read as the suite's pose, and written from one (heading wrapped to [-pi, pi)).
inline Pose pose_of(const ob::State* s) {
  const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
  return {se2->getX(), se2->getY(), se2->getYaw()};
}

inline void set_pose(ob::State* s, const Pose& p) {
  auto* se2 = s->as<ob::SE2StateSpace::StateType>();
  se2->setXY(p.x, p.y);
  se2->setYaw(wrap_pi(p.heading));
}

class RobustDubinsSpace : public ob::DubinsStateSpace {
 public:
  RobustDubinsSpace(double turning_radius, double check_spacing)
      : ob::DubinsStateSpace(turning_radius, false), check_spacing_(check_spacing) {}

  double distance(const ob::State* a, const ob::State* b) const override;
  void interpolate(const ob::State* from, const ob::State* to, double t, ob::State* state) const override;
  void interpolate(const ob::State* from, const ob::State* to, double t, bool& firstTime, DubinsPath& path,
                   ob::State* state) const override;
  // Upstream undercounts on loops (it measures the SE2 chord); count along
  // the curve instead (segment_steps, path_objective.hpp).
  unsigned int validSegmentCount(const ob::State* a, const ob::State* b) const override;

 protected:
  // Only OMPL's own interpolation calls this; map its path onto our curve.
  void interpolate(const ob::State* from, const DubinsPath& path, double t, ob::State* state) const override;

 private:
  double check_spacing_;
};

}  // namespace safepath::plan::ompl_adapters

#pragma once
// safepath: internal (an OMPL planner; not installed)
// OMPL's RRTstar with what the suite changes about it: its own RNG (the goal
// bias draws) seeded locally per run, the exact bucketed neighbour search
// (neighbours.hpp), and the path's end at the goal pose (connect_to_goal).
#include <cstdint>
#include <limits>
#include <vector>

#include <ompl/geometric/planners/rrt/RRTstar.h>

#include "safepath/core/math.hpp"
#include "safepath/field/field.hpp"

namespace safepath::plan::ompl_adapters {

// The tree path to the goal pose: tree states, then one exact Dubins curve.
struct GoalConnection {
  std::vector<const ompl::base::State*> states;  // start ... tree state (the goal pose is not among them)
  double cost = kInf;
};

class SeededRRTstar : public ompl::geometric::RRTstar {
 public:
  // bucket_m: side of the neighbour search's position buckets over `f`.
  SeededRRTstar(const ompl::base::SpaceInformationPtr& si, std::uint_fast32_t seed, const field::Field& f,
                double bucket_m);
  void setup() override;

  // OMPL's solution ends at whichever tree state entered the goal disc, up to
  // its radius short of the goal, which would hand RRT* that stretch for free
  // against A*. Instead: over every tree state within `radius` of the goal
  // (the goal disc's states among them), the cheapest collision-free tree
  // cost + Dubins curve to the goal pose, costed with the same objective.
  // Ties keep the earlier-inserted state, so the choice is deterministic.
  // No candidate: empty states, infinite cost.
  GoalConnection connect_to_goal(const ompl::base::State* goal, double radius) const;

 private:
  const field::Field& field_;
  double bucket_m_;
};

}  // namespace safepath::plan::ompl_adapters

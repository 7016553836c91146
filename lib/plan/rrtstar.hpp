#pragma once
// RRT* with Dubins curves (paper §RRT* with kinematic constraints): OMPL's
// RRTstar on a Dubins state space bounded by the field, edge cost
// l_d + alpha * chi along the Dubins curve. OMPL stays inside rrtstar.cpp.
#include <cstdint>

#include "plan/cost_field.hpp"
#include "plan/path.hpp"
#include "plan/plan_result.hpp"

namespace safepath::plan {

enum class RrtObjective {
  Complexity,  // l_d + alpha * integral of dilated complexity along the curve (the paper's cost)
  PathLength,  // OMPL's PathLengthOptimizationObjective (Dubins length only), for timing comparisons
};

struct RrtStarOptions {
  double alpha = 0.75;           // weight of accumulated complexity (>= 0)
  double turning_radius = 15.0;  // m; default until the vessel's turning-circle test supplies it
  unsigned iterations = 5000;    // planner iterations (IterationTerminationCondition), never a time budget
  std::uint64_t seed = 1;        // every random draw of a run derives from this
  double goal_radius = 5.0;      // m: solved when a state is this close to the goal position
  double range = 40.0;           // m: longest extension (RRTstar::setRange)
  double rewire_factor = 2.0;    // RRTstar::setRewireFactor (radius mode, see rrtstar.cpp)
  double goal_bias = 0.05;       // probability of sampling the goal disc
  double check_spacing = 1.0;    // m: obstacle checks along each motion at most this far apart
  double cost_spacing = 1.0;     // m: trapezoid step of the complexity integral along each motion
  double output_spacing = 1.0;   // m: spacing of the returned polyline along the Dubins curves
  RrtObjective objective = RrtObjective::Complexity;
};

// Solved: the path starts at start and ends within goal_radius of the goal
// position (the goal heading is not a constraint); PlanResult::cost is the
// planner's cost of the tree path (dilated field). BudgetExhausted: no state
// reached the goal disc within the iteration budget (path empty).
// Throws io::InputError for alpha < 0, non-positive radius/range/spacings,
// zero iterations, and a start or goal outside the field or in an obstacle.
// Same options (seed included) on the same field give an identical path, in a
// fresh process or after other runs: every RNG the planner draws from is
// seeded locally from `seed`.
PlanResult plan_rrtstar(const CostField& cost, const Pose& start, const Pose& goal, const RrtStarOptions& options = {});

// The Dubins distance in metres as OMPL 1.5.2's own DubinsStateSpace computes
// it (for tests comparing against the robust solver; can abort in builds of
// OMPL with asserts on, which is the reason for the robust solver).
double ompl_dubins_distance(const Pose& from, const Pose& to, double turning_radius);

}  // namespace safepath::plan

#pragma once
// RRT* with Dubins curves (paper §RRT* with kinematic constraints): OMPL's
// RRTstar on a Dubins state space bounded by the field, edge cost
// l_d + alpha * chi along the Dubins curve. OMPL stays inside rrtstar.cpp and
// its parts in plan/ompl/ (internal headers, not installed).
#include <cstdint>
#include <utility>
#include <vector>

#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/path.hpp"
#include "safepath/plan/path_objective.hpp"
#include "safepath/plan/plan_result.hpp"
#include "safepath/plan/planner.hpp"

namespace safepath::plan {

enum class RrtObjective {
  Complexity,  // l_d + alpha * integral of dilated complexity along the curve (the paper's cost)
  PathLength,  // OMPL's PathLengthOptimizationObjective (Dubins length only), for timing comparisons
};

// Where the tree's random states come from (goal-bias draws aside).
enum class RrtSampling {
  Uniform,   // the whole field, any heading (RRT*)
  // Informed RRT* (Gammell et al. 2014): once the goal disc is reached with
  // cost c, only states x with k (|x - start| + max(|x - goal| - goal_radius,
  // 0)) <= c are drawn, k = 1 + alpha * (smallest dilated complexity): a lower
  // bound on the cost of any path through x, since the Dubins length is at
  // least the chord and every metre costs at least k. Drawn uniform in the
  // ellipse with foci start and goal and major axis c / k + goal_radius, which
  // contains that set, then rejected against it and the field's bounds. Tree
  // pruning is left off: OMPL 1.5.2 bounds the cost-to-come for pruning by the
  // direct curve's objective, which is not a lower bound once alpha > 0.
  Informed,
};

struct RrtStarOptions {
  double alpha = kHeadlineAlpha;  // weight of accumulated complexity (>= 0)
  double turning_radius = kTurningRadiusM;  // m
  unsigned iterations = kSamplingIterations;  // planner iterations (IterationTerminationCondition), never a time budget
  std::uint64_t seed = 1;        // every random draw of a run derives from this
  double goal_radius = kGoalRadiusM;  // m: the tree has found the goal once a state is this close to its position
  // Radius mode: OMPL rewires within r = min(range, rewire_factor * r0 * (log n / n)^(1/3)) of Dubins
  // distance (r0 from the SE2 measure: ~64 m on a 256 m field). OMPL's default factor 1.1 gives
  // r ~ 10 m, which with a 15 m turning radius holds about one Dubins neighbour: no rewiring at
  // all. Factor 6 with a 60 m cap (4 turning radii) lets the tree actually improve.
  double range = kRangeM;  // m: longest extension and cap on the rewiring radius (RRTstar::setRange)
  double rewire_factor = kRewireFactor;  // RRTstar::setRewireFactor
  double goal_bias = 0.05;       // probability of sampling the goal disc
  double check_spacing = 1.0;    // m: obstacle checks along each motion at most this far apart
  double cost_spacing = 1.0;     // m: trapezoid step of the complexity integral along each motion
  double output_spacing = 1.0;   // m: spacing of the returned polyline along the Dubins curves
  RrtObjective objective = RrtObjective::Complexity;
  RrtSampling sampling = RrtSampling::Uniform;  // Informed needs the Complexity objective
};

// The options a registry planner runs RRT* with: the shared settings, the
// rest at their defaults.
RrtStarOptions rrtstar_options(double alpha, const PlannerSettings& settings);

// Solved: the path starts at the start pose and ends exactly at the goal pose,
// like A*'s: once the budget is spent, every tree state within `range` of the
// goal (the goal disc's among them) is a candidate, and the cheapest tree
// cost + collision-free Dubins curve to the goal pose wins. PlanResult::cost
// is that total, the planner's objective on the dilated field. BudgetExhausted:
// no state reached the goal disc within the iteration budget, or none of the
// candidates has a collision-free curve to the goal pose (path empty).
// Throws core::InputError for alpha < 0, non-positive radius/range/spacings,
// zero iterations, a start or goal outside the field or in an obstacle, and
// informed sampling with the PathLength objective.
// Same options (seed included) on the same field give an identical path, in a
// fresh process or after other runs: every RNG the planner draws from is
// seeded locally from `seed`.
PlanResult plan_rrtstar(const CostField& cost, const Pose& start, const Pose& goal, const RrtStarOptions& options = {});

// Dubins distances in metres as OMPL 1.5.2's own DubinsStateSpace computes
// them, one per (from, to) pair (for tests comparing against the robust
// solver; OMPL's asserts can abort in builds where they are compiled in, which
// is the reason for the robust solver).
std::vector<double> ompl_dubins_distances(const std::vector<std::pair<Pose, Pose>>& pairs, double turning_radius);

}  // namespace safepath::plan

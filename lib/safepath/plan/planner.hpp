#pragma once
// Planners by name. Every planner takes the same inputs (cost field, start and
// goal poses, alpha and the shared settings below) and returns a PlanResult;
// the suite's list lives in planners.def, and a program that links the library
// can add planners of its own with register_planner.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "safepath/core/settings.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/path.hpp"
#include "safepath/plan/plan_result.hpp"

namespace safepath::plan {

// The sampling planners' defaults, defined once: PlannerSettings and
// RrtStarOptions start from them, and the plan driver's flags default to them.
// rrtstar.hpp says why the rewiring is wider than OMPL's own default.
inline constexpr double kTurningRadiusM = 15.0;  // until the vessel's turning-circle test supplies one
inline constexpr unsigned kSamplingIterations = 5000;
inline constexpr double kGoalRadiusM = 5.0;
inline constexpr double kRangeM = 60.0;
inline constexpr double kRewireFactor = 6.0;

// Settings every planner receives; each uses the ones that apply to it (A*
// has no turning radius, RRT* no connectivity). The defaults are the suite's.
struct PlannerSettings {
  double turning_radius = kTurningRadiusM;     // m, Dubins radius of the sampling planners
  unsigned iterations = kSamplingIterations;   // iteration budget of the sampling planners (never a time budget)
  std::uint64_t seed = 1;                      // every random draw of a run derives from it
  int connectivity = 8;                        // A*: 8 or 16 neighbours
  double goal_radius = kGoalRadiusM;           // m: sampling planners' goal disc
  double range = kRangeM;                      // m: sampling planners' longest extension / rewiring cap
  double rewire_factor = kRewireFactor;        // sampling planners' rewiring radius factor
};

template <class V, class S>
core::if_settings<S, PlannerSettings> describe(V& v, S& c) {
  v.setting("turning_radius", c.turning_radius, "Dubins radius of the sampling planners, m");
  v.setting("iterations", c.iterations, "iteration budget of the sampling planners");
  v.unit("seed", c.seed, "every random draw of a plan");
  v.setting("connectivity", c.connectivity, "A*'s neighbours: 8 or 16");
  v.setting("goal_radius", c.goal_radius, "sampling planners' goal disc, m");
  v.setting("range", c.range, "sampling planners' longest extension, m");
  v.setting("rewire_factor", c.rewire_factor, "sampling planners' rewiring radius factor");
}

class Planner {
 public:
  virtual ~Planner() = default;
  // Solved paths start at start.position() and end at goal.position();
  // PlanResult::cost is the planner's own objective (PathObjective) on the
  // dilated field. Bad inputs throw core::InputError as plan_astar does.
  virtual PlanResult plan(const CostField& cost, const Pose& start, const Pose& goal, double alpha,
                          const PlannerSettings& settings) const = 0;
  // What this planner's search minimises, for any path on `cost`, also for
  // paths it did not plan itself: A* its grid cost (astar_path_cost); by
  // default polyline_search_cost, the sampling planners' curve objective on
  // the polyline they return (the two differ by the polyline's chord error).
  virtual double search_cost(const CostField& cost, const Path& path, double alpha,
                             const PlannerSettings& settings) const;
};

// The polyline form of l + alpha * chi (PathObjective::polyline) on `cost`'s
// dilated field, infinite if the path enters an obstacle there (a step
// midpoint, at most spacing_m apart, in an obstacle cell; outside the grid
// counts as the nearest edge cell). Throws core::InputError for a bad alpha.
double polyline_search_cost(const CostField& cost, const Path& path, double alpha, double spacing_m = 0.25);

// A planner by registry name; an unknown name throws core::InputError listing
// the registered names.
std::unique_ptr<Planner> make_planner(const std::string& name);
// Registered names, planners.def first, then register_planner's in call order.
std::vector<std::string> planner_names();
// "A*", "RRT*": how tables and findings name a planner (unknown names as they are).
std::string planner_title(const std::string& name);
std::string planner_description(const std::string& name);
// Throws core::InputError(flag, "'name'", "one of the registered planners: ...")
// for the first unknown name.
void check_planners(const std::vector<std::string>& names, const std::string& flag);
// make_planner(name)->plan(...): the one call the studies and CLIs make.
PlanResult plan_path(const std::string& name, const CostField& cost, const Pose& start, const Pose& goal,
                     double alpha, const PlannerSettings& settings);

// Adds a planner for every later lookup, e.g. from a test's own file:
//   static const bool registered = plan::register_planner("line", "Line", "...", &make_line);
// Returns true; throws std::invalid_argument if the name is taken, not an
// identifier ([a-z0-9_]+, so it reads back in comma-separated flags and file
// names) or the factory is empty.
using PlannerFactory = std::function<std::unique_ptr<Planner>()>;
bool register_planner(const std::string& name, const std::string& title, const std::string& description,
                      PlannerFactory make);

namespace planners {
// The factories, one per planners.def line (defined in planners/<name>.cpp).
#define SAFEPATH_PLANNER(id, title, description) std::unique_ptr<Planner> make_##id();
#include "safepath/plan/planners.def"
#undef SAFEPATH_PLANNER
}  // namespace planners

}  // namespace safepath::plan

#include "safepath/plan/rrtstar.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "safepath/core/math.hpp"
#include "safepath/core/text.hpp"
#include "safepath/core/error.hpp"
#include "safepath/core/seeds.hpp"
#include "safepath/plan/dubins.hpp"
#include "safepath/plan/ompl/goal.hpp"
#include "safepath/plan/ompl/motion_validator.hpp"
#include "safepath/plan/ompl/objective.hpp"
#include "safepath/plan/ompl/samplers.hpp"
#include "safepath/plan/ompl/seeded_rrtstar.hpp"
#include "safepath/plan/ompl/space.hpp"
#include "safepath/plan/ompl/validity.hpp"

// RRT* assembled from its OMPL parts (plan/ompl/: state space, validity,
// motion validator, samplers, objective, goal, neighbours, planner), one
// responsibility per file as OMPL itself splits them.
namespace safepath::plan {
namespace {

namespace ob = ompl::base;
using namespace ompl_adapters;

// Independent 32-bit seeds for the RNGs of one run: SplitMix64 of the seed
// advanced by `stream` steps of its increment.
std::uint_fast32_t sub_seed(std::uint64_t seed, std::uint64_t stream) {
  return seeds::planner_stream(seed, stream);
}

void check_options(const RrtStarOptions& o) {
  check_alpha(o.alpha);
  const auto positive = [](double v, const char* name, const char* unit) {
    if (!std::isfinite(v) || v <= 0)
      throw core::InputError("RRT*", std::string(name) + " = " + core::format_number(v),
                           std::string("a finite value > 0 ") + unit);
  };
  positive(o.turning_radius, "turning radius", "metres");
  positive(o.goal_radius, "goal radius", "metres");
  positive(o.range, "range", "metres");
  positive(o.rewire_factor, "rewire factor", "");
  positive(o.check_spacing, "check spacing", "metres");
  positive(o.cost_spacing, "cost spacing", "metres");
  positive(o.output_spacing, "output spacing", "metres");
  if (o.check_spacing > 1.0)
    throw core::InputError("RRT*", "check spacing = " + core::format_number(o.check_spacing), "at most 1 metre");
  if (!(o.goal_bias >= 0 && o.goal_bias <= 1))
    throw core::InputError("RRT*", "goal bias = " + core::format_number(o.goal_bias), "a probability in [0,1]");
  if (o.iterations == 0) throw core::InputError("RRT*", "iterations = 0", "a budget of at least 1 iteration");
  if (o.sampling == RrtSampling::Informed && o.objective != RrtObjective::Complexity)
    throw core::InputError("RRT*", "informed sampling with the path-length objective", "the complexity objective");
}

// OMPL's global seed can be set only once, before the first RNG exists; set
// it on the first run so nothing in OMPL seeds itself from the clock. The runs'
// own RNGs are seeded locally (above), so results never depend on it.
void seed_ompl_once(std::uint64_t seed) {
  static std::once_flag once;
  std::call_once(once, [seed] {
    // LOG_ERROR: RRTstar warns that Dubins distance is asymmetric on every
    // setup; that is known and accepted (see README).
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(sub_seed(seed, 99));
  });
}

}  // namespace

PlanResult plan_rrtstar(const CostField& cost, const Pose& start, const Pose& goal, const RrtStarOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  check_options(options);
  check_endpoint(cost, start, "start");
  check_endpoint(cost, goal, "goal");
  seed_ompl_once(options.seed);

  const field::Field& f = cost.dilated();
  auto space = std::make_shared<RobustDubinsSpace>(options.turning_radius, options.check_spacing);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, f.x0());
  bounds.setHigh(0, f.x0() + f.width());
  bounds.setLow(1, f.y0());
  bounds.setHigh(1, f.y0() + f.height());
  space->setBounds(bounds);
  const std::uint_fast32_t sampler_seed = sub_seed(options.seed, 0);
  space->setStateSamplerAllocator([sampler_seed, &cost](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSe2Sampler>(s, sampler_seed, cost);
  });

  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<FieldValidity>(si, cost));
  si->setMotionValidator(
      std::make_shared<DubinsCurveValidator>(si, cost, options.turning_radius, options.check_spacing));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> s(space);
  set_pose(s.get(), start);
  pdef->addStartState(s);
  pdef->setGoal(std::make_shared<GoalDisc>(si, goal, options.goal_radius, sub_seed(options.seed, 1)));
  ob::OptimizationObjectivePtr objective;
  const bool informed = options.sampling == RrtSampling::Informed;
  if (options.objective == RrtObjective::Complexity)
    objective = std::make_shared<ComplexityObjective>(
        si, cost, options.alpha, options.turning_radius, options.cost_spacing,
        informed ? std::optional<InformedSetting>({start, goal, options.goal_radius,
                                                    1.0 + options.alpha * f.min_value(), sub_seed(options.seed, 3)})
                 : std::nullopt);
  else {
    objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    objective->setCostThreshold(ob::Cost(0.0));
  }
  pdef->setOptimizationObjective(objective);

  auto planner = std::make_shared<SeededRRTstar>(si, sub_seed(options.seed, 2), f, 8.0);
  planner->setProblemDefinition(pdef);
  planner->setRange(options.range);
  planner->setGoalBias(options.goal_bias);
  planner->setRewireFactor(options.rewire_factor);
  planner->setKNearest(false);  // radius mode: far fewer cost calls than k-nearest with a custom objective
  planner->setDelayCC(false);   // every candidate parent is checked when it is considered
  if (informed) planner->setInformedSampling(true);  // samples from ComplexityObjective's sampler
  planner->setup();

  ob::IterationTerminationCondition budget(options.iterations);
  const ob::PlannerStatus status = planner->solve(budget);

  PlanResult result;
  result.iterations = planner->numIterations();
  result.cost = kInf;
  result.status = PlanStatus::BudgetExhausted;
  if (status == ob::PlannerStatus::EXACT_SOLUTION && pdef->hasExactSolution()) {
    ob::ScopedState<> goal_state(space);
    set_pose(goal_state.get(), goal);
    const GoalConnection c = planner->connect_to_goal(goal_state.get(), options.range);
    if (!c.states.empty()) {
      result.cost = c.cost;
      result.path.push_back(start.position());
      const auto append = [&](const ob::State* from, const ob::State* to) {
        const DubinsCurve curve = dubins_shortest(pose_of(from), pose_of(to), options.turning_radius);
        const std::vector<field::Point> pts = sample_dubins(curve, options.output_spacing);
        result.path.insert(result.path.end(), pts.begin() + 1, pts.end());
      };
      for (std::size_t i = 1; i < c.states.size(); ++i) append(c.states[i - 1], c.states[i]);
      append(c.states.back(), goal_state.get());
      // The curve ends at the goal up to rounding in its trigonometry; A*
      // ends on it exactly, so RRT* does too.
      result.path.back() = goal.position();
      result.status = PlanStatus::Solved;
    }
  }
  result.plan_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

RrtStarOptions rrtstar_options(double alpha, const PlannerSettings& settings) {
  RrtStarOptions o;
  o.alpha = alpha;
  o.turning_radius = settings.turning_radius;
  o.iterations = settings.iterations;
  o.seed = settings.seed;
  o.goal_radius = settings.goal_radius;
  o.range = settings.range;
  o.rewire_factor = settings.rewire_factor;
  return o;
}

std::vector<double> ompl_dubins_distances(const std::vector<std::pair<Pose, Pose>>& pairs, double turning_radius) {
  auto space = std::make_shared<ob::DubinsStateSpace>(turning_radius, false);
  ob::ScopedState<> a(space), b(space);
  std::vector<double> out;
  out.reserve(pairs.size());
  for (const auto& [from, to] : pairs) {
    set_pose(a.get(), from);
    set_pose(b.get(), to);
    out.push_back(space->ob::DubinsStateSpace::distance(a.get(), b.get()));
  }
  return out;
}

}  // namespace safepath::plan

#include "safepath/plan/rrtstar.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>

#include <ompl/base/Goal.h>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/InformedStateSampler.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "safepath/field/angles.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"
#include "safepath/core/hash.hpp"
#include "safepath/plan/dubins.hpp"
#include "safepath/plan/path_objective.hpp"
#include "safepath/plan/position_buckets.hpp"

namespace safepath::plan {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

Pose pose_of(const ob::State* s) {
  const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
  return {se2->getX(), se2->getY(), se2->getYaw()};
}

void set_pose(ob::State* s, const Pose& p) {
  auto* se2 = s->as<ob::SE2StateSpace::StateType>();
  se2->setXY(p.x, p.y);
  se2->setYaw(wrap_pi(p.heading));
}

// Independent 32-bit seeds for the RNGs of one run: SplitMix64 of the seed
// advanced by `stream` steps of its increment.
std::uint_fast32_t sub_seed(std::uint64_t seed, std::uint64_t stream) {
  return static_cast<std::uint_fast32_t>(io::splitmix64(seed + 0x9E3779B97F4A7C15ULL * stream) & 0xFFFFFFFFULL);
}

// OMPL's Dubins space with every curve computation replaced by the robust
// solver, so none of 1.5.2's aborting asserts (in dubins() and DubinsPath's
// constructor) is reachable through distance or interpolation.
class RobustDubinsSpace : public ob::DubinsStateSpace {
 public:
  RobustDubinsSpace(double turning_radius, double check_spacing)
      : ob::DubinsStateSpace(turning_radius, false), check_spacing_(check_spacing) {}

  double distance(const ob::State* a, const ob::State* b) const override {
    return dubins_shortest(pose_of(a), pose_of(b), rho_).length();
  }
  void interpolate(const ob::State* from, const ob::State* to, double t, ob::State* state) const override {
    const DubinsCurve c = dubins_shortest(pose_of(from), pose_of(to), rho_);
    set_pose(state, c.at(t * c.length()));
  }
  void interpolate(const ob::State* from, const ob::State* to, double t, bool& /*firstTime*/, DubinsPath& /*path*/,
                   ob::State* state) const override {
    interpolate(from, to, t, state);
  }
  // Upstream undercounts on loops (it measures the SE2 chord); count along
  // the curve instead (segment_steps, path_objective.hpp).
  unsigned int validSegmentCount(const ob::State* a, const ob::State* b) const override {
    return static_cast<unsigned int>(segment_steps(distance(a, b), check_spacing_));
  }

 protected:
  // Only OMPL's own interpolation calls this; map its path onto our curve.
  void interpolate(const ob::State* from, const DubinsPath& path, double t, ob::State* state) const override {
    DubinsCurve c;
    c.start = pose_of(from);
    c.turning_radius = rho_;
    const auto* ty = path.type_;
    const auto L = DUBINS_LEFT, S = DUBINS_STRAIGHT, R = DUBINS_RIGHT;
    if (ty[0] == L && ty[1] == S && ty[2] == L) c.word = DubinsWord::LSL;
    else if (ty[0] == R && ty[1] == S && ty[2] == R) c.word = DubinsWord::RSR;
    else if (ty[0] == L && ty[1] == S && ty[2] == R) c.word = DubinsWord::LSR;
    else if (ty[0] == R && ty[1] == S && ty[2] == L) c.word = DubinsWord::RSL;
    else if (ty[0] == R && ty[1] == L && ty[2] == R) c.word = DubinsWord::RLR;
    else c.word = DubinsWord::LRL;
    c.segment = {path.length_[0], path.length_[1], path.length_[2]};
    set_pose(state, c.at(t * c.length()));
  }

 private:
  double check_spacing_;
};

class FieldValidity : public ob::StateValidityChecker {
 public:
  FieldValidity(const ob::SpaceInformationPtr& si, const CostField& cost) : ob::StateValidityChecker(si), cost_(cost) {}
  bool isValid(const ob::State* s) const override {
    const Pose p = pose_of(s);
    return !cost_.is_blocked(p.x, p.y);
  }

 private:
  const CostField& cost_;
};

// Checks the Dubins curve itself at <= check_spacing, start and end included.
class DubinsCurveValidator : public ob::MotionValidator {
 public:
  DubinsCurveValidator(const ob::SpaceInformationPtr& si, const CostField& cost, double rho, double spacing)
      : ob::MotionValidator(si), cost_(cost), rho_(rho), spacing_(spacing) {}

  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    return check(a, b, nullptr);
  }
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last_valid) const override {
    return check(a, b, &last_valid);
  }

 private:
  bool check(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>* last_valid) const {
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
  const CostField& cost_;
  double rho_;
  double spacing_;
};

// Informed RRT*'s sampler (RrtSampling::Informed in rrtstar.hpp), with its own
// locally seeded RNG: OMPL's fallback for a custom objective, the rejection
// sampler, draws from the space's default sampler, whose RNG is seeded from
// OMPL's global generator and so depends on how many RNGs other runs (other
// threads) made first.
class SeededEllipseSampler : public ob::InformedSampler {
 public:
  SeededEllipseSampler(const ob::ProblemDefinitionPtr& pdef, unsigned max_calls, const Pose& start, const Pose& goal,
                       double goal_radius, double scale, const field::Field& f, std::uint_fast32_t seed)
      : ob::InformedSampler(pdef, max_calls), start_(start), goal_(goal), r_(goal_radius), scale_(scale), f_(f) {
    rng_.setLocalSeed(seed);
  }
  bool sampleUniform(ob::State* s, const ob::Cost& max_cost) override {
    return draw(s, -std::numeric_limits<double>::infinity(), max_cost.value());
  }
  bool sampleUniform(ob::State* s, const ob::Cost& min_cost, const ob::Cost& max_cost) override {
    return draw(s, min_cost.value(), max_cost.value());
  }
  bool hasInformedMeasure() const override { return true; }
  // The (x, y) measure of the ellipse times the heading's 2 pi, at most the space's.
  double getInformedMeasure(const ob::Cost& c) const override {
    const double whole = f_.width() * f_.height() * 2 * kPi;
    if (!std::isfinite(c.value())) return whole;
    const Axes e = axes(c.value());
    return std::min(whole, kPi * e.a * e.b * 2 * kPi);
  }

 private:
  struct Axes {
    double a, b;
  };
  // Semi-axes of the ellipse with foci start and goal and major axis
  // c / scale + r, which holds every (x, y) with bound(x, y) <= c.
  Axes axes(double c) const {
    const double a = 0.5 * (c / scale_ + r_);
    const double half_focal = 0.5 * std::hypot(goal_.x - start_.x, goal_.y - start_.y);
    return {a, std::sqrt(std::max(0.0, a * a - half_focal * half_focal))};
  }
  // The lower bound on the cost of a path through (x, y) to the goal disc:
  // its length is at least the chord to (x, y) plus the distance on to the
  // disc, and every metre costs at least scale = 1 + alpha * min c.
  double bound(double x, double y) const {
    return scale_ *
           (std::hypot(x - start_.x, y - start_.y) + std::max(std::hypot(x - goal_.x, y - goal_.y) - r_, 0.0));
  }
  bool draw(ob::State* s, double min_c, double max_c) {
    const double x0 = f_.x0(), x1 = f_.x0() + f_.width(), y0 = f_.y0(), y1 = f_.y0() + f_.height();
    const bool bounded = std::isfinite(max_c);
    const Axes e = bounded ? axes(max_c) : Axes{0, 0};
    // Ellipse draws only pay when the ellipse is smaller than the field.
    const bool in_ellipse = bounded && kPi * e.a * e.b < (x1 - x0) * (y1 - y0);
    const double cx = 0.5 * (start_.x + goal_.x), cy = 0.5 * (start_.y + goal_.y);
    const double phi = std::atan2(goal_.y - start_.y, goal_.x - start_.x);
    const double cp = std::cos(phi), sp = std::sin(phi);
    for (unsigned k = 0; k < numIters_; ++k) {
      double x, y;
      if (in_ellipse) {
        // Uniform in the unit disc (sqrt of a uniform radius fraction), stretched and turned.
        const double rho = std::sqrt(rng_.uniform01()), t = rng_.uniformReal(-kPi, kPi);
        const double u = e.a * rho * std::cos(t), v = e.b * rho * std::sin(t);
        x = cx + cp * u - sp * v;
        y = cy + sp * u + cp * v;
      } else {
        x = rng_.uniformReal(x0, x1);
        y = rng_.uniformReal(y0, y1);
      }
      const double h = rng_.uniformReal(-kPi, kPi);
      if (x < x0 || x > x1 || y < y0 || y > y1) continue;
      const double b = bound(x, y);
      if (bounded && (b > max_c || b < min_c)) continue;
      set_pose(s, {x, y, h});
      return true;
    }
    return false;
  }
  Pose start_, goal_;
  double r_;
  double scale_;
  const field::Field& f_;
  ompl::RNG rng_;
};

// What Informed RRT*'s sampler needs beyond the problem definition.
struct InformedSetting {
  Pose start, goal;
  double goal_radius;
  double scale;  // 1 + alpha * the smallest dilated complexity: the least a metre can cost
  std::uint_fast32_t seed;
};

// Cost of a motion: the PathObjective of its Dubins curve on the dilated
// field (path_objective.hpp: trapezoid, step <= cost_spacing).
class ComplexityObjective : public ob::OptimizationObjective {
 public:
  ComplexityObjective(const ob::SpaceInformationPtr& si, const CostField& cost, double alpha, double rho,
                      double spacing, std::optional<InformedSetting> informed)
      : ob::OptimizationObjective(si),
        cost_(cost),
        objective_(alpha),
        rho_(rho),
        spacing_(spacing),
        informed_(informed) {
    description_ = "Dubins length + alpha * accumulated complexity";
    setCostThreshold(ob::Cost(0.0));  // never "satisfied": run the whole budget
  }
  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* a, const ob::State* b) const override {
    return ob::Cost(objective_.curve(dubins_shortest(pose_of(a), pose_of(b), rho_), cost_.dilated(), spacing_));
  }
  // Admissible: the Dubins length is at least the chord and c >= 0.
  ob::Cost motionCostHeuristic(const ob::State* a, const ob::State* b) const override {
    const Pose p = pose_of(a), q = pose_of(b);
    return ob::Cost(std::hypot(q.x - p.x, q.y - p.y));
  }
  ob::InformedSamplerPtr allocInformedStateSampler(const ob::ProblemDefinitionPtr& pdef,
                                                   unsigned int max_calls) const override {
    if (!informed_) throw ompl::Exception("ComplexityObjective: informed sampling was not configured");
    const InformedSetting& i = *informed_;
    return std::make_shared<SeededEllipseSampler>(pdef, max_calls, i.start, i.goal, i.goal_radius, i.scale,
                                                  cost_.dilated(), i.seed);
  }

 private:
  const CostField& cost_;
  PathObjective objective_;
  double rho_;
  double spacing_;
  std::optional<InformedSetting> informed_;
};

// Uniform SE2 sampler with its own locally seeded RNG.
class SeededSe2Sampler : public ob::StateSampler {
 public:
  SeededSe2Sampler(const ob::StateSpace* space, std::uint_fast32_t seed, const CostField& cost)
      : ob::StateSampler(space), f_(cost.dilated()) {
    rng_.setLocalSeed(seed);
  }
  void sampleUniform(ob::State* s) override {
    const double x = rng_.uniformReal(f_.x0(), f_.x0() + f_.width());
    const double y = rng_.uniformReal(f_.y0(), f_.y0() + f_.height());
    const double h = rng_.uniformReal(-kPi, kPi);
    set_pose(s, {x, y, h});
  }
  void sampleUniformNear(ob::State* s, const ob::State* near, double distance) override {
    const Pose n = pose_of(near);
    set_pose(s, {clamp_x(rng_.uniformReal(n.x - distance, n.x + distance)),
                 clamp_y(rng_.uniformReal(n.y - distance, n.y + distance)),
                 rng_.uniformReal(n.heading - distance, n.heading + distance)});
  }
  void sampleGaussian(ob::State* s, const ob::State* mean, double sd) override {
    const Pose n = pose_of(mean);
    set_pose(s, {clamp_x(rng_.gaussian(n.x, sd)), clamp_y(rng_.gaussian(n.y, sd)), rng_.gaussian(n.heading, sd)});
  }

 private:
  double clamp_x(double x) const { return std::clamp(x, f_.x0(), f_.x0() + f_.width()); }
  double clamp_y(double y) const { return std::clamp(y, f_.y0(), f_.y0() + f_.height()); }
  const field::Field& f_;
};

// Goal: within `radius` of the goal position, any heading. Sampleable, so
// RRTstar's goal bias can draw from the disc (with its own seeded RNG).
class GoalDisc : public ob::GoalSampleableRegion {
 public:
  GoalDisc(const ob::SpaceInformationPtr& si, const Pose& goal, double radius, std::uint_fast32_t seed)
      : ob::GoalSampleableRegion(si), goal_(goal), rng_(seed) {
    setThreshold(radius);
  }
  double distanceGoal(const ob::State* s) const override {
    const Pose p = pose_of(s);
    return std::hypot(p.x - goal_.x, p.y - goal_.y);
  }
  void sampleGoal(ob::State* s) const override {
    // Uniform in the disc: sqrt of a uniform radius fraction.
    const double r = threshold_ * std::sqrt(rng_.uniform01());
    const double a = rng_.uniformReal(-kPi, kPi);
    set_pose(s, {goal_.x + r * std::cos(a), goal_.y + r * std::sin(a), rng_.uniformReal(-kPi, kPi)});
  }
  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned int>::max(); }

 private:
  Pose goal_;
  mutable ompl::RNG rng_;
};

// Nearest neighbours for a Dubins space, exact. OMPL's default for a
// non-metric space is a linear scan (O(n) Dubins curves per rewire query,
// which dominates RRT* at a few thousand nodes). PositionBuckets
// (position_buckets.hpp, tested against brute force) buckets the elements by
// position; since a Dubins curve is never shorter than the chord, the
// Euclidean distance prunes whole buckets and most candidates before the
// curve is computed. This is its face as OMPL's NearestNeighbors.
template <typename T>
class OmplPositionBuckets : public ompl::NearestNeighbors<T> {
 public:
  OmplPositionBuckets(typename PositionBuckets<T>::PositionFn position, const field::Field& f, double bucket_m)
      : buckets_(std::move(position), [this](const T& a, const T& b) { return this->distFun_(a, b); }, f, bucket_m) {}
  OmplPositionBuckets(const OmplPositionBuckets&) = delete;  // the distance refers to this object
  OmplPositionBuckets& operator=(const OmplPositionBuckets&) = delete;
  bool reportsSortedResults() const override { return true; }
  void clear() override { buckets_.clear(); }
  void add(const T& data) override { buckets_.add(data); }
  bool remove(const T& data) override { return buckets_.remove(data); }
  T nearest(const T& data) const override {
    std::vector<T> nbh;
    buckets_.nearest_k(data, 1, nbh);
    if (nbh.empty()) throw ompl::Exception("No elements found in nearest neighbors data structure");
    return nbh.front();
  }
  void nearestK(const T& data, std::size_t k, std::vector<T>& nbh) const override { buckets_.nearest_k(data, k, nbh); }
  void nearestR(const T& data, double radius, std::vector<T>& nbh) const override {
    buckets_.nearest_r(data, radius, nbh);
  }
  std::size_t size() const override { return buckets_.size(); }
  void list(std::vector<T>& data) const override { data = buckets_.elements(); }

 private:
  PositionBuckets<T> buckets_;
};

// The tree path to the goal pose: tree state, then one exact Dubins curve.
struct GoalConnection {
  std::vector<const ob::State*> states;  // start ... tree state (the goal pose is not among them)
  double cost = std::numeric_limits<double>::infinity();
};

// RRTstar whose own RNG (goal-bias draws) is seeded locally per run, with
// the bucketed exact neighbour search.
class SeededRRTstar : public og::RRTstar {
 public:
  SeededRRTstar(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed, const field::Field& f, double bucket_m)
      : og::RRTstar(si), field_(f), bucket_m_(bucket_m) {
    rng_.setLocalSeed(seed);
  }
  void setup() override {
    if (!nn_)
      nn_ = std::make_shared<OmplPositionBuckets<Motion*>>(
          [](Motion* const& m) { return pose_of(m->state).position(); }, field_, bucket_m_);
    og::RRTstar::setup();
  }

  // OMPL's solution ends at whichever tree state entered the goal disc, up to
  // its radius short of the goal, which would hand RRT* that stretch for free
  // against A*. Instead: over every tree state within `radius` of the goal
  // (the goal disc's states among them), the cheapest collision-free tree
  // cost + Dubins curve to the goal pose, costed with the same objective.
  // Ties keep the earlier-inserted state, so the choice is deterministic.
  GoalConnection connect_to_goal(const ob::State* goal, double radius) const {
    std::vector<Motion*> motions;
    nn_->list(motions);
    const Pose g = pose_of(goal);
    const Motion* best = nullptr;
    GoalConnection out;
    for (const Motion* m : motions) {
      const Pose p = pose_of(m->state);
      if (std::hypot(p.x - g.x, p.y - g.y) > radius) continue;
      // The chord bounds both the curve's length and its cost from below.
      if (m->cost.value() + std::hypot(p.x - g.x, p.y - g.y) >= out.cost) continue;
      const double total = opt_->combineCosts(m->cost, opt_->motionCost(m->state, goal)).value();
      if (total >= out.cost || !si_->checkMotion(m->state, goal)) continue;
      out.cost = total;
      best = m;
    }
    for (const Motion* m = best; m; m = m->parent) out.states.push_back(m->state);
    std::reverse(out.states.begin(), out.states.end());
    return out;
  }

 private:
  const field::Field& field_;
  double bucket_m_;
};

void check_options(const RrtStarOptions& o) {
  check_alpha(o.alpha);
  const auto positive = [](double v, const char* name, const char* unit) {
    if (!std::isfinite(v) || v <= 0)
      throw io::InputError("RRT*", std::string(name) + " = " + io::format_number(v),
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
    throw io::InputError("RRT*", "check spacing = " + io::format_number(o.check_spacing), "at most 1 metre");
  if (!(o.goal_bias >= 0 && o.goal_bias <= 1))
    throw io::InputError("RRT*", "goal bias = " + io::format_number(o.goal_bias), "a probability in [0,1]");
  if (o.iterations == 0) throw io::InputError("RRT*", "iterations = 0", "a budget of at least 1 iteration");
  if (o.sampling == RrtSampling::Informed && o.objective != RrtObjective::Complexity)
    throw io::InputError("RRT*", "informed sampling with the path-length objective", "the complexity objective");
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
  result.cost = std::numeric_limits<double>::infinity();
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

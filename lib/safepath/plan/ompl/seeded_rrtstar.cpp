#include "safepath/plan/ompl/seeded_rrtstar.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "safepath/plan/ompl/neighbours.hpp"
#include "safepath/plan/ompl/space.hpp"

namespace safepath::plan::ompl_adapters {

SeededRRTstar::SeededRRTstar(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed, const field::Field& f,
                             double bucket_m)
    : ompl::geometric::RRTstar(si), field_(f), bucket_m_(bucket_m) {
  rng_.setLocalSeed(seed);
}

void SeededRRTstar::setup() {
  if (!nn_)
    nn_ = std::make_shared<OmplPositionBuckets<Motion*>>(
        [](Motion* const& m) { return pose_of(m->state).position(); }, field_, bucket_m_);
  ompl::geometric::RRTstar::setup();
}

GoalConnection SeededRRTstar::connect_to_goal(const ob::State* goal, double radius) const {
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

}  // namespace safepath::plan::ompl_adapters

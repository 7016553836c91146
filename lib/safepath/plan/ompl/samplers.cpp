#include "safepath/plan/ompl/samplers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "safepath/core/math.hpp"
#include "safepath/field/angles.hpp"
#include "safepath/plan/ompl/space.hpp"

namespace safepath::plan::ompl_adapters {

SeededSe2Sampler::SeededSe2Sampler(const ob::StateSpace* space, std::uint_fast32_t seed, const CostField& cost)
    : ob::StateSampler(space), f_(cost.dilated()) {
  rng_.setLocalSeed(seed);
}

void SeededSe2Sampler::sampleUniform(ob::State* s) {
  const double x = rng_.uniformReal(f_.x0(), f_.x0() + f_.width());
  const double y = rng_.uniformReal(f_.y0(), f_.y0() + f_.height());
  const double h = rng_.uniformReal(-kPi, kPi);
  set_pose(s, {x, y, h});
}

void SeededSe2Sampler::sampleUniformNear(ob::State* s, const ob::State* near, double distance) {
  const Pose n = pose_of(near);
  set_pose(s, {clamp_x(rng_.uniformReal(n.x - distance, n.x + distance)),
               clamp_y(rng_.uniformReal(n.y - distance, n.y + distance)),
               rng_.uniformReal(n.heading - distance, n.heading + distance)});
}

void SeededSe2Sampler::sampleGaussian(ob::State* s, const ob::State* mean, double sd) {
  const Pose n = pose_of(mean);
  set_pose(s, {clamp_x(rng_.gaussian(n.x, sd)), clamp_y(rng_.gaussian(n.y, sd)), rng_.gaussian(n.heading, sd)});
}

double SeededSe2Sampler::clamp_x(double x) const { return std::clamp(x, f_.x0(), f_.x0() + f_.width()); }
double SeededSe2Sampler::clamp_y(double y) const { return std::clamp(y, f_.y0(), f_.y0() + f_.height()); }

SeededEllipseSampler::SeededEllipseSampler(const ob::ProblemDefinitionPtr& pdef, unsigned max_calls,
                                           const InformedSetting& setting, const field::Field& f)
    : ob::InformedSampler(pdef, max_calls),
      start_(setting.start),
      goal_(setting.goal),
      r_(setting.goal_radius),
      scale_(setting.scale),
      f_(f) {
  rng_.setLocalSeed(setting.seed);
}

bool SeededEllipseSampler::sampleUniform(ob::State* s, const ob::Cost& max_cost) {
  return draw(s, -kInf, max_cost.value());
}

bool SeededEllipseSampler::sampleUniform(ob::State* s, const ob::Cost& min_cost, const ob::Cost& max_cost) {
  return draw(s, min_cost.value(), max_cost.value());
}

double SeededEllipseSampler::getInformedMeasure(const ob::Cost& c) const {
  const double whole = f_.width() * f_.height() * 2 * kPi;
  if (!std::isfinite(c.value())) return whole;
  const Axes e = axes(c.value());
  return std::min(whole, kPi * e.a * e.b * 2 * kPi);
}

// Semi-axes of the ellipse with foci start and goal and major axis
// c / scale + r, which holds every (x, y) with bound(x, y) <= c.
SeededEllipseSampler::Axes SeededEllipseSampler::axes(double c) const {
  const double a = 0.5 * (c / scale_ + r_);
  const double half_focal = 0.5 * std::hypot(goal_.x - start_.x, goal_.y - start_.y);
  return {a, std::sqrt(std::max(0.0, a * a - half_focal * half_focal))};
}

// The lower bound on the cost of a path through (x, y) to the goal disc:
// its length is at least the chord to (x, y) plus the distance on to the
// disc, and every metre costs at least scale = 1 + alpha * min c.
double SeededEllipseSampler::bound(double x, double y) const {
  return scale_ * (std::hypot(x - start_.x, y - start_.y) + std::max(std::hypot(x - goal_.x, y - goal_.y) - r_, 0.0));
}

bool SeededEllipseSampler::draw(ob::State* s, double min_c, double max_c) {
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

}  // namespace safepath::plan::ompl_adapters

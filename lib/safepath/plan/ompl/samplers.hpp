#pragma once
// safepath: internal (OMPL state samplers; not installed)
// The tree's samplers, each with its own RNG seeded from the run's seed, so a
// run draws the same states in any process and under --jobs (OMPL's default
// samplers seed from its global generator, which depends on how many RNGs
// other runs made first; docs/design.md §3.1).
#include <cstdint>

#include <ompl/base/StateSampler.h>
#include <ompl/base/samplers/InformedStateSampler.h>
#include <ompl/util/RandomNumbers.h>

#include "safepath/field/field.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/path.hpp"

namespace safepath::plan::ompl_adapters {

// RRT*'s sampler: uniform over the field in x and y, any heading.
class SeededSe2Sampler : public ompl::base::StateSampler {
 public:
  SeededSe2Sampler(const ompl::base::StateSpace* space, std::uint_fast32_t seed, const CostField& cost);
  void sampleUniform(ompl::base::State* s) override;
  void sampleUniformNear(ompl::base::State* s, const ompl::base::State* near, double distance) override;
  void sampleGaussian(ompl::base::State* s, const ompl::base::State* mean, double sd) override;

 private:
  double clamp_x(double x) const;
  double clamp_y(double y) const;
  const field::Field& f_;
};

// What Informed RRT*'s sampler needs beyond the problem definition.
struct InformedSetting {
  Pose start, goal;
  double goal_radius;
  double scale;  // 1 + alpha * the smallest dilated complexity: the least a metre can cost
  std::uint_fast32_t seed;
};

// Informed RRT*'s sampler (RrtSampling::Informed in rrtstar.hpp): uniform in
// the ellipse that holds every state through which a path could still beat
// the best cost, rejected against the cost bound and the field. OMPL's
// fallback for a custom objective, the rejection sampler, would draw from the
// space's default sampler and its globally seeded RNG.
class SeededEllipseSampler : public ompl::base::InformedSampler {
 public:
  SeededEllipseSampler(const ompl::base::ProblemDefinitionPtr& pdef, unsigned max_calls, const InformedSetting& setting,
                       const field::Field& f);
  bool sampleUniform(ompl::base::State* s, const ompl::base::Cost& max_cost) override;
  bool sampleUniform(ompl::base::State* s, const ompl::base::Cost& min_cost, const ompl::base::Cost& max_cost) override;
  bool hasInformedMeasure() const override { return true; }
  // The (x, y) measure of the ellipse times the heading's 2 pi, at most the space's.
  double getInformedMeasure(const ompl::base::Cost& c) const override;

 private:
  struct Axes {
    double a, b;
  };
  Axes axes(double c) const;
  double bound(double x, double y) const;
  bool draw(ompl::base::State* s, double min_c, double max_c);
  Pose start_, goal_;
  double r_;
  double scale_;
  const field::Field& f_;
  ompl::RNG rng_;
};

}  // namespace safepath::plan::ompl_adapters

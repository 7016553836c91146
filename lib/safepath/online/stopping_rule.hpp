#pragma once
// When the online survey knows its safe path (docs/design.md §4.11): the
// current best plan's posterior probability of crossing an obstacle is below
// epsilon AND its relative cost spread (sd / mean of its cost over posterior
// draws) is below delta AND at least `sensed` of its corridor (the cells
// within the dilation radius of the plan) has been sensed. The last clause
// keeps the rule's epsilon honest: the GP's prior mean calls unseen ground
// free, so a plan across ground no leg has seen drew a crossing probability
// of 0 there, whatever lay on it.
#include <string>

#include "safepath/field/field.hpp"
#include "safepath/online/path_posterior.hpp"
#include "safepath/plan/path.hpp"
#include "safepath/core/settings.hpp"

namespace safepath::online {

struct StoppingRule {
  double epsilon = 0.05;  // crossing probability
  double delta = 0.02;    // relative cost spread
  double sensed = 0.95;   // share of the plan's corridor sensed (0: not asked)
};

template <class V, class S>
core::if_settings<S, StoppingRule> describe(V& v, S& c) {
  v.setting("epsilon", c.epsilon, "crossing probability");
  v.setting("delta", c.delta, "relative cost spread");
  v.setting("sensed", c.sensed, "share of the plan's corridor sensed");
}

inline bool rule_met(const StoppingRule& rule, double crossing_probability, double relative_spread,
                     double corridor_sensed) {
  return crossing_probability < rule.epsilon && relative_spread < rule.delta && corridor_sensed >= rule.sensed;
}
inline bool rule_met(const StoppingRule& rule, const PathPosterior& p, double corridor_sensed) {
  return rule_met(rule, p.crossing_probability, p.relative_spread(), corridor_sensed);
}

// The share of the cells within `radius_m` of `path` (its vertices and every
// metre between them) that lie within one cell of a sensed cell of
// `coverage` (1 where a sonar sample fell: survey::SonarRecord::coverage);
// the one-cell reach closes the gaps oblique legs leave between samples 1 m
// apart. 1 for an empty path.
double corridor_sensed(const plan::Path& path, const field::Field& coverage, double radius_m);

// Throws core::InputError naming the flag unless 0 < epsilon <= 1, delta > 0
// (finite) and 0 <= sensed <= 1.
void check_rule(const StoppingRule& rule, const std::string& epsilon_flag = "--epsilon",
                const std::string& delta_flag = "--delta", const std::string& sensed_flag = "--sensed");

}  // namespace safepath::online

#pragma once
// When the online survey knows its safe path (docs/design.md §4.11): the
// current best plan's posterior probability of crossing an obstacle is below
// epsilon AND its relative cost spread (sd / mean of its cost over posterior
// draws) is below delta.
#include <string>

#include "safepath/online/path_posterior.hpp"

namespace safepath::online {

struct StoppingRule {
  double epsilon = 0.05;  // crossing probability
  double delta = 0.02;    // relative cost spread
};

inline bool rule_met(const StoppingRule& rule, double crossing_probability, double relative_spread) {
  return crossing_probability < rule.epsilon && relative_spread < rule.delta;
}
inline bool rule_met(const StoppingRule& rule, const PathPosterior& p) {
  return rule_met(rule, p.crossing_probability, p.relative_spread());
}

// Throws core::InputError naming the flag unless 0 < epsilon <= 1 and delta > 0 (finite).
void check_rule(const StoppingRule& rule, const std::string& epsilon_flag = "--epsilon",
                const std::string& delta_flag = "--delta");

}  // namespace safepath::online

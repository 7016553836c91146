#include "safepath/online/stopping_rule.hpp"

#include <cmath>
#include <string>

#include "safepath/core/error.hpp"

namespace safepath::online {

void check_rule(const StoppingRule& rule, const std::string& epsilon_flag, const std::string& delta_flag) {
  if (!(rule.epsilon > 0 && rule.epsilon <= 1))
    throw core::InputError(epsilon_flag, std::to_string(rule.epsilon), "a crossing probability in (0, 1]");
  if (!(rule.delta > 0) || !std::isfinite(rule.delta))
    throw core::InputError(delta_flag, std::to_string(rule.delta), "a relative cost spread > 0");
}

}  // namespace safepath::online

#include "safepath/survey/lawnmower.hpp"

#include <string>

#include "safepath/core/error.hpp"

namespace safepath::survey {

LawnmowerSurvey::LawnmowerSurvey(const field::Field& truth, const SurveyConfig& config) : record_(truth, config) {
  x_first_ = truth.x0() + config.first_leg_offset_m;
  num_legs_ = 0;
  while (leg_x(num_legs_) < truth.x0() + truth.width()) ++num_legs_;
}

Leg LawnmowerSurvey::leg(int k) const {
  const field::Field& f = record_.truth();
  const field::Point south{leg_x(k), f.y0()}, north{leg_x(k), f.y0() + f.height()};
  return leg_northbound(k) ? Leg{south, north} : Leg{north, south};
}

bool LawnmowerSurvey::advance() {
  if (finished()) return false;
  record_.sense(leg(turns_done_), turns_done_);
  ++turns_done_;
  return true;
}

void LawnmowerSurvey::advance_to(int turn) {
  while (turns_done_ < turn && advance()) {
  }
}

int last_turn(int turns, int num_legs, const std::string& scenario) {
  if (turns > num_legs)
    throw core::InputError("--turns", std::to_string(turns),
                         "at most " + std::to_string(num_legs) + ", the legs of the survey over scenario " + scenario +
                             " (0 = the whole survey)");
  return turns > 0 ? turns : num_legs;
}

}  // namespace safepath::survey

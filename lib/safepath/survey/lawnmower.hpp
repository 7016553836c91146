#pragma once
// Simulated AUV lawnmower (boustrophedon) survey with a side-scan sonar
// (docs/design.md §4.2, paper §II-B): north–south legs, each sensed by the side-scan
// sonar of side_scan.hpp. A "turn" is the
// end of one leg, so after turn t the survey has run t legs.
#include <string>
#include <vector>

#include "safepath/field/field.hpp"
#include "safepath/survey/side_scan.hpp"
#include "safepath/survey/survey_config.hpp"

namespace safepath::survey {

class LawnmowerSurvey {
 public:
  LawnmowerSurvey(const field::Field& truth, const SurveyConfig& config);

  // Legs needed to cover the field: the track runs from the first offset
  // while it is still inside the field.
  int num_legs() const { return num_legs_; }
  int turns_done() const { return turns_done_; }
  bool finished() const { return turns_done_ >= num_legs_; }

  // Runs the next leg; returns false (and does nothing) once all legs are done.
  bool advance();
  // Runs legs until `turn` legs are done (or the survey is finished).
  void advance_to(int turn);

  // Easting of leg k's track; legs alternate north-bound and south-bound.
  double leg_x(int k) const { return x_first_ + k * record_.config().lane_spacing_m; }
  bool leg_northbound(int k) const { return k % 2 == 0; }

  // Leg k as flown: north-bound legs from the south edge, south-bound from the north.
  Leg leg(int k) const;

  const std::vector<SonarSample>& samples() const { return record_.samples(); }
  // Binned observations so far (bin means at bin centres), or with
  // bin_size_m = 0 every sample so far, in survey order.
  Observations observations() const { return record_.observations(); }
  // 1 where a cell has received at least one sonar sample, else 0.
  const field::Field& coverage() const { return record_.coverage(); }
  const SurveyConfig& config() const { return record_.config(); }

 private:
  SonarRecord record_;
  double x_first_;
  int num_legs_;
  int turns_done_ = 0;
};

// The last turn a run of `turns` turns reaches (0 = the whole survey of
// `num_legs` legs). A count beyond the survey is an InputError naming --turns
// and the scenario, never clamped to the whole survey (issue 32).
int last_turn(int turns, int num_legs, const std::string& scenario);

}  // namespace safepath::survey

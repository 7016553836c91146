#pragma once
// A survey flown leg by leg wherever a strategy sends it (docs/design.md
// §4.11): straight legs of any position and heading inside the field, each
// sensed by the side-scan sonar (side_scan.hpp), joined by straight transits
// that are flown and counted but not sensed. The survey distance is
// everything the AUV flies, transits included.
#include <vector>

#include "safepath/field/field.hpp"
#include "safepath/survey/side_scan.hpp"
#include "safepath/survey/survey_config.hpp"

namespace safepath::survey {

class OnlineSurvey {
 public:
  // The AUV starts at `launch` (inside the field).
  OnlineSurvey(const field::Field& truth, const SurveyConfig& config, const field::Point& launch);

  // Transits from the current position to leg.from, then flies and senses the
  // leg. Throws core::InputError if either end lies outside the field.
  void fly(const Leg& leg);

  int legs_flown() const { return static_cast<int>(legs_.size()); }
  const std::vector<Leg>& legs() const { return legs_; }
  const field::Point& position() const { return position_; }
  double distance_m() const { return sensed_m_ + transit_m_; }
  double sensed_m() const { return sensed_m_; }
  double transit_m() const { return transit_m_; }

  const std::vector<SonarSample>& samples() const { return record_.samples(); }
  Observations observations() const { return record_.observations(); }
  const field::Field& coverage() const { return record_.coverage(); }
  const SurveyConfig& config() const { return record_.config(); }
  // The field's grid with every value 0: its geometry, without the truth.
  const field::Field& extent() const { return extent_; }

 private:
  SonarRecord record_;
  field::Field extent_;
  field::Point position_;
  std::vector<Leg> legs_;
  double sensed_m_ = 0.0, transit_m_ = 0.0;
};

}  // namespace safepath::survey

#pragma once
// Simulated AUV lawnmower (boustrophedon) survey with a side-scan sonar
// (docs/design.md §4.2, paper §II-B): north–south legs; each ping sees the seabed on both
// sides between the occluded near range and the maximum range. A "turn" is the
// end of one leg, so after turn t the survey has run t legs.
#include <cstdint>
#include <optional>
#include <vector>

#include <string>

#include "safepath/field/field.hpp"
#include "safepath/survey/binning.hpp"

namespace safepath::survey {

struct SurveyConfig {
  double lane_spacing_m = 5.0;      // distance between adjacent legs
  double first_leg_offset_m = 2.5;  // first leg's distance east of the field's west edge
  double min_range_m = 10.0;        // sonar occlusion under the vehicle (paper: 10 m)
  double max_range_m = 20.0;        // sonar maximum range (paper: 20 m)
  double ping_spacing_m = 1.0;      // along-track
  double sample_spacing_m = 1.0;    // across-track
  double noise_fraction = 1e-4;     // uniform ±0.01 % of the field's maximum (paper)
  double bin_size_m = 5.0;          // square bins the GP sees; 0 = every sample, unbinned
  std::uint64_t seed = 1;           // sensor noise
};

// Every setting of `config` that changes what a survey observes (all but the
// seed, which each unit of work names itself), as text for a unit store's
// settings key: a new field here must appear there, or stale units would be
// reused.
std::string settings_key(const SurveyConfig& config);

struct SonarSample {
  double x, y, value;
  int leg;  // 0-based leg that saw it
};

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
  double leg_x(int k) const { return x_first_ + k * config_.lane_spacing_m; }
  bool leg_northbound(int k) const { return k % 2 == 0; }

  const std::vector<SonarSample>& samples() const { return samples_; }
  // Binned observations so far (bin means at bin centres), or with
  // bin_size_m = 0 every sample so far, in survey order.
  Observations observations() const;
  // 1 where a cell has received at least one sonar sample, else 0.
  const field::Field& coverage() const { return coverage_; }
  const SurveyConfig& config() const { return config_; }

 private:
  field::Field truth_;  // a copy: the survey must not dangle if the caller's field goes away
  SurveyConfig config_;
  double x_first_;
  int num_legs_;
  int turns_done_ = 0;
  double noise_amplitude_;
  std::vector<SonarSample> samples_;
  std::optional<BinGrid> bins_;  // none when unbinned
  field::Field coverage_;
};

// The last turn a run of `turns` turns reaches (0 = the whole survey of
// `num_legs` legs). A count beyond the survey is an InputError naming --turns
// and the scenario, never clamped to the whole survey (issue 32).
int last_turn(int turns, int num_legs, const std::string& scenario);

}  // namespace safepath::survey

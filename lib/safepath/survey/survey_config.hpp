#pragma once
// The survey's sonar and binning settings (docs/design.md §4.2, paper §II-B).
#include <cstdint>
#include <string>

namespace safepath::survey {

struct SurveyConfig {
  double lane_spacing_m = 5.0;      // distance between adjacent lawnmower legs
  double first_leg_offset_m = 2.5;  // first lawnmower leg's distance east of the field's west edge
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

}  // namespace safepath::survey

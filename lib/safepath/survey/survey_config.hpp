#pragma once
// The survey's sonar and binning settings (docs/design.md §4.2, paper §II-B).
#include <cstdint>
#include <string>

#include "safepath/core/settings.hpp"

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

// Each field once, for the unit keys and the manifest (core/settings.hpp).
template <class V, class S>
core::if_settings<S, SurveyConfig> describe(V& v, S& c) {
  v.setting("lane_spacing_m", c.lane_spacing_m, "distance between adjacent lawnmower legs, m");
  v.setting("first_leg_offset_m", c.first_leg_offset_m, "first leg's distance east of the west edge, m");
  v.setting("min_range_m", c.min_range_m, "sonar occlusion under the vehicle, m");
  v.setting("max_range_m", c.max_range_m, "sonar maximum range, m");
  v.setting("ping_spacing_m", c.ping_spacing_m, "along-track sample spacing, m");
  v.setting("sample_spacing_m", c.sample_spacing_m, "across-track sample spacing, m");
  v.setting("noise_fraction", c.noise_fraction, "sensor noise amplitude as a share of the field's maximum");
  v.setting("bin_size_m", c.bin_size_m, "square bins the GP sees, m (0: every sample)");
  v.unit("seed", c.seed, "sensor noise");
}

}  // namespace safepath::survey

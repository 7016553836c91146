#pragma once
// The side-scan sonar of docs/design.md §4.2, along any straight leg: what
// both the lawnmower and the online survey strategies (docs/design.md §4.11)
// observe. A leg is sensed; the transit between legs is flown but not sensed
// (side-scan records taken while turning are distorted and discarded).
#include <optional>
#include <vector>

#include "safepath/field/field.hpp"
#include "safepath/survey/binning.hpp"
#include "safepath/survey/survey_config.hpp"

namespace safepath::survey {

// A straight survey leg, flown from `from` to `to` (metres).
struct Leg {
  field::Point from, to;
  double length() const;
};

struct SonarSample {
  double x, y, value;
  int leg;  // 0-based index of the leg that saw it
};

// Everything a survey has sensed: the samples, their bins and the coverage.
//
// Pings lie every ping_spacing_m along a leg's line, at (k + 1/2) spacings
// from its anchor: the end with the smaller northing (the western end of an
// east-west leg), so a leg and its reverse ping the same points, in opposite
// orders. Each ping samples both sides at min_range_m, min_range_m +
// sample_spacing_m, ... max_range_m across track, the side towards the east
// first (the south side first for an east-west leg). Samples outside the
// field or on its east or north edge are dropped. Noise is uniform in
// ±noise_fraction · max(truth), drawn per candidate sample from a generator
// seeded by (seed, leg index) only, so a survey's values do not depend on how
// it is advanced.
class SonarRecord {
 public:
  SonarRecord(const field::Field& truth, const SurveyConfig& config);

  // Senses `leg` as leg number `leg_index` (its noise stream).
  void sense(const Leg& leg, int leg_index);

  const std::vector<SonarSample>& samples() const { return samples_; }
  // Binned observations so far (bin means at bin centres), or with
  // bin_size_m = 0 every sample so far, in survey order.
  Observations observations() const;
  // 1 where a cell has received at least one sonar sample, else 0.
  const field::Field& coverage() const { return coverage_; }
  const SurveyConfig& config() const { return config_; }
  const field::Field& truth() const { return truth_; }

 private:
  field::Field truth_;  // a copy: the record must not dangle if the caller's field goes away
  SurveyConfig config_;
  double noise_amplitude_;
  std::vector<SonarSample> samples_;
  std::optional<BinGrid> bins_;  // none when unbinned
  field::Field coverage_;
};

// Throws core::InputError naming the setting unless `config` is usable.
const SurveyConfig& validated(const SurveyConfig& config);

}  // namespace safepath::survey

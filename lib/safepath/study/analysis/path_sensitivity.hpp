#pragma once
// How much the executed-vs-planned comparison (the paper's P5–P7) depends on
// choices the paper leaves open: the hull (its turning circle, and with it
// RRT*'s Dubins radius), the LOS acceptance distance and the dilation
// (docs/design.md §4.5). Reads paths_sensitivity.csv, written by the path study.
#include <string>
#include <vector>

#include "safepath/study/analysis/claims.hpp"

namespace safepath::study {

// One sensitivity setting and what it gave.
struct SensitivitySetting {
  double vessel_length_m = 0, switch_distance_m = 0, dilation_m = 0, turning_radius_m = 0;
  double alpha = 0;  // the weight every run of the setting planned with (path_study --sensitivity-alpha)
  std::string label;  // "6 m hull, R = 0 m" (+ ", dilation 0 m" when not the main one)
  // Per planner: (executed − planned) / planned in %, averaged over scenarios
  // for each seed, then mean / sd / min / max over seeds.
  struct Gap {
    std::string planner;
    MeanSd length, cost, complexity_gp, complexity_truth;  // with min and max over seeds
    std::size_t runs = 0, reached = 0;  // executed runs, and those that reached the goal
  };
  std::vector<Gap> gaps;
  std::vector<ClaimCheck> claims;  // P5–P7 on this setting's rows
};

// The settings in the order they first appear in the CSV.
std::vector<SensitivitySetting> read_sensitivity(const std::string& sensitivity_csv);

}  // namespace safepath::study

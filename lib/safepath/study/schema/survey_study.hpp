#pragma once
// The online survey study's CSVs (study/run/survey_study.cpp writes them,
// study/analysis/survey_summary.cpp reads them; docs/design.md §4.11). An enum
// of each CSV's columns and the schema naming them in the same order
// (kernel_rmse.hpp).
#include "safepath/io/csv.hpp"

namespace safepath::study::schema {

// survey_study.csv: one row per scenario x field x kernel x strategy x leg
// flown, from leg 0 (the plan before any data); beside the strategies, the
// straight baseline's one row per field and kernel (strategy kStraight).
// "nan" means no value: the rule's three statistics on leg 0 (not read
// without data) and on the straight row, which also has no rmse and no
// corridor_sensed (no model, no survey).
namespace survey_study {
// The start-goal line with no survey and no model, the baseline beside every strategy.
inline constexpr const char* kStraight = "straight";
enum Column : std::size_t {
  scenario, field, seed, kernel, strategy, legs, distance_m, transit_m, fraction_of_lawnmower, rmse, planned,
  crossing_probability, path_crossing_probability, relative_spread, rule_met, safety, cost, oracle_cost,
  relative_regret, unsafe_m, margin_m, corridor_sensed
};
inline const io::CsvSchema& schema() {
  static const io::CsvSchema s(
      "survey_study.csv",
      {"scenario", "field", "seed", "kernel", "strategy", "legs", "distance_m", "transit_m", "fraction_of_lawnmower",
       "rmse", "planned", "crossing_probability", "path_crossing_probability", "relative_spread", "rule_met", "safety",
       "cost", "oracle_cost", "relative_regret", "unsafe_m", "margin_m", "corridor_sensed"});
  return s;
}
}  // namespace survey_study

// survey_tracks.csv: the legs flown, one row each; end = why the survey ended.
namespace survey_tracks {
enum Column : std::size_t { scenario, field, seed, kernel, strategy, leg, from_x, from_y, to_x, to_y, end };
inline const io::CsvSchema& schema() {
  static const io::CsvSchema s("survey_tracks.csv", {"scenario", "field", "seed", "kernel", "strategy", "leg",
                                                     "from_x", "from_y", "to_x", "to_y", "end"});
  return s;
}
}  // namespace survey_tracks

// survey_plans.csv: the plans the figures draw (at the stop and the last), one row per vertex.
namespace survey_plans {
enum Column : std::size_t { scenario, field, seed, kernel, strategy, plan, legs, vertex, x, y };
inline const io::CsvSchema& schema() {
  static const io::CsvSchema s("survey_plans.csv", {"scenario", "field", "seed", "kernel", "strategy", "plan", "legs",
                                                    "vertex", "x", "y"});
  return s;
}
}  // namespace survey_plans

// survey_risk.csv: the risk-aware plans (plan/risk.hpp) beside the plan on
// the mean: A* on mu + kappa * sigma at the headline rule's first hold
// ("stop") and after the last leg ("final"), one row per kappa of the
// study's (kappa 0: the plan on the mean, as survey_study.csv has it),
// scored as survey_study.csv's plans are.
namespace survey_risk {
enum Column : std::size_t {
  scenario, field, seed, kernel, strategy, plan, legs, distance_m, kappa, planned, safety, cost, oracle_cost,
  relative_regret, unsafe_m, margin_m
};
inline const io::CsvSchema& schema() {
  static const io::CsvSchema s("survey_risk.csv",
                               {"scenario", "field", "seed", "kernel", "strategy", "plan", "legs", "distance_m",
                                "kappa", "planned", "safety", "cost", "oracle_cost", "relative_regret", "unsafe_m",
                                "margin_m"});
  return s;
}
}  // namespace survey_risk

// survey_study_timing.csv: seconds of each leg's GP update, plan and posterior
// (not the strategy's choice).
namespace survey_study_timing {
enum Column : std::size_t { scenario, field, seed, kernel, strategy, legs, step_s };
inline const io::CsvSchema& schema() {
  static const io::CsvSchema s("survey_study_timing.csv",
                               {"scenario", "field", "seed", "kernel", "strategy", "legs", "step_s"});
  return s;
}
}  // namespace survey_study_timing

}  // namespace safepath::study::schema

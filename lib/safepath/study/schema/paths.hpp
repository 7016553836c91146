#pragma once
// The path study's CSVs (study/run/path_study.cpp writes them; study/analysis
// and the OMPL benchmark logs read them; docs/design.md §4.6). An enum of each
// CSV's columns and the schema naming them in the same order (kernel_rmse.hpp).
#include <string>

#include "safepath/io/csv.hpp"

namespace safepath::study {
// "0.75" → "0.75", 1000 → "1000": how α appears in the CSVs, file names and tables.
inline std::string alpha_label(double alpha) { return io::format_number(alpha); }
}  // namespace safepath::study

namespace safepath::study::schema {

// paths.csv: one planned and one executed row per scenario x planner x alpha x seed.
namespace paths {
enum Column : std::size_t {
  scenario, planner, alpha, seed, phase, length_m, complexity_gp, complexity_truth, cost, mean_c, max_c, status
};
inline const io::CsvSchema& schema() {
  static const io::CsvSchema s("paths.csv", {"scenario", "planner", "alpha", "seed", "phase", "length_m",
                                             "complexity_gp", "complexity_truth", "cost", "mean_c", "max_c", "status"});
  return s;
}
}  // namespace paths

// paths_sensitivity.csv: paths.csv's columns with the setting after the seed
// (hull length, LOS acceptance distance, dilation and the hull's Dubins
// radius), so it reads as paths.csv too.
namespace paths_sensitivity {
enum Column : std::size_t {
  scenario, planner, alpha, seed, vessel_length_m, switch_distance_m, dilation_m, turning_radius_m, phase, length_m,
  complexity_gp, complexity_truth, cost, mean_c, max_c, status
};
inline const io::CsvSchema& schema() {
  static const io::CsvSchema s("paths_sensitivity.csv",
                               {"scenario", "planner", "alpha", "seed", "vessel_length_m", "switch_distance_m",
                                "dilation_m", "turning_radius_m", "phase", "length_m", "complexity_gp",
                                "complexity_truth", "cost", "mean_c", "max_c", "status"});
  return s;
}
}  // namespace paths_sensitivity

// paths_timing.csv: seconds to plan and to follow, one row per main unit.
namespace paths_timing {
enum Column : std::size_t { scenario, planner, alpha, seed, plan_s, follow_s };
inline const io::CsvSchema& schema() {
  static const io::CsvSchema s("paths_timing.csv", {"scenario", "planner", "alpha", "seed", "plan_s", "follow_s"});
  return s;
}
}  // namespace paths_timing

// paths_queries.csv: the study over each field's queries (problem/queries.hpp)
// at the headline alpha. Per field (scenario, field label, seed) and query, a
// planned and an executed row per planner, and the two baselines beside them:
// `straight` (the start-goal line) and `prior` (A* on the GP before any data,
// whose mean is 0 everywhere: the shortest grid path), planned rows only. Every
// path is held to the truth by the one scorer; cost and oracle_cost are the
// polyline form of l + alpha * chi on the dilated truth (infinite through an
// obstacle there), the oracle the query's (A* on the dilated truth).
namespace paths_queries {
enum Column : std::size_t {
  scenario, field, seed, query, hard, planner, phase, status, safety, length_m, cost, oracle_cost, relative_regret,
  unsafe_m, margin_m
};
inline const io::CsvSchema& schema() {
  static const io::CsvSchema s("paths_queries.csv",
                               {"scenario", "field", "seed", "query", "hard", "planner", "phase", "status", "safety",
                                "length_m", "cost", "oracle_cost", "relative_regret", "unsafe_m", "margin_m"});
  return s;
}
}  // namespace paths_queries

// planners.csv (study/report/path_tables.cpp writes it beside the wide
// tables): the run's planners in the figures' order, and their titles.
namespace planners {
enum Column : std::size_t { planner, title };
inline const io::CsvSchema& schema() {
  static const io::CsvSchema s("planners.csv", {"planner", "title"});
  return s;
}
}  // namespace planners

}  // namespace safepath::study::schema

#pragma once
// kernel_regret.csv (study/run/kernel_regret.cpp writes it, the kernel study
// assembles it, study/analysis/regret_summary.cpp reads it): one planned and
// one executed row per scenario x kernel x seed x checkpoint x alpha x
// planner; the columns' meaning in study/run/kernel_regret.hpp. An enum of
// the columns and the schema naming them in the same order (kernel_rmse.hpp).
#include "safepath/io/csv.hpp"

namespace safepath::study::schema::kernel_regret {

enum Column : std::size_t {
  scenario, kernel, seed, turn, rmse, alpha, planner, phase, status, safety, cost, oracle_cost, regret,
  relative_regret, unsafe_m, margin_m, complexity_truth, max_c_truth, cost_undilated, oracle_cost_undilated,
  regret_undilated, relative_regret_undilated
};
inline const io::CsvSchema& schema() {
  static const io::CsvSchema s(
      "kernel_regret.csv",
      {"scenario", "kernel", "seed", "turn", "rmse", "alpha", "planner", "phase", "status", "safety", "cost",
       "oracle_cost", "regret", "relative_regret", "unsafe_m", "margin_m", "complexity_truth", "max_c_truth",
       "cost_undilated", "oracle_cost_undilated", "regret_undilated", "relative_regret_undilated"});
  return s;
}

}  // namespace safepath::study::schema::kernel_regret

// kernel_regret_queries.csv: the regret study over each field's queries
// (problem/queries.hpp) at the headline alpha with A*: per kernel-study unit
// and checkpoint a planned and an executed row per query, and at turn 0 the
// straight and prior baselines' planned rows (the same for every kernel of a
// field). kappa: 0 for the plan on the GP's mean (the paper's) and the
// baselines, else the risk-aware plan's quantile factor (plan/risk.hpp).
// Scored as paths_queries.csv is (study/schema/paths.hpp): the polyline form
// of l + alpha * chi on the dilated truth against the query's oracle in that
// form.
namespace safepath::study::schema::kernel_regret_queries {

enum Column : std::size_t {
  scenario, kernel, seed, turn, field, query, hard, planner, kappa, phase, status, safety, length_m, cost,
  oracle_cost, relative_regret, unsafe_m, margin_m
};
inline const io::CsvSchema& schema() {
  static const io::CsvSchema s("kernel_regret_queries.csv",
                               {"scenario", "kernel", "seed", "turn", "field", "query", "hard", "planner", "kappa",
                                "phase", "status", "safety", "length_m", "cost", "oracle_cost", "relative_regret",
                                "unsafe_m", "margin_m"});
  return s;
}

}  // namespace safepath::study::schema::kernel_regret_queries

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

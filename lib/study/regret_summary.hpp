#pragma once
// Summaries of the regret study (study/kernel_regret.hpp): does a kernel with
// a lower RMSE give a safer path, and after how much survey is the path good
// enough? Read from kernel_regret.csv.
#include <cstdint>
#include <string>
#include <vector>

#include "safepath/study/claims.hpp"

namespace safepath::study {

// One row of kernel_regret.csv (read by column name).
struct RegretRow {
  std::string scenario, kernel, planner, phase, status;
  std::uint64_t seed = 0;
  int turn = 0;
  double alpha = 0, rmse = kNaN, cost = kNaN, regret = kNaN, relative_regret = kNaN, unsafe_m = kNaN,
         planner_regret = kNaN;
};
std::vector<RegretRow> read_regret_rows(const std::string& csv);

// Spearman's rank correlation of x and y (ties share their mean rank); NaN
// with fewer than two pairs or a constant side.
double spearman(const std::vector<double>& x, const std::vector<double>& y);

// The first checkpoint from which every later value stays below `limit`
// (turns ascending, values aligned); -1 if none.
int first_turn_staying_below(const std::vector<int>& turns, const std::vector<double>& values, double limit);

// R1, "the lowest-RMSE kernel gives the lowest regret", judged on the means
// over seeds and on every seed (study/claims.hpp), for one alpha, planner and
// phase, over every scenario x checkpoint.
ClaimCheck check_lowest_rmse_lowest_regret(const std::vector<RegretRow>& rows, double alpha,
                                           const std::string& planner, const std::string& phase);

// data_dir: kernel_regret_summary.csv (mean, min, max over seeds; the
// figures' input); tables_dir: kernel_regret.md (rankings by regret beside
// RMSE per checkpoint with the rank correlation, R1, how much survey is
// enough), regret_claims.{md,csv} and kernel_compare.md (the kernels ranked on
// both, with seed spreads).
void write_regret_tables(const std::string& regret_csv, const std::string& data_dir, const std::string& tables_dir);

}  // namespace safepath::study

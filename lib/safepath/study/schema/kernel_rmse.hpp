#pragma once
// The kernel study's CSVs (study/run/kernel_study.cpp writes them,
// study/analysis reads them; docs/design.md §4.6). Each CSV is a namespace: an
// enum of its columns, in order, and the schema naming them in the same order,
// so writer and readers share one list and a misspelt column does not compile.
#include "safepath/io/csv.hpp"

namespace safepath::study::schema {

// kernel_rmse.csv: one row per scenario x kernel x seed x recorded turn.
namespace kernel_rmse {
enum Column : std::size_t { scenario, kernel, seed, turn, n_obs, refit, rmse, nlml, hyperparameters };
inline const io::CsvSchema& schema() {
  static const io::CsvSchema s("kernel_rmse.csv", {"scenario", "kernel", "seed", "turn", "n_obs", "refit", "rmse",
                                                   "nlml", "hyperparameters"});
  return s;
}
}  // namespace kernel_rmse

// kernel_rmse_timing.csv: the same rows' wall times, apart so the results stay
// byte-identical; fit_evaluations = the refit's NLML + gradient evaluations.
namespace kernel_rmse_timing {
enum Column : std::size_t { scenario, kernel, seed, turn, fit_s, predict_s, fit_evaluations };
inline const io::CsvSchema& schema() {
  static const io::CsvSchema s("kernel_rmse_timing.csv",
                               {"scenario", "kernel", "seed", "turn", "fit_s", "predict_s", "fit_evaluations"});
  return s;
}
}  // namespace kernel_rmse_timing

}  // namespace safepath::study::schema

#pragma once
// paths.csv read back: one seed's planned or executed path per row (the
// columns in study/schema/paths.hpp). The first layer of the path study's
// analysis: path_summary.hpp averages these rows, path_claims.hpp judges the
// paper's planning claims on them, study/report/path_tables.hpp writes them up.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "safepath/core/math.hpp"

namespace safepath::study {

// One row of paths.csv. Read by column name, so a CSV with further columns (a
// sensitivity study's settings) reads too.
struct PathRow {
  std::string scenario, planner, phase, status;
  double alpha = 0;
  std::uint64_t seed = 0;
  double length_m = kNaN, complexity_gp = kNaN, complexity_truth = kNaN, cost = kNaN, mean_c = kNaN, max_c = kNaN;
  bool solved() const { return !std::isnan(length_m); }  // unsolved runs have nan metrics
};

// The rows of a paths.csv (InputError naming the file, line and field otherwise).
std::vector<PathRow> read_path_rows(const std::string& paths_csv);

}  // namespace safepath::study

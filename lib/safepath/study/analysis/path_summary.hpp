#pragma once
// The path study's rows summarised: means (and spreads) over seeds per
// scenario, planner, α and phase. The layer between reading the rows
// (path_rows.hpp) and what stands on the means: the paper's claims
// (path_claims.hpp) and the tables (study/report/path_tables.hpp).
#include <string>
#include <vector>

#include "safepath/core/math.hpp"
#include "safepath/study/analysis/path_rows.hpp"

namespace safepath::study {

// A metric's spread over the solved seeds: sd with n − 1 (NaN with one seed), min, max.
struct Spread {
  double sd = kNaN, min = kNaN, max = kNaN;
};

struct PathRecord {
  std::string scenario, planner, phase, status;
  double alpha = 0;
  double length_m = 0, complexity_gp = 0, complexity_truth = 0, cost = 0, mean_c = 0, max_c = 0;
  int n = 0;  // seeds averaged (0: no solved run)
  Spread length_spread, complexity_gp_spread, complexity_truth_spread, cost_spread;
};

// Averaged over seeds per (scenario, planner, alpha, phase) with unsolved runs
// left out. Order: first appearance.
std::vector<PathRecord> path_means(const std::vector<PathRow>& rows);
std::vector<PathRecord> read_path_means(const std::string& paths_csv);  // path_means(read_path_rows(paths_csv))

}  // namespace safepath::study

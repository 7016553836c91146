#pragma once
// Summaries of a path study: means over seeds, the wide tables the bar
// charts read, the α trade-off curve, the markdown tables, and the paper's
// planning claims (docs/design.md §4.7 item 8, P1–P7) beside what the run found.
#include <string>
#include <vector>

#include "study/claims.hpp"

namespace safepath::study {

struct PathRecord {
  std::string scenario, planner, phase, status;
  double alpha = 0;
  double length_m = 0, complexity_gp = 0, complexity_truth = 0, cost = 0, mean_c = 0, max_c = 0;
  int n = 0;  // seeds averaged (0: no solved run)
};

// Rows of paths.csv; averaged over seeds per (scenario, planner, alpha, phase)
// with unsolved runs left out. Order: first appearance.
std::vector<PathRecord> read_path_means(const std::string& paths_csv);

std::vector<ClaimCheck> check_path_claims(const std::vector<PathRecord>& means);

// data_dir: alpha_summary.csv, paths_wide_a<alpha>.csv; tables_dir:
// paths_summary.csv, paths.md, path_claims.{md,csv}.
void write_path_tables(const std::string& paths_csv, const std::string& data_dir, const std::string& tables_dir);

}  // namespace safepath::study

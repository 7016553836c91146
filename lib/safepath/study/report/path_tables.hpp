#pragma once
// The path study's tables, written from its rows (study/analysis/path_rows.hpp)
// through their means (path_summary.hpp) and claims (path_claims.hpp): the
// CSVs the figures read and the markdown REPORT.md quotes.
#include <string>

#include "safepath/scenario/family.hpp"

namespace safepath::study {

// data_dir: alpha_summary.csv, paths_wide_a<alpha>.csv, planners.csv; tables_dir:
// paths_summary.csv, paths.md, path_claims.{md,csv}, path_robustness.csv.
void write_path_tables(const std::string& paths_csv, const std::string& data_dir, const std::string& tables_dir,
                       scenario::FieldMode fields = scenario::FieldMode::Realisations);


}  // namespace safepath::study

#pragma once
// The executed-vs-planned sensitivity tables (path_sensitivity.hpp): the gap
// per hull length, acceptance distance and dilation, and the path claims under each.
#include <string>
#include <vector>

#include "safepath/study/analysis/path_sensitivity.hpp"

namespace safepath::study {

// data_dir: sensitivity_wide.csv (one row per setting, the figure's input);
// tables_dir: sensitivity.md, sensitivity.csv (setting × planner gaps) and
// sensitivity_claims.csv (setting × claim).
void write_sensitivity_tables(const std::string& sensitivity_csv, const std::string& data_dir,
                              const std::string& tables_dir);

}  // namespace safepath::study

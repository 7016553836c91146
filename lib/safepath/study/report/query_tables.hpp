#pragma once
// The tables of the studies over each field's queries (problem/queries.hpp):
// every planner, or every kernel's plan, beside the straight line and the
// plan with no data, over all queries and over the hard ones.
#include <string>

namespace safepath::study {

// tables_dir: path_queries.{md,csv}, from paths_queries.csv (planned at
// `alpha`): each planner and the two baselines, and the share of hard queries
// per scenario.
void write_query_tables(const std::string& queries_csv, const std::string& tables_dir, double alpha);

// tables_dir: kernel_regret_queries.{md,csv}, from kernel_regret_queries.csv
// (A* at `alpha`): each kernel's plan after the full survey beside the two
// baselines, and the share of good plans on the hard queries at every checkpoint.
void write_regret_query_tables(const std::string& queries_csv, const std::string& tables_dir, double alpha);

}  // namespace safepath::study

#pragma once
// The path study over each field's queries (paths_queries.csv,
// study/schema/paths.hpp): how often each planner's plan, its executed track
// and the two baselines (the straight line, the plan with no data) are safe,
// in the margin, unsafe or absent, and good (safe within kRegretGoal of the
// oracle), over all queries and over the hard ones (problem/queries.hpp).
// Counts are of (field, seed, query) rows; queries of one field, and fields
// of one family, are not independent trials, so the shares are descriptive.
#include <cstdint>
#include <string>
#include <vector>

#include "safepath/core/math.hpp"

namespace safepath::study {

struct QueryPathRow {
  std::string scenario, field, planner, phase, status, safety;
  std::string kernel;  // kernel_regret_queries.csv's; empty for paths_queries.csv
  int turn = 0;        // its checkpoint (0: the baselines)
  double kappa = 0;    // kernel_regret_queries.csv's: 0 the plan on the mean, else on mu + kappa * sigma
  std::uint64_t seed = 0;
  int query = 0;
  bool hard = false;
  double relative_regret = kNaN;
};

// The rows of a paths_queries.csv (InputError naming the file, line and column otherwise).
std::vector<QueryPathRow> read_query_path_rows(const std::string& csv);
// The rows of a kernel_regret_queries.csv, the same way (kernel and turn set).
std::vector<QueryPathRow> read_regret_query_rows(const std::string& csv);

// The regret study's rows as query_outcomes groups them: each kernel's A*
// rows at its unit's last checkpoint (the full survey), the planner named by
// regret_plan_label, after the straight and prior baselines of the first
// kernel (a field's baselines are the same for every kernel).
std::vector<QueryPathRow> regret_rows_at_full_survey(const std::vector<QueryPathRow>& rows);
// A regret row's plan: its kernel, and for a risk-aware plan "<kernel> mu+<kappa>sigma".
std::string regret_plan_label(const QueryPathRow& row);

// One planner (or baseline) and phase over a set of queries.
struct QueryOutcomes {
  std::string planner, phase;
  int n = 0, safe = 0, margin = 0, unsafe = 0, unsolved = 0, good = 0;
  int arrived = 0;  // executed rows: reached or captured
  double median_safe_regret = kNaN;  // relative regret, over the safe ones
};

// Per planner and phase in the rows' order (baselines first as they come),
// over every row (`hard_only` false) or the hard queries' rows.
std::vector<QueryOutcomes> query_outcomes(const std::vector<QueryPathRow>& rows, bool hard_only);

// Per scenario (in the rows' order): distinct (field, query) pairs and how many are hard.
struct QueryHardness {
  std::string scenario;
  int queries = 0, hard = 0;
};
std::vector<QueryHardness> query_hardness(const std::vector<QueryPathRow>& rows);

}  // namespace safepath::study

#pragma once
// Summaries of a path study: means (and spreads) over seeds, the wide tables the
// bar charts read, the α trade-off curve, the markdown tables, and the paper's
// planning claims (docs/design.md §4.7 item 8, P1–P7) beside what the run found.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "safepath/scenario/family.hpp"
#include "safepath/study/analysis/claims.hpp"
#include "safepath/study/analysis/field_verdicts.hpp"
#include "safepath/study/analysis/verdict_robustness.hpp"

namespace safepath::study {

// One row of paths.csv: one seed's planned or executed path. Read by column
// name, so a CSV with further columns (a sensitivity study's settings) reads too.
struct PathRow {
  std::string scenario, planner, phase, status;
  double alpha = 0;
  std::uint64_t seed = 0;
  double length_m = kNaN, complexity_gp = kNaN, complexity_truth = kNaN, cost = kNaN, mean_c = kNaN, max_c = kNaN;
  bool solved() const { return !std::isnan(length_m); }  // unsolved runs have nan metrics
};

// The rows of a paths.csv (InputError naming the file, line and field otherwise).
std::vector<PathRow> read_path_rows(const std::string& paths_csv);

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

// The thresholds the suite chose where the paper gives none. Each sets its
// claim's headline reading (the claims table's); path_robustness() judges the
// claim again under the alternatives of docs/design.md §4.7.
inline constexpr double kP1Slack = 0.01;     // P1: "monotone" within 1 %
inline constexpr double kP4Clearly = 0.05;   // P4: "clearly" lower = at least 5 % lower
inline constexpr double kExecutedGap = 0.0;  // P5, P7: executed exceeds planned by more than this fraction

// P1–P7, each judged on the means over seeds and on every seed alone.
std::vector<ClaimCheck> check_path_claims(const std::vector<PathRow>& rows);

// P1–P7's rules in every field (study/analysis/field_verdicts.hpp): a family's
// realisation per seed, a fixed field over its seeds' mean. P3 covers the
// families only (a and b its exceptions), P4 the fields of family c only.
std::vector<FieldOutcome> path_field_outcomes(const std::vector<PathRow>& rows,
                                             scenario::FieldMode fields = scenario::FieldMode::Realisations);

// P5–P7 only (executed vs planned at α = 0.75), with the same seed statistics:
// for a sensitivity study, called once per setting on that setting's rows.
std::vector<ClaimCheck> check_executed_claims(const std::vector<PathRow>& rows);

// P1, P4, P5 and P7 on the means over seeds under each reading of their
// threshold, the headline reading among them (tables/path_robustness.csv).
std::vector<ReadingVerdict> path_robustness(const std::vector<PathRow>& rows);

// data_dir: alpha_summary.csv, paths_wide_a<alpha>.csv; tables_dir:
// paths_summary.csv, paths.md, path_claims.{md,csv}, path_robustness.csv.
void write_path_tables(const std::string& paths_csv, const std::string& data_dir, const std::string& tables_dir,
                       scenario::FieldMode fields = scenario::FieldMode::Realisations);

}  // namespace safepath::study

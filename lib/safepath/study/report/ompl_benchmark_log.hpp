#pragma once
// The path study's runs as ompl::tools::Benchmark log files (the layout OMPL
// 1.5.2's Benchmark::saveResultsToStream writes), so OMPL's own tools read
// them: ompl_benchmark_statistics turns them into the SQLite database Planner
// Arena opens. One log (experiment) per scenario × α; each planner in the rows
// is a planner entry, each seed a run. Built from paths.csv and
// paths_timing.csv alone, so the study and the ompl_log driver write the same
// bytes, and any planner name or extra metric column the rows carry passes
// through without a change here.
//
// A run's properties (database column = the name with spaces as '_'):
//   time REAL                  plan_s (OMPL's name; Planner Arena's default)
//   solved BOOLEAN             planned status == solved
//   status ENUM                planned status as OMPL's PlannerStatus
//   run seed INTEGER           the seed ("seed" would clash with the
//                              experiments table's column in Planner Arena)
//   <phase> <column> REAL      every paths.csv metric column of the planned
//                              and executed rows: planned_length_m,
//                              executed_complexity_truth, ...; nan/inf cells
//                              are left empty (NULL in the database)
//   executed status ENUM       the vessel's status (executed_status enum)
//   <column> REAL              every other paths_timing.csv column (follow_s)
// Fields the CSVs do not record are fixed so reruns are byte-identical: host
// UNKNOWN, start date 1970-01-01 00:00:00, empty CPU info, 0 s / 0 MB limits
// (the planners have iteration budgets, not time limits). The total time is
// the sum of the experiment's timing cells.
#include <string>
#include <vector>

#include "safepath/io/csv.hpp"

namespace safepath::study {

struct OmplBenchmarkLog {
  std::string experiment;  // "<scenario>_alpha<α>": the experiment name and the file stem
  std::string text;
};

// The logs in order of first appearance in `paths`. Throws core::InputError
// naming the table's file, the row and the field on malformed rows.
std::vector<OmplBenchmarkLog> ompl_benchmark_logs(const io::TextTable& paths, const io::TextTable& timing);

// Reads the two CSVs, writes <out_dir>/<experiment>.log atomically and
// removes any other *.log in out_dir (experiments no longer in the rows).
// Returns the paths written.
std::vector<std::string> write_ompl_benchmark_logs(const std::string& paths_csv, const std::string& timing_csv,
                                                   const std::string& out_dir);

}  // namespace safepath::study

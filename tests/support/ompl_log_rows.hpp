#pragma once
// Synthetic path-study CSVs (paths.csv and paths_timing.csv) for the OMPL
// benchmark log tests, unit (tests/unit/study/ompl_log_test.cpp) and driver
// (tests/cli/ompl_log_cli_test.cpp) alike.
#include <string>

#include "safepath/io/csv.hpp"

namespace safepath::study::test {

inline const std::string kHeader =
    "scenario,planner,alpha,seed,phase,length_m,complexity_gp,complexity_truth,cost,mean_c,max_c,status\n";
inline const std::string kTimingHeader = "scenario,planner,alpha,seed,plan_s,follow_s\n";

// Two scenarios × two α × three planners (the third a name the suite does not
// have: the writer must not care) × two seeds; one RRT* run exhausts its
// budget, one A* run finds no path, and one executed path misses the goal.
struct Rows {
  std::string paths = kHeader, timing = kTimingHeader;
};
inline Rows synthetic_rows() {
  Rows r;
  int k = 0;
  for (const char* s : {"a", "b"})
    for (const char* p : {"astar", "rrtstar", "third_planner"})
      for (const char* alpha : {"0", "0.75"})
        for (const char* seed : {"1", "2"}) {
          ++k;
          const std::string key = std::string(s) + "," + p + "," + alpha + "," + seed;
          const std::string fail = k == 7 ? "budget_exhausted" : k == 18 ? "no_path" : "";
          // Distinct values with full double precision, so a lost digit shows.
          const auto v = [&](int i) { return io::format_number(100.0 / 3.0 * k + i + 0.1 / (i + 1)); };
          if (!fail.empty()) {
            r.paths += key + ",planned,nan,nan,nan,nan,nan,nan," + fail + "\n";
            r.paths += key + ",executed,nan,nan,nan,nan,nan,nan,not_run\n";
          } else {
            r.paths += key + ",planned," + v(0) + "," + v(1) + "," + v(2) + "," + v(3) + "," + v(4) + "," + v(5) + ",solved\n";
            r.paths += key + ",executed," + v(6) + "," + v(7) + "," + v(8) + "," + v(9) + "," + v(10) + "," + v(11) +
                       (k == 3 ? ",missed_goal\n" : ",reached\n");
          }
          r.timing += key + "," + io::format_number(0.001 * k) + "," + io::format_number(0.0005 * k) + "\n";
        }
  return r;
}

}  // namespace safepath::study::test

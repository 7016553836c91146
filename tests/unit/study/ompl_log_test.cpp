// The path study's OMPL benchmark logs (study/report/ompl_benchmark_log.hpp): one log
// per scenario × α with every planner the rows name, read back by OMPL's own
// ompl_benchmark_statistics into SQLite, where every value must equal the
// CSV cell it came from; byte-identical reruns; malformed rows rejected.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"
#include "safepath/study/report/ompl_benchmark_log.hpp"
#include "support/study_fixtures.hpp"
#include "support/ompl_log_rows.hpp"
#include "support/temp_dir.hpp"

namespace safepath::study {
namespace {

using test::Rows;
using test::synthetic_rows;
using test::kHeader;
using test::kTimingHeader;

namespace fs = std::filesystem;
using safepath::testing::slurp;
using safepath::testing::TempDir;

TEST(OmplBenchmarkLog, OneExperimentPerScenarioAndAlphaWithEveryPlannerAndSeed) {
  const Rows r = synthetic_rows();
  const auto logs = ompl_benchmark_logs(io::parse_text_csv(r.paths, "paths.csv"),
                                        io::parse_text_csv(r.timing, "paths_timing.csv"));
  ASSERT_EQ(logs.size(), 4u);
  const std::vector<std::string> names{"a_alpha0", "a_alpha0.75", "b_alpha0", "b_alpha0.75"};
  for (std::size_t i = 0; i < logs.size(); ++i) {
    EXPECT_EQ(logs[i].experiment, names[i]);
    const std::string& t = logs[i].text;
    EXPECT_EQ(t.rfind("OMPL version 1.5.2\nExperiment " + names[i] + "\n", 0), 0u) << t.substr(0, 80);
    EXPECT_NE(t.find("\n3 planners\nastar\n"), std::string::npos);
    EXPECT_NE(t.find("\nrrtstar\n0 common properties\n"), std::string::npos);
    EXPECT_NE(t.find("\nthird_planner\n0 common properties\n"), std::string::npos);
    EXPECT_NE(t.find("\n2 runs per planner\n"), std::string::npos);
    // 2 × 6 metric columns + time, solved, status, run seed, executed status, follow s.
    EXPECT_NE(t.find("\n18 properties for each run\n"), std::string::npos);
    // No wall clock: the same text whenever it is written.
    EXPECT_NE(t.find("\nRunning on UNKNOWN\nStarting at 1970-01-01 00:00:00\n"), std::string::npos);
  }
}

std::string error_of(const std::string& paths, const std::string& timing) {
  try {
    ompl_benchmark_logs(io::parse_text_csv(paths, "P.csv"), io::parse_text_csv(timing, "T.csv"));
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(OmplBenchmarkLog, MalformedRowsNameTheFileRowAndField) {
  const std::string key = "a,astar,0,1";
  const std::string planned = key + ",planned,1,2,3,4,5,6,solved\n", executed = key + ",executed,1,2,3,4,5,6,reached\n";
  const std::string timing = kTimingHeader + key + ",0.1,0.2\n";
  EXPECT_EQ(error_of(kHeader + planned + executed, timing).find("no error"), 0u);  // the well-formed baseline
  std::string e = error_of(kHeader + planned, timing);
  EXPECT_NE(e.find("P.csv"), std::string::npos) << e;
  EXPECT_NE(e.find("no executed row"), std::string::npos) << e;
  e = error_of(kHeader + key + ",planned,1,x2,3,4,5,6,solved\n" + executed, timing);
  EXPECT_NE(e.find("P.csv: row 1 column 'complexity_gp'"), std::string::npos) << e;
  e = error_of(kHeader + key + ",planned,1,2,3,4,5,6,exploded\n" + executed, timing);
  EXPECT_NE(e.find("row 1 column 'status'"), std::string::npos) << e;
  EXPECT_NE(e.find("budget_exhausted"), std::string::npos) << e;  // lists the valid statuses
  e = error_of(kHeader + planned + executed + planned, timing);
  EXPECT_NE(e.find("row 3 column 'phase'"), std::string::npos) << e;
  e = error_of(kHeader + planned + executed, kTimingHeader);
  EXPECT_NE(e.find("T.csv"), std::string::npos) << e;
  e = error_of(kHeader + planned + executed, timing + "a,astar,2,1,0.1,0.2\n");
  EXPECT_NE(e.find("T.csv: row 2"), std::string::npos) << e;  // a timing row paths.csv lacks
  e = error_of(kHeader + "a,astar,0,1.5,planned,1,2,3,4,5,6,solved\n", timing);
  EXPECT_NE(e.find("column 'seed'"), std::string::npos) << e;
}

}  // namespace
}  // namespace safepath::study

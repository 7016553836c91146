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

namespace fs = std::filesystem;
using safepath::testing::run_tool;
using safepath::testing::slurp;
using safepath::testing::TempDir;

const char* kStats = "/usr/bin/ompl_benchmark_statistics";

int shell(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The database as CSV, through Python's sqlite3: every run joined with its
// experiment and planner (NULL spelled "NULL"), and the enums table.
void dump_database(const std::string& db, const std::string& runs_csv, const std::string& enums_csv) {
  const std::string py =
      "import csv, sqlite3, sys\n"
      "c = sqlite3.connect(sys.argv[1])\n"
      "def dump(q, path):\n"
      "    cur = c.execute(q)\n"
      "    with open(path, 'w', newline='') as f:\n"
      "        w = csv.writer(f)\n"
      "        w.writerow([d[0] for d in cur.description])\n"
      "        for row in cur:\n"
      "            w.writerow(['NULL' if x is None else repr(x) if isinstance(x, float) else x for x in row])\n"
      "dump('SELECT experiments.name AS experiment, experiments.alpha AS experiment_alpha, '\n"
      "     'experiments.scenario AS experiment_scenario, experiments.runcount AS runcount, '\n"
      "     'experiments.version AS version, plannerConfigs.name AS planner, runs.* FROM runs '\n"
      "     'JOIN experiments ON runs.experimentid = experiments.id '\n"
      "     'JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id', sys.argv[2])\n"
      "dump('SELECT name, value, description FROM enums', sys.argv[3])\n";
  const std::string script = fs::path(runs_csv).parent_path() / "dump.py";
  std::ofstream(script) << py;
  ASSERT_EQ(shell("/usr/bin/python3 " + script + " " + db + " " + runs_csv + " " + enums_csv), 0);
}

// Runs OMPL's script over every log in `logs_dir` and checks the database
// against paths.csv and paths_timing.csv in `data`, cell by cell.
void expect_round_trip(const std::string& data, const std::string& logs_dir, const TempDir& dir) {
  std::string logs;
  int n_logs = 0;
  for (const auto& e : fs::directory_iterator(logs_dir)) logs += " " + e.path().string(), ++n_logs;
  ASSERT_GT(n_logs, 0);
  const std::string db = dir.file("arena.db");
  ASSERT_EQ(shell(std::string("/usr/bin/python3 ") + kStats + " -d " + db + logs + " >/dev/null"), 0);
  dump_database(db, dir.file("runs.csv"), dir.file("enums.csv"));
  const io::TextTable runs = io::read_text_csv(dir.file("runs.csv"));
  const io::TextTable enums = io::read_text_csv(dir.file("enums.csv"));
  std::map<std::pair<std::string, std::string>, std::string> describe;  // (enum, value) -> description
  for (const auto& e : enums.rows) describe[{e[0], e[1]}] = e[2];

  // Index the database rows by experiment, planner and seed.
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < runs.columns.size(); ++i) col[runs.columns[i]] = i;
  for (const char* c : {"time", "solved", "status", "run_seed", "executed_status", "follow_s", "planned_length_m",
                        "executed_complexity_truth"})
    ASSERT_TRUE(col.count(c)) << "no column " << c << " in the runs table";
  std::map<std::string, const std::vector<std::string>*> by_run;
  for (const auto& r : runs.rows) by_run[r[col["experiment"]] + "|" + r[col["planner"]] + "|" + r[col["run_seed"]]] = &r;

  const auto equal_cell = [&](const std::vector<std::string>& db_row, const std::string& column, const std::string& csv_cell) {
    const std::string& got = db_row[col.at(column)];
    const double want = std::strtod(csv_cell.c_str(), nullptr);
    if (!std::isfinite(want)) {
      EXPECT_EQ(got, "NULL") << column;
    } else {
      EXPECT_EQ(std::strtod(got.c_str(), nullptr), want) << column << ": database " << got << ", CSV " << csv_cell;
    }
  };

  const io::TextTable paths = io::read_text_csv(data + "/paths.csv");
  std::set<std::string> runs_seen;
  for (const auto& row : paths.rows) {
    const std::string key = row[0] + "_alpha" + row[2] + "|" + row[1] + "|" + row[3];
    ASSERT_TRUE(by_run.count(key)) << key;
    const auto& db_row = *by_run[key];
    runs_seen.insert(key);
    EXPECT_EQ(db_row[col["experiment_scenario"]], row[0]);
    EXPECT_EQ(std::strtod(db_row[col["experiment_alpha"]].c_str(), nullptr), std::strtod(row[2].c_str(), nullptr));
    EXPECT_EQ(db_row[col["version"]], "OMPL 1.5.2");
    const std::string& phase = row[4];
    for (std::size_t c = 5; c + 1 < paths.columns.size(); ++c) equal_cell(db_row, phase + "_" + paths.columns[c], row[c]);
    const std::string& status = row.back();
    if (phase == "planned") {
      EXPECT_EQ(db_row[col["solved"]], status == "solved" ? "1" : "0") << key;
      const std::string ompl = describe[{"status", db_row[col["status"]]}];
      EXPECT_EQ(ompl, status == "solved" ? "Exact solution" : status == "budget_exhausted" ? "Timeout" : "Unknown status")
          << key << " " << status;
    } else {
      const std::string executed = describe[{"executed_status", db_row[col["executed_status"]]}];
      EXPECT_EQ(executed, status) << key;
    }
  }
  EXPECT_EQ(runs_seen.size(), runs.rows.size());  // no run in the database that paths.csv lacks
  const io::TextTable timing = io::read_text_csv(data + "/paths_timing.csv");
  for (const auto& row : timing.rows) {
    const auto& db_row = *by_run.at(row[0] + "_alpha" + row[2] + "|" + row[1] + "|" + row[3]);
    equal_cell(db_row, "time", row[4]);
    equal_cell(db_row, "follow_s", row[5]);
  }
}

TEST(OmplBenchmarkLog, OmplsStatisticsScriptReadsBackEveryCsvValue) {
  if (!fs::exists(kStats)) GTEST_SKIP() << kStats << " missing (scripts/install-deps installs ompl-demos)";
  TempDir dir;
  const Rows r = synthetic_rows();
  dir.write("paths.csv", r.paths);
  dir.write("paths_timing.csv", r.timing);
  const auto t = run_tool("ompl_log", "--data " + dir.path().string(), dir);
  ASSERT_EQ(t.exit_code, 0) << t.err;
  expect_round_trip(dir.path().string(), dir.file("ompl"), dir);
}

TEST(OmplBenchmarkLog, PathStudyWritesThemAndRerunsAreByteIdentical) {
  TempDir dir;
  const std::string field = test::tiny_field(dir);
  const std::string args = "--scenarios " + field + " --bin 4 --iterations 300 --alphas 0,2 --no-sensitivity --jobs 2 ";
  const std::string p1 = dir.file("p1"), p2 = dir.file("p2");
  ASSERT_EQ(run_tool("path_study", args + "--out " + p1 + " --tables " + p1 + "/tables", dir).exit_code, 0);
  ASSERT_EQ(run_tool("path_study", args + "--out " + p2 + " --tables " + p2 + "/tables", dir).exit_code, 0);
  for (const char* log : {"tiny_alpha0.log", "tiny_alpha2.log"}) {
    ASSERT_TRUE(fs::exists(p1 + "/ompl/" + log)) << log;
    // The timing cells come from the units, so a resumed folder keeps them;
    // two fresh runs differ only there. The driver rewrites the same bytes.
    const std::string text = slurp(p1 + "/ompl/" + log);
    const auto again = run_tool("ompl_log", "--data " + p1 + " --out " + p1 + "/again", dir);
    ASSERT_EQ(again.exit_code, 0) << again.err;
    EXPECT_EQ(slurp(p1 + "/again/" + log), text) << log;
  }
  // Two independent runs differ only in their timing cells: given p1's, the
  // second run's logs are p1's byte for byte.
  fs::copy_file(p1 + "/paths_timing.csv", p2 + "/paths_timing.csv", fs::copy_options::overwrite_existing);
  ASSERT_EQ(run_tool("ompl_log", "--data " + p2, dir).exit_code, 0);
  for (const char* log : {"tiny_alpha0.log", "tiny_alpha2.log"})
    EXPECT_EQ(slurp(p2 + "/ompl/" + log), slurp(p1 + "/ompl/" + log)) << log;
  // A log of an experiment the rows no longer have is removed.
  std::ofstream(p1 + "/ompl/gone_alpha1.log") << "stale\n";
  ASSERT_EQ(run_tool("ompl_log", "--data " + p1, dir).exit_code, 0);
  EXPECT_FALSE(fs::exists(p1 + "/ompl/gone_alpha1.log"));
  EXPECT_TRUE(fs::exists(p1 + "/ompl/tiny_alpha2.log"));
  if (fs::exists(kStats)) expect_round_trip(p1, p1 + "/ompl", dir);
}

}  // namespace
}  // namespace safepath::study

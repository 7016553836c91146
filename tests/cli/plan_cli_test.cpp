// Drives build/bench/plan as a subprocess: reproducibility across processes,
// the output files, and one-line errors with exit status 2 for bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "safepath/field/esri_ascii.hpp"
#include "safepath/core/atomic_file.hpp"
#include "safepath/io/csv.hpp"
#include "support/plan_fixtures.hpp"

namespace safepath::plan {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int status;
  std::string err;
};

class PlanCli : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per test: ctest runs the tests as parallel processes.
    dir_ = fs::path(SAFEPATH_BINARY_DIR) / "test_tmp" /
           ("plan_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
    field_ = (dir_ / "block.asc").string();
    field::write_asc(field_, test::block_field(100));
    field::write_asc(out("small.asc"), test::block_field(50));
  }
  CliRun run(const std::string& args) {
    const std::string err = (dir_ / "stderr.txt").string();
    const std::string cmd = std::string(SAFEPATH_BINARY_DIR) + "/bench/plan " + args + " 2> " + err + " > /dev/null";
    const int rc = std::system(cmd.c_str());
    return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, core::read_file(err)};
  }
  std::string out(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
  std::string field_;
};

TEST_F(PlanCli, SameSeedGivesByteIdenticalPathsAcrossProcesses) {
  const std::string common = "--field " + field_ +
                             " --planner rrtstar --iterations 600 --turning-radius 8 --start 10,50,0 --goal 90,50";
  ASSERT_EQ(run(common + " --seed 5 --out " + out("a.csv")).status, 0);
  ASSERT_EQ(run(common + " --seed 5 --out " + out("b.csv")).status, 0);
  ASSERT_EQ(run(common + " --seed 6 --out " + out("c.csv")).status, 0);
  EXPECT_EQ(core::read_file(out("a.csv")), core::read_file(out("b.csv")));
  EXPECT_NE(core::read_file(out("a.csv")), core::read_file(out("c.csv")));
  const io::NumericTable path = io::read_numeric_csv(out("a.csv"));
  ASSERT_EQ(path.columns, (std::vector<std::string>{"x_m", "y_m"}));
  EXPECT_DOUBLE_EQ(path.rows.front()[0], 10);
  EXPECT_DOUBLE_EQ(path.rows.front()[1], 50);
}

TEST_F(PlanCli, WritesAMetricsRowScoredOnFieldAndTruth) {
  ASSERT_EQ(run("--field " + field_ + " --truth " + field_ + " --alpha 2 --start 10,50 --goal 90,50 --out " +
                out("astar.csv"))
                .status,
            0);
  const std::string text = core::read_file(out("astar.metrics.csv"));
  EXPECT_EQ(text.rfind("planner,alpha,seed,length_m,complexity,cost,mean_c,max_c,complexity_truth,", 0), 0u) << text;
  EXPECT_NE(text.find(",solved"), std::string::npos);
  // Scored on the same field twice: GP and truth columns agree.
  const std::string row = text.substr(text.find('\n') + 1);
  std::vector<std::string> cells;
  std::string cell;
  for (char ch : row) {
    if (ch == ',' || ch == '\n') {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += ch;
    }
  }
  ASSERT_GE(cells.size(), 16u);
  EXPECT_EQ(cells[4], cells[8]);  // complexity == complexity_truth
  EXPECT_EQ(cells[5], cells[9]);  // cost == cost_truth
}

TEST_F(PlanCli, NoPathIsAStatusAndExitOne) {
  field::Field f(40, 40, 1.0, 0, 0, 0.1);
  for (int r = 0; r < 40; ++r) f.at(20, r) = 1.0;
  const std::string wall = out("wall.asc");
  field::write_asc(wall, f);
  const CliRun r = run("--field " + wall + " --start 5,20 --goal 35,20 --out " + out("wall.csv"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(core::read_file(out("wall.metrics.csv")).find(",no_path"), std::string::npos);
}

TEST_F(PlanCli, BadInputsAreOneLineAndExitTwo) {
  const std::string f = "--field " + field_ + " --out " + out("bad.csv");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {f + " --planner dijkstra", "--planner"},
      {f + " --alpha -1", "--alpha"},
      {f + " --start 500,10", "--start"},
      {f + " --start 50,50", "--start"},  // inside the block
      {f + " --goal 1,abc", "--goal"},
      {f + " --goal 1,2,3,4", "--goal"},
      {f + " --connectivity 6", "--connectivity"},
      {f + " --dilation -1", "--dilation"},
      {f + " --threshold 2", "--threshold"},
      {f + " --truth " + out("small.asc"), "--truth"},
      {f + " --planner rrtstar --turning-radius -2", "--turning-radius"},
      {"--field " + out("missing.asc"), "missing.asc"},
  };
  for (const auto& [args, names] : cases) {
    const CliRun r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find(names), std::string::npos) << args << " -> " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
}  // namespace safepath::plan

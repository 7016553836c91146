// The sweep engines (scripts/sweep, Snakefile, scripts/slurm-smoke) on a small
// kernel-study sweep: each must give the CSVs of one process, byte for byte.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/temp_dir.hpp"

namespace safepath {
namespace {

using testing::slurp;
using testing::TempDir;
namespace fs = std::filesystem;

const std::string kSource = SAFEPATH_SOURCE_DIR;
const std::string kBuild = SAFEPATH_BINARY_DIR;
const std::string kArgs = "--quick --scenarios b --kernels se,matern3 --seeds 1,2 --turns 4 --regret-turns 3";
const std::vector<std::string> kMerged = {"data/kernel_rmse.csv", "data/kernel_rmse_summary.csv",
                                          "data/kernel_regret.csv", "tables/kernel_ranking.md"};

int sh(const std::string& cmd) {
  const int status = std::system(("cd '" + kSource + "' && " + cmd).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The reference: one process, --jobs 2 (one OpenBLAS thread per unit here).
void one_process(const std::string& out) {
  ASSERT_EQ(sh(kBuild + "/bench/kernel_rmse " + kArgs + " --jobs 2 --gp-threads 1 --out " + out + "/data --tables " +
               out + "/tables 2>/dev/null"), 0);
}

void expect_merged_equal(const std::string& one, const std::string& swept) {
  for (const auto& f : kMerged) {
    ASSERT_TRUE(fs::exists(swept + "/" + f)) << f;
    EXPECT_EQ(slurp(one + "/" + f), slurp(swept + "/" + f)) << f;
  }
}

TEST(SweepEngines, ListWritesOneCommandPerUnit) {
  TempDir dir;
  const std::string listing = dir.file("units.txt");
  ASSERT_EQ(sh("scripts/sweep list kernel_rmse --build " + kBuild + " -- " + kArgs + " --out " + dir.file("d") + " > " +
               listing), 0);
  std::istringstream lines(slurp(listing));
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    EXPECT_NE(line.find("--shard " + std::to_string(n) + "/4"), std::string::npos) << line;
    EXPECT_NE(line.find("--gp-threads 1"), std::string::npos) << line;
    ++n;
  }
  EXPECT_EQ(n, 4);
  EXPECT_NE(sh("scripts/sweep list nosuch -- " + kArgs + " 2>/dev/null"), 0);
  EXPECT_NE(sh("scripts/sweep list kernel_rmse --format xml -- " + kArgs + " 2>/dev/null"), 0);
}

TEST(SweepEngines, GnuParallelRerunsOnlyTheFailedUnit) {
  if (sh("command -v parallel >/dev/null") != 0) GTEST_SKIP() << "GNU parallel not installed (scripts/install-deps)";
  TempDir dir;
  one_process(dir.file("one"));
  const std::string swept = dir.file("swept"), state = dir.file("state");
  const std::string run = "scripts/sweep parallel kernel_rmse --build " + kBuild + " --workers 2 --state " + state +
                          " -- " + kArgs + " --out " + swept + "/data --tables " + swept + "/tables 2>/dev/null";
  ASSERT_EQ(sh(run), 0);
  expect_merged_equal(dir.file("one"), swept);
  // Unit 2 "failed": exit 1 in the joblog and no saved unit. A rerun runs it
  // alone (--resume-failed) and the merge is whole again.
  std::vector<std::string> units;
  for (const auto& e : fs::directory_iterator(swept + "/data/units/kernel_rmse"))
    if (e.path().filename().string().rfind("b_matern3_seed1_", 0) == 0 && e.path().extension() == ".csv")
      units.push_back(e.path().string());  // not the units' provenance records (.prov)
  ASSERT_EQ(units.size(), 4u);  // rows, timing, regret, regret queries
  for (const auto& u : units) fs::remove(u);
  std::istringstream log(slurp(state + "/joblog"));
  std::ostringstream edited;
  std::string line;
  int rows = 0;
  while (std::getline(log, line)) {
    if (line.find("--shard 2/4") != std::string::npos) {
      // Columns: Seq Host Starttime JobRuntime Send Receive Exitval Signal Command.
      std::istringstream cols(line);
      std::vector<std::string> c(8);
      for (auto& x : c) cols >> x;
      std::string command;
      std::getline(cols, command);
      c[6] = "1";
      for (const auto& x : c) edited << x << '\t';
      edited << command.substr(command.find_first_not_of(" \t")) << '\n';
    } else {
      edited << line << '\n';
    }
    ++rows;
  }
  ASSERT_EQ(rows, 5);  // header + 4 units
  std::ofstream(state + "/joblog") << edited.str();
  fs::remove(swept + "/data/kernel_rmse.csv");
  ASSERT_EQ(sh(run), 0);
  for (const auto& u : units) EXPECT_TRUE(fs::exists(u)) << u;
  const std::string after = slurp(state + "/joblog");
  EXPECT_EQ(std::count(after.begin(), after.end(), '\n'), 6) << after;  // only the failed unit ran again
  expect_merged_equal(dir.file("one"), swept);
}

// The Snakefile's units and merges (not its report step, which reruns the
// whole figure pipeline): both studies' CSVs equal one process each.
TEST(SweepEngines, SnakemakeUnitsAndMergesEqualOneProcess) {
  if (sh("command -v snakemake >/dev/null") != 0) GTEST_SKIP() << "snakemake not installed (scripts/install-deps)";
  TempDir dir;
  one_process(dir.file("one"));
  const std::string path_args = "--scenarios c --alphas 0.75 --planners astar --no-sensitivity";
  ASSERT_EQ(sh(kBuild + "/bench/path_study --quick --seeds 1,2 " + path_args + " --jobs 2 --gp-threads 1 --out " +
               dir.file("one") + "/data --tables " + dir.file("one") + "/tables 2>/dev/null"), 0);
  const std::string out = dir.file("snake");
  const std::string config = "--config preset=quick seeds=1,2 build=" + kBuild + " out=" + out +
                             " 'kernel_args=--scenarios b --kernels se,matern3 --turns 4 --regret-turns 3'"
                             " 'path_args=" + path_args + "'";
  // Targets before --config, which takes every word after it.
  ASSERT_EQ(sh("snakemake --quiet --cores 2 " + out + "/sweep/kernel_rmse.merged " + out + "/sweep/path_study.merged " +
               config + " > " + dir.file("snake.log") + " 2>&1"), 0)
      << slurp(dir.file("snake.log"));
  expect_merged_equal(dir.file("one"), out);
  for (const char* f : {"data/paths.csv", "tables/paths_summary.csv", "tables/paths.md"}) {
    ASSERT_TRUE(fs::exists(out + "/" + f)) << f;
    EXPECT_EQ(slurp(dir.file("one") + "/" + f), slurp(out + "/" + f)) << f;
  }
  EXPECT_TRUE(fs::exists(out + "/sweep/kernel_rmse/shard3of4.done"));
  EXPECT_FALSE(fs::exists(out + "/sweep/kernel_rmse/shard4of4.done"));  // 4 units: 0-3
  // Two units per job: shards 0/2 and 1/2, the same CSVs.
  const std::string paired = dir.file("paired");
  ASSERT_EQ(sh("snakemake --quiet --cores 2 " + paired + "/sweep/kernel_rmse.merged --config preset=quick seeds=1,2 build=" +
               kBuild + " out=" + paired + " units_per_job=2 'kernel_args=--scenarios b --kernels se,matern3 --turns 4 "
               "--regret-turns 3' > " + dir.file("paired.log") + " 2>&1"), 0)
      << slurp(dir.file("paired.log"));
  EXPECT_TRUE(fs::exists(paired + "/sweep/kernel_rmse/shard1of2.done"));
  EXPECT_FALSE(fs::exists(paired + "/sweep/kernel_rmse/shard2of2.done"));
  expect_merged_equal(dir.file("one"), paired);
}

TEST(SweepEngines, SlurmArrayJobAndMergeOnALocalCluster) {
  if (::geteuid() != 0 || sh("command -v slurmctld >/dev/null && command -v munged >/dev/null") != 0)
    GTEST_SKIP() << "needs root and slurm-wlm + munge (scripts/install-deps); CI runs scripts/slurm-smoke itself";
  // The script's own status (a pipe into tail would report tail's), its log shown on failure.
  TempDir dir;
  EXPECT_EQ(sh("scripts/slurm-smoke --build " + kBuild + " > " + dir.file("slurm.log") + " 2>&1"), 0)
      << slurp(dir.file("slurm.log"));
}

}  // namespace
}  // namespace safepath

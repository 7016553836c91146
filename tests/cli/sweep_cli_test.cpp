// Sweeps (core/sweep.hpp): shards that cover every unit once, a merge that is
// byte-identical to one process, and a merge that refuses missing or stale units.
#include "safepath/core/sweep.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "safepath/core/error.hpp"
#include "support/temp_dir.hpp"

namespace safepath {
namespace {

using testing::RunResult;
using testing::run_tool;
using testing::slurp;
using testing::TempDir;
namespace fs = std::filesystem;

// Every file under `a` exists under `b` with the same bytes, and no more files;
// timing files (wall-clock seconds) are compared by name only.
void expect_same_tree(const fs::path& a, const fs::path& b) {
  std::set<std::string> in_a, in_b;
  for (const auto& e : fs::recursive_directory_iterator(a))
    if (e.is_regular_file()) in_a.insert(fs::relative(e.path(), a).string());
  for (const auto& e : fs::recursive_directory_iterator(b))
    if (e.is_regular_file()) in_b.insert(fs::relative(e.path(), b).string());
  EXPECT_EQ(in_a, in_b);
  ASSERT_FALSE(in_a.empty());
  for (const auto& f : in_a) {
    // Wall-clock seconds: timing files, and the OMPL logs (their format keeps times beside the values).
    if (f.find("timing") != std::string::npos || f.rfind("data/ompl/", 0) == 0) continue;
    EXPECT_EQ(slurp((a / f).string()), slurp((b / f).string())) << f;
  }
}

const std::string kKernelSweep =
    "--quick --scenarios b --kernels se,matern3 --seeds 1,2 --turns 4 --regret-turns 3 --gp-threads 1 ";

TEST(KernelStudySweep, ShardsThenMergeEqualOneProcess) {
  TempDir dir;
  const std::string one = dir.file("one"), many = dir.file("many");
  ASSERT_EQ(run_tool("kernel_rmse", kKernelSweep + "--jobs 2 --out " + one + "/data --tables " + one + "/tables", dir)
                .exit_code, 0);
  for (int i = 0; i < 3; ++i) {
    const RunResult r = run_tool("kernel_rmse", kKernelSweep + "--jobs 1 --shard " + std::to_string(i) + "/3 --out " +
                                                    many + "/data --tables " + many + "/tables", dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_FALSE(fs::exists(many + "/data/kernel_rmse.csv")) << "a shard wrote the study's CSV";
  }
  const RunResult merged = run_tool("kernel_rmse", kKernelSweep + "--merge --out " + many + "/data --tables " + many + "/tables", dir);
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_NE(merged.err.find("0 units computed"), std::string::npos) << merged.err;
  expect_same_tree(one, many);
}

TEST(KernelStudySweep, MergeStopsOnAMissingOrStaleUnit) {
  TempDir dir;
  const std::string out = "--out " + dir.file("data") + " --tables " + dir.file("tables");
  ASSERT_EQ(run_tool("kernel_rmse", kKernelSweep + "--shard 0/2 " + out, dir).exit_code, 0);
  RunResult r = run_tool("kernel_rmse", kKernelSweep + "--merge " + out, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unit b_se_seed2_"), std::string::npos) << r.err;  // unit 1 belongs to shard 1
  EXPECT_NE(r.err.find("is missing"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.file("data/kernel_rmse.csv")));
  // Shard 1 under other settings (another bin size): its units do not count.
  ASSERT_EQ(run_tool("kernel_rmse", kKernelSweep + "--bin 12 --shard 1/2 " + out, dir).exit_code, 0);
  r = run_tool("kernel_rmse", kKernelSweep + "--merge " + out, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("was computed under other settings"), std::string::npos) << r.err;
  // The right shard 1 completes the sweep.
  ASSERT_EQ(run_tool("kernel_rmse", kKernelSweep + "--shard 1/2 " + out, dir).exit_code, 0);
  r = run_tool("kernel_rmse", kKernelSweep + "--merge " + out, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir.file("data/kernel_rmse.csv")));
}

TEST(KernelStudySweep, ListsUnitsAndRefusesShardWithMerge) {
  TempDir dir;
  const std::string listing = dir.file("units.txt");
  const std::string cmd = std::string(SAFEPATH_BINARY_DIR) + "/bench/kernel_rmse " + kKernelSweep + "--list-units > " + listing;
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string text = slurp(listing);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 4);  // 2 kernels x 2 seeds
  EXPECT_EQ(text.rfind("0 b_se_seed1_", 0), 0u) << text;
  const RunResult r = run_tool("kernel_rmse", kKernelSweep + "--merge --shard 0/2 --out " + dir.file("d"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--merge"), std::string::npos) << r.err;
  const RunResult over = run_tool("kernel_rmse", kKernelSweep + "--shard 4/5 --out " + dir.file("d"), dir);
  EXPECT_EQ(over.exit_code, 2);
  EXPECT_NE(over.err.find("--shard: 4/5: N at most the study's 4 units"), std::string::npos) << over.err;
}

const std::string kPathSweep =
    "--quick --scenarios c,b --seeds 1,2 --alphas 0,0.75 --planners astar,rrtstar --iterations 300 "
    "--sensitivity-lengths 6 --sensitivity-switches 0,5 --sensitivity-dilations 0 --gp-threads 1 ";

TEST(PathStudySweep, ShardsThenMergeEqualOneProcess) {
  TempDir dir;
  const std::string one = dir.file("one"), many = dir.file("many");
  RunResult r = run_tool("path_study", kPathSweep + "--jobs 2 --out " + one + "/data --tables " + one + "/tables", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int i = 0; i < 4; ++i) {
    r = run_tool("path_study", kPathSweep + "--jobs 1 --shard " + std::to_string(i) + "/4 --out " + many +
                                   "/data --tables " + many + "/tables", dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_FALSE(fs::exists(many + "/data/paths.csv")) << "a shard wrote the study's CSV";
  r = run_tool("path_study", kPathSweep + "--merge --out " + many + "/data --tables " + many + "/tables", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_tree(one, many);
}

TEST(PathStudySweep, ListsOneUnitPerScenarioAndSeedAndMergeNamesAMissingOne) {
  TempDir dir;
  const std::string listing = dir.file("units.txt");
  const std::string cmd = std::string(SAFEPATH_BINARY_DIR) + "/bench/path_study " + kPathSweep + "--list-units > " + listing;
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string text = slurp(listing);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 4);
  EXPECT_EQ(text.rfind("0 field_c_matern_add_seed1_", 0), 0u) << text;
  const std::string out = "--out " + dir.file("data") + " --tables " + dir.file("tables");
  ASSERT_EQ(run_tool("path_study", kPathSweep + "--shard 3/4 " + out, dir).exit_code, 0);
  const RunResult r = run_tool("path_study", kPathSweep + "--merge " + out, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unit field_c_matern_add_seed1_"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is missing"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace safepath

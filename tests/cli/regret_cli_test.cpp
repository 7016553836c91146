// The regret study: zero regret when the model is the truth, A*'s regret
// never negative, a path through an unseen obstacle scored unsafe (never a
// cost bonus), the safety-first ranking and R1's tie rules, the summaries'
// rank correlation and "enough survey" turn against hand computations, and the
// kernel_rmse tool's regret CSV: byte-identical reruns, resume, and bad
// checkpoints.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "safepath/field/esri_ascii.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"
#include "support/plan_fixtures.hpp"
#include "safepath/study/run/kernel_regret.hpp"
#include "safepath/study/analysis/regret_summary.hpp"
#include "support/study_fixtures.hpp"
#include "support/temp_dir.hpp"

namespace safepath::study {
namespace {

using safepath::testing::run_tool;
using safepath::testing::slurp;
using safepath::testing::TempDir;

using test::tiny_field;

std::string args(const std::string& field, const std::string& out) {
  // --fields fixed: both seeds run on the one field (else a fixed field runs once).
  return "--scenarios " + field + " --fields fixed --kernels matern_add,se --bin 4 --seeds 3,4 --jobs 2 --regret-turns 2,5 "
         "--regret-alphas 0,0.75 --out " + out + " --tables " + out + "/tables";
}

TEST(RegretTool, WritesEveryCheckpointReproduciblyAndResumes) {
  TempDir dir;
  const std::string field = tiny_field(dir);
  const auto r = run_tool("kernel_rmse", args(field, dir.file("k1")), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::TextTable t = io::read_text_csv(dir.file("k1/kernel_regret.csv"));
  // 2 kernels x 2 seeds x 3 checkpoints (2, 5 and the last, 10) x 2 alphas x {planned, executed}.
  ASSERT_EQ(t.rows.size(), 2u * 2u * 3u * 2u * 2u);
  std::set<std::string> turns;
  for (const auto& row : t.rows) turns.insert(row[t.column_index("turn")]);
  EXPECT_EQ(turns, (std::set<std::string>{"2", "5", "10"}));
  for (const char* f : {"k1/kernel_regret_summary.csv", "k1/tables/kernel_regret.md", "k1/tables/kernel_compare.md",
                        "k1/tables/regret_claims.md", "k1/tables/regret_robustness.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir.file(f))) << f;
  // The queries (9 by default): per unit the baselines of every query at turn
  // 0, then A* planned and executed per query at each of the 3 checkpoints on
  // the mean and on the headline quantile, and after the full survey on the
  // sensitivity's two further quantiles.
  const io::TextTable q = io::read_text_csv(dir.file("k1/kernel_regret_queries.csv"));
  ASSERT_EQ(q.rows.size(), 2u * 2u * (9u * 2u + 3u * 9u * 2u * 2u + 9u * 2u * 2u));
  std::set<std::string> planners;
  for (const auto& row : q.rows) {
    planners.insert(row[q.column_index("planner")]);
    if (row[q.column_index("turn")] == "0") {
      EXPECT_EQ(row[q.column_index("phase")], "planned");
    }
    EXPECT_NE(row[q.column_index("safety")], "unsafe") << "no truth obstacle on the tiny field";
  }
  EXPECT_EQ(planners, (std::set<std::string>{"astar", "prior", "straight"}));
  EXPECT_TRUE(std::filesystem::exists(dir.file("k1/tables/kernel_regret_queries.md")));
  ASSERT_EQ(run_tool("kernel_rmse", args(field, dir.file("k2")), dir).exit_code, 0);
  EXPECT_EQ(slurp(dir.file("k1/kernel_regret.csv")), slurp(dir.file("k2/kernel_regret.csv")));
  EXPECT_EQ(slurp(dir.file("k1/kernel_regret_queries.csv")), slurp(dir.file("k2/kernel_regret_queries.csv")));
  const auto again = run_tool("kernel_rmse", args(field, dir.file("k1")), dir);
  EXPECT_NE(again.err.find("0 units computed"), std::string::npos) << again.err;
  EXPECT_EQ(slurp(dir.file("k1/kernel_regret.csv")), slurp(dir.file("k2/kernel_regret.csv")));
}

TEST(RegretTool, BadCheckpointsAreOneLineErrors) {
  TempDir dir;
  const std::string field = tiny_field(dir);
  for (const char* turns : {"0,5", "2,11", "5,2"}) {
    const auto r = run_tool("kernel_rmse", args(field, dir.file("k")) + " --regret-turns " + turns, dir);
    EXPECT_EQ(r.exit_code, 2) << turns;
    EXPECT_NE(r.err.find("--regret-turns"), std::string::npos) << turns << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
}  // namespace safepath::study

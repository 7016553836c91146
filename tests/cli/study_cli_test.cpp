// The study drivers end to end on a tiny field: the rows and files they
// promise, RMSE that falls as the survey covers a learnable field, refits on
// the schedule, byte-identical reruns, and resuming without recomputation.
#include <gtest/gtest.h>

#include <sstream>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <utility>
#include <vector>

#include "safepath/field/esri_ascii.hpp"
#include "safepath/gp/fit/refit_memo.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/study/analysis/kernel_ranking.hpp"
#include "safepath/study/run/kernel_study.hpp"
#include "safepath/study/analysis/path_summary.hpp"
#include "support/study_fixtures.hpp"
#include "support/temp_dir.hpp"

namespace safepath::study {
namespace {

using safepath::testing::run_tool;
using safepath::testing::slurp;
using safepath::testing::TempDir;
namespace fs = std::filesystem;

using test::tiny_field;

std::string kernel_args(const std::string& field, const std::string& out, const std::string& kernels) {
  return "--scenarios " + field + " --kernels " + kernels + " --bin 4 --seeds 3 --jobs 2 --out " + out +
         " --tables " + out + "/tables";
}

TEST(KernelRmseTool, WritesEveryTurnWithTheScheduledRefitsAndFallingError) {
  TempDir dir;
  const std::string field = tiny_field(dir), out = dir.file("k");
  const auto r = run_tool("kernel_rmse", kernel_args(field, out, "matern_add,se"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::TextTable t = io::read_text_csv(out + "/kernel_rmse.csv");
  EXPECT_EQ(t.columns, (std::vector<std::string>{"scenario", "kernel", "seed", "turn", "n_obs", "refit", "rmse", "nlml",
                                                 "hyperparameters"}));
  const int legs = 10;  // 2.5, 7.5, ..., 47.5 m on a 48 m field
  ASSERT_EQ(t.rows.size(), 2u * legs);
  for (const auto& row : t.rows) {
    const int turn = std::stoi(row[3]);
    EXPECT_EQ(row[5], (turn == 1 || turn % 4 == 0) ? "1" : "0") << "refit at turn " << turn;
    EXPECT_NE(row[8].find("log_sn="), std::string::npos);
  }
  // On a learnable field the error after the full survey is well below the first turn's.
  for (const std::string kernel : {"matern_add", "se"}) {
    double first = 0, last = 0;
    for (const auto& row : t.rows)
      if (row[1] == kernel) (std::stoi(row[3]) == 1 ? first : last) = std::stod(row[6]);
    EXPECT_LT(last, 0.5 * first) << kernel;
  }
  // The sidecar: row for row, with each refit's evaluation count (0 between refits).
  const io::TextTable timing = io::read_text_csv(out + "/kernel_rmse_timing.csv");
  ASSERT_EQ(timing.rows.size(), t.rows.size());
  const std::size_t evals = timing.column_index("fit_evaluations");
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_EQ(timing.rows[i][3], t.rows[i][3]);
    if (t.rows[i][5] == "1") {
      EXPECT_GE(std::stoi(timing.rows[i][evals]), 1) << "turn " << t.rows[i][3];
    } else {
      EXPECT_EQ(timing.rows[i][evals], "0") << "turn " << t.rows[i][3];
    }
  }
  EXPECT_TRUE(std::filesystem::exists(out + "/kernel_rmse_summary.csv"));
  EXPECT_TRUE(std::filesystem::exists(out + "/tables/kernel_ranking.md"));
  EXPECT_TRUE(std::filesystem::exists(out + "/fields/tiny_matern_add_seed3_t10.asc"));  // snapshot at min(36, last)
}

TEST(KernelRmseTool, SameSeedGivesAByteIdenticalCsvAndResumeSkipsFinishedUnits) {
  TempDir dir;
  const std::string field = tiny_field(dir);
  ASSERT_EQ(run_tool("kernel_rmse", kernel_args(field, dir.file("fresh"), "matern3,se"), dir).exit_code, 0);
  // The same study in two steps: one kernel, then both (the first is resumed).
  ASSERT_EQ(run_tool("kernel_rmse", kernel_args(field, dir.file("step"), "matern3"), dir).exit_code, 0);
  const auto r = run_tool("kernel_rmse", kernel_args(field, dir.file("step"), "matern3,se"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("already done"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 units computed"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(dir.file("fresh/kernel_rmse.csv")), slurp(dir.file("step/kernel_rmse.csv")));
}

// The one line of stderr that says what went wrong, starting with the
// program ("" unless there is exactly one such line: progress lines may precede it).
std::string the_error_line(const std::string& err, const std::string& program) {
  std::istringstream lines(err);
  std::vector<std::string> errors;
  for (std::string line; std::getline(lines, line);)
    if (line.find(": error: ") != std::string::npos) errors.push_back(line);
  return errors.size() == 1 && errors[0].rfind(program + ": error: ", 0) == 0 ? errors[0] : "";
}

// A fixed field runs once (its first seed), a family every seed, however it
// is named: family c by its .json path is still a family.
TEST(KernelRmseTool, AFixedFieldRunsOnceAFamilyEverySeedHoweverNamed) {
  TempDir dir;
  const std::string field = test::tiny_field(dir);
  const std::string c_json = std::string(SAFEPATH_SCENARIO_DIR) + "/c.json";
  ASSERT_EQ(run_tool("kernel_rmse", "--scenarios " + field + "," + c_json + " --kernels se --turns 2 --seeds 1,2 "
                                    "--bin 4 --no-regret --out " + dir.file("k") + " --tables " + dir.file("k/tables"),
                     dir).exit_code, 0);
  const io::TextTable t = io::read_text_csv(dir.file("k/kernel_rmse.csv"));
  std::set<std::string> seeds_of_field, seeds_of_c;
  for (const auto& row : t.rows)
    (row[t.column_index("scenario")] == "c" ? seeds_of_c : seeds_of_field).insert(row[t.column_index("seed")]);
  EXPECT_EQ(seeds_of_field, (std::set<std::string>{"1"}));
  EXPECT_EQ(seeds_of_c, (std::set<std::string>{"1", "2"}));
}

TEST(KernelRmseTool, BadInputsAreOneLineErrors) {
  TempDir dir;
  const std::string field = tiny_field(dir);
  auto r = run_tool("kernel_rmse", kernel_args(field, dir.file("x"), "matern3,bogus"), dir);
  EXPECT_EQ(r.exit_code, 2);
  std::string line = the_error_line(r.err, "kernel_rmse");
  EXPECT_NE(line.find("bogus"), std::string::npos) << r.err;
  EXPECT_NE(line.find("matern_add"), std::string::npos) << "lists the known kernels: " << r.err;
  r = run_tool("kernel_rmse", kernel_args(dir.file("missing.asc"), dir.file("x"), "se"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(the_error_line(r.err, "kernel_rmse").find("missing.asc"), std::string::npos) << r.err;
  r = run_tool("kernel_rmse", "--bin -1", dir);
  EXPECT_EQ(r.exit_code, 2);
  line = the_error_line(r.err, "kernel_rmse");
  EXPECT_NE(line.find("--bin"), std::string::npos) << r.err;
  EXPECT_NE(line.find("'-1'"), std::string::npos) << r.err;
}

std::string path_args(const std::string& field, const std::string& out) {
  return "--scenarios " + field + " --bin 4 --iterations 300 --alphas 0,2 --jobs 2 --out " + out + " --tables " +
         out + "/tables";
}

TEST(PathStudyTool, PlansFollowsAndScoresEveryPathReproducibly) {
  TempDir dir;
  const std::string field = tiny_field(dir);
  const auto r = run_tool("path_study", path_args(field, dir.file("p1")), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::TextTable t = io::read_text_csv(dir.file("p1/paths.csv"));
  EXPECT_EQ(t.columns, (std::vector<std::string>{"scenario", "planner", "alpha", "seed", "phase", "length_m",
                                                 "complexity_gp", "complexity_truth", "cost", "mean_c", "max_c",
                                                 "status"}));
  ASSERT_EQ(t.rows.size(), 3u * 2u * 2u);  // planners (A*, RRT*, Informed RRT*) × alphas × {planned, executed}
  for (const auto& row : t.rows) {
    if (row[4] == "planned" && row[11] == "solved") {
      const double length = std::stod(row[5]), chi = std::stod(row[6]), cost = std::stod(row[8]);
      EXPECT_NEAR(cost, length + std::stod(row[2]) * chi, 1e-6 * cost);
      EXPECT_GE(length, std::hypot(28.0, 28.0) - 5.0);  // never shorter than start-to-goal (less the goal disc)
    }
  }
  for (const char* f : {"p1/paths/tiny_astar_a2_seed1_planned.csv", "p1/paths/tiny_astar_a2_seed1_executed.csv",
                        "p1/tables/paths.md", "p1/tables/path_claims.md", "p1/alpha_summary.csv",
                        "p1/paths_wide_a0.csv", "p1/fields/tiny_matern_add_seed1_final.asc"})
    EXPECT_TRUE(std::filesystem::exists(dir.file(f))) << f;
  // The queries (5 by default) at the headline alpha: per query the straight
  // and prior baselines (planned) and every planner planned and executed,
  // each scored on the truth against the query's oracle.
  const io::TextTable q = io::read_text_csv(dir.file("p1/paths_queries.csv"));
  ASSERT_EQ(q.rows.size(), 5u * (2u + 3u * 2u));
  const std::size_t planner = q.column_index("planner"), query = q.column_index("query"),
                    safety = q.column_index("safety"), regret = q.column_index("relative_regret");
  for (const auto& row : q.rows) {
    EXPECT_NE(row[safety], "unsafe") << "no truth obstacle on the tiny field";
    // The straight line is the cheapest path on a field without obstacles:
    // it can undercut the oracle's grid path, never lose to it by more than rounding.
    if (row[planner] == "straight") {
      EXPECT_LE(std::stod(row[regret]), 1e-9) << "query " << row[query];
    }
  }
  EXPECT_EQ(q.rows.front()[query], "0");
  EXPECT_TRUE(std::filesystem::exists(dir.file("p1/tables/path_queries.md")));
  ASSERT_EQ(run_tool("path_study", path_args(field, dir.file("p2")), dir).exit_code, 0);
  EXPECT_EQ(slurp(dir.file("p1/paths.csv")), slurp(dir.file("p2/paths.csv")));
  EXPECT_EQ(slurp(dir.file("p1/paths_queries.csv")), slurp(dir.file("p2/paths_queries.csv")));
  // A rerun into the same folder computes nothing.
  const auto again = run_tool("path_study", path_args(field, dir.file("p1")), dir);
  EXPECT_NE(again.err.find("0 units computed"), std::string::npos) << again.err;
}

std::size_t files_in(const std::string& dir) {
  if (!std::filesystem::exists(dir)) return 0;
  return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(dir), {}));
}

TEST(PathStudyTool, ReadsTheKernelStudysRefitsAndGivesTheSameBytes) {
  // Run after the kernel study into the same folder, the path study reads its
  // kernel's refits from the memo instead of repeating them; alone, it
  // computes them. Either way the same paths, bit for bit.
  TempDir dir;
  const std::string field = tiny_field(dir);
  const std::string shared = dir.file("shared");
  const std::string kernel = "--scenarios " + field + " --kernels matern_add --bin 4 --seeds 1 --jobs 2 --out " +
                             shared + " --tables " + shared + "/tables";
  ASSERT_EQ(run_tool("kernel_rmse", kernel, dir).exit_code, 0);
  const std::size_t remembered = files_in(shared + "/units/refits");
  EXPECT_GE(remembered, 2u);  // turn 1 and every 4th of the tiny field's legs
  const auto after = run_tool("path_study", path_args(field, shared), dir);
  ASSERT_EQ(after.exit_code, 0) << after.err;
  EXPECT_EQ(files_in(shared + "/units/refits"), remembered) << "every refit was found";
  const auto alone = run_tool("path_study", path_args(field, dir.file("alone")), dir);
  ASSERT_EQ(alone.exit_code, 0) << alone.err;
  EXPECT_EQ(files_in(dir.file("alone/units/refits")), remembered) << "alone, it computes and keeps the same refits";
  EXPECT_EQ(slurp(shared + "/paths.csv"), slurp(dir.file("alone/paths.csv")));
  EXPECT_EQ(slurp(shared + "/fields/tiny_matern_add_seed1_final.asc"),
            slurp(dir.file("alone/fields/tiny_matern_add_seed1_final.asc")));

  // The memo is what it reads: other hyperparameters in it give another field.
  std::filesystem::create_directories(dir.file("tampered/units/refits"));
  for (const auto& entry : std::filesystem::directory_iterator(shared + "/units/refits")) {
    gp::FitResult f = gp::fit_from_text(slurp(entry.path().string()), "memo");
    f.hyper[0] += 0.5;
    std::ofstream(dir.file("tampered/units/refits/" + entry.path().filename().string())) << gp::fit_to_text(f);
  }
  ASSERT_EQ(run_tool("path_study", path_args(field, dir.file("tampered")), dir).exit_code, 0);
  EXPECT_NE(slurp(dir.file("tampered/fields/tiny_matern_add_seed1_final.asc")),
            slurp(dir.file("alone/fields/tiny_matern_add_seed1_final.asc")));
}

TEST(PathStudyTool, RejectsNegativeAlphaAndUnknownPlanner) {
  TempDir dir;
  const std::string field = tiny_field(dir);
  auto r = run_tool("path_study", path_args(field, dir.file("p")) + " --alphas 0,-1", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--alphas"), std::string::npos) << r.err;
  r = run_tool("path_study", path_args(field, dir.file("p")) + " --planners astar,prm", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("prm"), std::string::npos) << r.err;
}

// The problem check before any work: the tiny field with its north-east
// corner walled off (complexity 1 on 18 x 18 m), so the default goal (38, 38)
// lies inside an obstacle of the truth. Every study that plans refuses it in
// one line naming the field's file and the query, and computes nothing; the
// kernel study without regret (no planning) still runs on it.
TEST(StudyTools, AFieldWhoseGoalIsInAnObstacleIsRefusedBeforeAnyUnit) {
  TempDir dir;
  field::Field f = field::read_asc(tiny_field(dir));
  for (int r = 30; r < 48; ++r)
    for (int c = 30; c < 48; ++c) f.at(c, r) = 1.0;
  const std::string walled = dir.file("walled.asc");
  field::write_asc(walled, f);
  const std::vector<std::pair<std::string, std::string>> runs{
      {"kernel_rmse", kernel_args(walled, dir.file("k"), "se")},
      {"path_study", path_args(walled, dir.file("p"))},
      {"survey_study", "--scenarios " + walled + " --seeds 1 --strategies lawnmower --bin 10 --draws 16 --jobs 1 --out " +
                           dir.file("s") + " --tables " + dir.file("s") + "/tables"}};
  for (const auto& [tool, args] : runs) {
    const auto r = run_tool(tool, args, dir);
    EXPECT_NE(r.exit_code, 0) << tool;
    const std::string line = the_error_line(r.err, tool);
    EXPECT_NE(line.find("walled.asc"), std::string::npos) << tool << ": " << r.err;
    EXPECT_NE(line.find("query 0"), std::string::npos) << tool << ": " << r.err;
    EXPECT_NE(line.find("goal"), std::string::npos) << tool << ": " << r.err;
    const std::string out = dir.file(tool == "kernel_rmse" ? "k" : tool == "path_study" ? "p" : "s");
    EXPECT_FALSE(fs::exists(out + "/units")) << tool << " computed a unit";
  }
  const auto plain = run_tool("kernel_rmse", kernel_args(walled, dir.file("k2"), "se") + " --no-regret", dir);
  EXPECT_EQ(plain.exit_code, 0) << plain.err;
}

}  // namespace
}  // namespace safepath::study

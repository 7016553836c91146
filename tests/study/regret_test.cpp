// The regret study: zero regret when the model is the truth, A*'s own regret
// never negative, the summaries' rank correlation and "enough survey" turn
// against hand computations, and the kernel_rmse tool's regret CSV:
// byte-identical reruns, resume, and bad checkpoints.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "safepath/field/esri_ascii.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/io/error.hpp"
#include "plan/fixtures.hpp"
#include "safepath/study/kernel_regret.hpp"
#include "safepath/study/regret_summary.hpp"
#include "study/fixtures.hpp"
#include "support/temp_dir.hpp"

namespace safepath::study {
namespace {

using safepath::testing::run_tool;
using safepath::testing::slurp;
using safepath::testing::TempDir;

// A 100 m field with a block of obstacles across the diagonal: the planners go round.
scenario::Scenario blocked_scenario() {
  scenario::Scenario s;
  s.id = "blk";
  s.truth = plan::test::block_field(100);
  scenario::set_default_start_goal(s);
  return s;
}

struct Parsed {
  std::vector<std::vector<std::string>> rows;
  std::size_t col(const char* name) const {
    const std::string h = RegretScorer::header();
    std::stringstream ss(h);
    std::string c;
    for (std::size_t i = 0; std::getline(ss, c, ','); ++i)
      if (c == name) return i;
    ADD_FAILURE() << name;
    return 0;
  }
};

Parsed parse(const std::string& text) {
  Parsed p;
  std::stringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    p.rows.push_back(cells);
  }
  return p;
}

RegretConfig config() {
  RegretConfig c;
  c.rrt_iterations = 400;
  return c;
}

TEST(Regret, IsZeroForEveryAlphaWhenTheModelIsTheTruth) {
  const scenario::Scenario s = blocked_scenario();
  for (const char* planner : {"astar", "rrtstar"}) {
    RegretConfig c = config();
    c.planners = {planner};
    const RegretScorer scorer(s, c, 3);
    const Parsed p = parse(scorer.rows("blk,truth,3,1,0", s.truth));
    ASSERT_EQ(p.rows.size(), 2 * c.alphas.size()) << planner;
    int planned = 0;
    for (const auto& r : p.rows) {
      if (r[p.col("phase")] != "planned") continue;
      ++planned;
      EXPECT_EQ(r[p.col("status")], "solved");
      EXPECT_EQ(std::stod(r[p.col("regret")]), 0.0) << planner << " alpha " << r[p.col("alpha")];
      EXPECT_EQ(std::stod(r[p.col("unsafe_m")]), 0.0);
    }
    EXPECT_EQ(planned, static_cast<int>(c.alphas.size()));
  }
}

TEST(Regret, AStarsOwnRegretIsNeverNegativeForPathsThatRespectTheTruth) {
  const scenario::Scenario s = blocked_scenario();
  const RegretScorer scorer(s, config(), 1);
  // Models of the truth that know the block but blur the rest with noise.
  int finite = 0;
  double largest = 0;
  for (std::uint64_t noise_seed : {5, 6, 7}) {
    field::Field model = s.truth;
    const field::Field noise = plan::test::random_field(100, 100, noise_seed);
    for (std::size_t i = 0; i < model.size(); ++i)
      if (model.values()[i] < 0.9) model.values()[i] = 0.5 * model.values()[i] + 0.5 * noise.values()[i];
    const Parsed p = parse(scorer.rows("blk,model,1,1,0", model));
    for (const auto& r : p.rows) {
      if (r[p.col("phase")] != "planned" || r[p.col("status")] != "solved") continue;
      const double pr = std::stod(r[p.col("planner_regret")]);
      if (std::isinf(pr)) continue;  // the path crosses a truth obstacle: A*'s oracle could not take it
      EXPECT_GE(pr, -1e-9 * std::stod(r[p.col("planner_oracle_cost")])) << "alpha " << r[p.col("alpha")];
      ++finite;
      largest = std::max(largest, pr);
    }
  }
  EXPECT_GT(finite, 0);
  EXPECT_GT(largest, 0.0);  // the models do mislead the planner: the bound is not met by equality alone
}

TEST(Regret, CheckpointsAreValidatedAndEndWithTheSurvey) {
  EXPECT_EQ(regret_checkpoints({2, 5}, 10), (std::vector<int>{2, 5, 10}));
  EXPECT_EQ(regret_checkpoints({2, 10}, 10), (std::vector<int>{2, 10}));
  EXPECT_THROW(regret_checkpoints({0, 5}, 10), io::InputError);
  EXPECT_THROW(regret_checkpoints({5, 11}, 10), io::InputError);
  EXPECT_THROW(regret_checkpoints({5, 3}, 10), io::InputError);
  EXPECT_THROW(regret_checkpoints({5, 5}, 10), io::InputError);
  RegretConfig defaults;  // 6..36: past a 20-turn survey they are dropped, not an error
  EXPECT_EQ(regret_checkpoints(defaults, 20), (std::vector<int>{6, 12, 18, 20}));
  defaults.turns_given = true;
  EXPECT_THROW(regret_checkpoints(defaults, 20), io::InputError);
}

TEST(RegretSummary, SpearmanMatchesAHandComputation) {
  // y ranks 1, 2, 3.5, 5, 3.5 (a tie); rho = 8 / sqrt(10 * 9.5).
  EXPECT_NEAR(spearman({1, 2, 3, 4, 5}, {5, 6, 7, 8, 7}), 8 / std::sqrt(95.0), 1e-12);
  EXPECT_DOUBLE_EQ(spearman({0.1, 0.3, 0.2}, {30, 10, 20}), -1.0);
  EXPECT_TRUE(std::isnan(spearman({1, 2, 3}, {4, 4, 4})));  // a constant side has no ranking
  EXPECT_TRUE(std::isnan(spearman({1}, {2})));
}

TEST(RegretSummary, EnoughSurveyIsTheFirstTurnThatStaysBelow) {
  const std::vector<int> turns{6, 12, 18, 24, 51};
  EXPECT_EQ(first_turn_staying_below(turns, {0.2, 0.04, 0.06, 0.03, 0.01}, 0.05), 24);
  EXPECT_EQ(first_turn_staying_below(turns, {0.01, 0.01, 0.01, 0.01, 0.01}, 0.05), 6);
  EXPECT_EQ(first_turn_staying_below(turns, {0.01, 0.01, 0.01, 0.01, 0.2}, 0.05), -1);
  EXPECT_EQ(first_turn_staying_below(turns, {0.01, 0.01, NAN, 0.01, 0.01}, 0.05), 24);  // NaN: not below
}

TEST(RegretSummary, LowestRmseLowestRegretIsCountedPerCellAndSeed) {
  // Two kernels, two scenarios x two checkpoints, three seeds: "good" has the
  // lower RMSE everywhere and the lower regret except on seed 3.
  std::vector<RegretRow> rows;
  for (std::uint64_t seed : {1, 2, 3})
    for (const char* sc : {"a", "b"})
      for (int turn : {6, 51})
        for (const char* k : {"good", "bad"}) {
          RegretRow r;
          r.scenario = sc, r.kernel = k, r.planner = "astar", r.phase = "planned", r.status = "solved";
          r.seed = seed, r.turn = turn, r.alpha = 0.75;
          const bool good = std::string(k) == "good";
          r.rmse = good ? 0.1 : 0.2;
          r.regret = (good == (seed != 3)) ? 1.0 : 2.0;
          r.relative_regret = r.regret / 100, r.unsafe_m = 0;
          rows.push_back(r);
        }
  const ClaimCheck c = check_lowest_rmse_lowest_regret(rows, 0.75, "astar", "planned");
  EXPECT_EQ(c.verdict, kHoldsAsStated);  // means: good 1.33 < bad 1.67 in every cell
  EXPECT_EQ(c.n_seeds, 3u);
  EXPECT_EQ(c.seeds_holding, 2u);
  EXPECT_NEAR(c.sign_p, 0.5, 1e-12);  // P(X >= 2), X ~ B(3, 1/2)
}

using test::tiny_field;

std::string args(const std::string& field, const std::string& out) {
  return "--scenarios " + field + " --kernels matern_add,se --bin 4 --seeds 3,4 --jobs 2 --regret-turns 2,5 "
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
                        "k1/tables/regret_claims.md"})
    EXPECT_TRUE(std::filesystem::exists(dir.file(f))) << f;
  ASSERT_EQ(run_tool("kernel_rmse", args(field, dir.file("k2")), dir).exit_code, 0);
  EXPECT_EQ(slurp(dir.file("k1/kernel_regret.csv")), slurp(dir.file("k2/kernel_regret.csv")));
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

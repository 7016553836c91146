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
#include "safepath/study/report/regret_tables.hpp"
#include "safepath/study/run/kernel_regret.hpp"
#include "safepath/study/schema/kernel_regret.hpp"
#include "safepath/study/analysis/field_verdicts.hpp"
#include "safepath/study/analysis/regret_summary.hpp"
#include "support/study_fixtures.hpp"
#include "support/temp_dir.hpp"

namespace safepath::study {
namespace {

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
    const std::string h = schema::kernel_regret::schema().header();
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
    const Parsed p = parse(scorer.rows({"blk", "truth", "3", "1", "0"}, s.truth));
    ASSERT_EQ(p.rows.size(), 2 * c.alphas.size()) << planner;
    int planned = 0;
    for (const auto& r : p.rows) {
      if (r[p.col("phase")] != "planned") continue;
      ++planned;
      EXPECT_EQ(r[p.col("status")], "solved");
      EXPECT_EQ(std::stod(r[p.col("regret")]), 0.0) << planner << " alpha " << r[p.col("alpha")];
      EXPECT_EQ(r[p.col("safety")], "safe");
      EXPECT_EQ(std::stod(r[p.col("unsafe_m")]), 0.0);
      EXPECT_EQ(std::stod(r[p.col("margin_m")]), 0.0);
    }
    EXPECT_EQ(planned, static_cast<int>(c.alphas.size()));
  }
}

TEST(Regret, AStarsRegretIsNeverNegativeAndOnlySafePlansHaveAFiniteOne) {
  const scenario::Scenario s = blocked_scenario();
  const RegretScorer scorer(s, config(), 1);
  // Models of the truth that know the block but blur the rest with noise.
  int safe = 0;
  double largest = 0;
  for (std::uint64_t noise_seed : {5, 6, 7}) {
    field::Field model = s.truth;
    const field::Field noise = plan::test::random_field(100, 100, noise_seed);
    for (std::size_t i = 0; i < model.size(); ++i)
      if (model.values()[i] < 0.9) model.values()[i] = 0.5 * model.values()[i] + 0.5 * noise.values()[i];
    const Parsed p = parse(scorer.rows({"blk", "model", "1", "1", "0"}, model));
    for (const auto& r : p.rows) {
      if (r[p.col("phase")] != "planned" || r[p.col("status")] != "solved") continue;
      const double regret = std::stod(r[p.col("regret")]);
      if (r[p.col("safety")] != "safe") {
        EXPECT_TRUE(std::isinf(regret) && regret > 0) << r[p.col("safety")];
        continue;
      }
      EXPECT_GE(regret, 0.0) << "alpha " << r[p.col("alpha")];  // exactly: same sums, same order
      ++safe;
      largest = std::max(largest, regret);
    }
  }
  EXPECT_GT(safe, 0);
  EXPECT_GT(largest, 0.0);  // the models do mislead the planner: the bound is not met by equality alone
}

TEST(Regret, APathThroughAnUnseenObstacleIsUnsafeNotCheaper) {
  const scenario::Scenario s = blocked_scenario();
  RegretConfig c = config();
  c.alphas = {0.75};
  const RegretScorer scorer(s, c, 1);
  // A model that has seen nothing: flat, so A* goes straight through the block.
  field::Field blind = s.truth;
  for (double& v : blind.values()) v = 0.1;
  const Parsed p = parse(scorer.rows({"blk", "blind", "1", "1", "0"}, blind));
  ASSERT_EQ(p.rows.size(), 2u);
  const auto& planned = p.rows[0];
  ASSERT_EQ(planned[p.col("phase")], "planned");
  EXPECT_EQ(planned[p.col("safety")], "unsafe");
  EXPECT_GT(std::stod(planned[p.col("unsafe_m")]), 0.0);
  EXPECT_TRUE(std::isinf(std::stod(planned[p.col("regret")])));
  // The earlier measure, kept as a labelled column, scores the same path below
  // the oracle: the defect the safety-first scoring removes.
  EXPECT_LT(std::stod(planned[p.col("regret_undilated")]), 0.0);
  RegretRow row, safe;
  row.safety = planned[p.col("safety")], row.unsafe_m = std::stod(planned[p.col("unsafe_m")]);
  safe.safety = "safe", safe.relative_regret = 10.0;  // however dear
  EXPECT_TRUE(better_outcome(*outcome_of(safe), *outcome_of(row)));
}

// The queries' rows: the plan on the mean (kappa 0), then the risk-aware
// plans on mu + kappa * sigma, the sensitivity's kappas after the full survey
// only. Where the GP is certain (sd 0) every quantile is the mean and so is
// every plan; where it is unsure everywhere, a high quantile walls in the
// endpoints and the rows say so.
TEST(RegretQueries, RiskAwarePlansStandBesideThePlanOnTheMean) {
  const scenario::Scenario s = blocked_scenario();
  RegretConfig c = config();
  c.queries = 3;
  c.kappa_sensitivity = {1.0, 3.0};
  const RegretScorer scorer(s, c, 1);
  namespace col = schema::kernel_regret_queries;
  const auto rows_of = [&](const field::Field& sd, bool full) {
    const std::string text = scorer.query_rows({"blk", "truth", "1", "7"}, s.truth, sd, full);
    std::vector<std::vector<std::string>> rows;
    for (const auto& r : parse(text).rows) rows.push_back(r);
    return rows;
  };
  const field::Field certain(s.truth.cols(), s.truth.rows(), s.truth.cell_size());
  const auto mid = rows_of(certain, false), full = rows_of(certain, true);
  ASSERT_EQ(mid.size(), 2u * 2 * 3);   // kappa 0 and the headline, planned and executed, per query
  ASSERT_EQ(full.size(), 4u * 2 * 3);  // and kappas 1 and 3
  std::vector<std::string> kappas;
  for (const auto& r : full) {
    if (kappas.empty() || kappas.back() != r[col::kappa]) kappas.push_back(r[col::kappa]);
  }
  EXPECT_EQ(kappas, (std::vector<std::string>{"0", "1", io::format_number(plan::kRiskKappa), "3"}));
  for (std::size_t i = 0; i < full.size(); ++i) {
    auto a = full[i % 6], b = full[i];  // the same query and phase at kappa 0
    a[col::kappa] = b[col::kappa] = "";
    EXPECT_EQ(a, b) << "row " << i;
    EXPECT_EQ(full[i][col::status], full[i][col::phase] == "planned" ? "solved" : full[i][col::status]);
  }
  field::Field unsure = certain;
  for (double& v : unsure.values()) v = 0.4;
  for (const auto& r : rows_of(unsure, true)) {
    if (r[col::kappa] != "3") continue;  // 0.1 + 3 * 0.4 > 0.9: every cell an obstacle
    EXPECT_EQ(r[col::status], r[col::phase] == "planned" ? "endpoint_blocked" : "not_run");
    EXPECT_EQ(r[col::safety], "unsolved");
  }
}

TEST(RegretSummary, OutcomesRankSafetyFirstThenRegret) {
  const auto of = [](const char* safety, double rel, double unsafe = 0, double margin = 0) {
    RegretRow r;
    r.safety = safety, r.relative_regret = rel, r.unsafe_m = unsafe, r.margin_m = margin;
    return *outcome_of(r);
  };
  EXPECT_TRUE(better_outcome(of("safe", 0.01), of("safe", 0.02)));
  EXPECT_TRUE(better_outcome(of("safe", 5.0), of("margin", 0, 0, 0.5)));  // any safe plan beats a margin one
  EXPECT_TRUE(better_outcome(of("margin", 0, 0, 3), of("unsafe", 0, 0.25)));
  EXPECT_TRUE(better_outcome(of("unsafe", 0, 1), of("unsafe", 0, 2)));
  EXPECT_TRUE(better_outcome(of("unsafe", 0, 60), of("unsolved", 0)));  // no plan ranks last, never dropped
  // The other reading puts declining to plan above an unsafe plan, still below a margin plan.
  RegretRow none, through, near;
  none.safety = "unsolved", through.safety = "unsafe", through.unsafe_m = 1, near.safety = "margin", near.margin_m = 9;
  EXPECT_TRUE(better_outcome(*outcome_of(none, NoPlanRank::AboveUnsafe), *outcome_of(through, NoPlanRank::AboveUnsafe)));
  EXPECT_TRUE(better_outcome(*outcome_of(near, NoPlanRank::AboveUnsafe), *outcome_of(none, NoPlanRank::AboveUnsafe)));
  EXPECT_TRUE(same_outcome(of("safe", 0.01), of("safe", 0.01)));
  EXPECT_FALSE(better_outcome(of("safe", 0.01), of("safe", 0.01)));
  EXPECT_TRUE(same_outcome(of("unsolved", 0), of("unsolved", 0)));
  RegretRow no_oracle;
  no_oracle.safety = "no_oracle";
  EXPECT_FALSE(outcome_of(no_oracle).has_value());
}

TEST(Regret, CheckpointsAreValidatedAndEndWithTheSurvey) {
  EXPECT_EQ(regret_checkpoints({2, 5}, 10), (std::vector<int>{2, 5, 10}));
  EXPECT_EQ(regret_checkpoints({2, 10}, 10), (std::vector<int>{2, 10}));
  EXPECT_THROW(regret_checkpoints({0, 5}, 10), core::InputError);
  EXPECT_THROW(regret_checkpoints({5, 11}, 10), core::InputError);
  EXPECT_THROW(regret_checkpoints({5, 3}, 10), core::InputError);
  EXPECT_THROW(regret_checkpoints({5, 5}, 10), core::InputError);
  RegretConfig defaults;  // 6..36: past a 20-turn survey they are dropped, not an error
  EXPECT_EQ(regret_checkpoints(defaults, 20), (std::vector<int>{6, 12, 18, 20}));
  defaults.turns_given = true;
  EXPECT_THROW(regret_checkpoints(defaults, 20), core::InputError);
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

// Rows of one setting for a hand-made study: kernels x scenarios x turns x seeds.
RegretRow summary_row(const char* sc, const char* k, std::uint64_t seed, int turn, double rmse, const char* safety,
                      double relative) {
  RegretRow r;
  r.scenario = sc, r.kernel = k, r.planner = "astar", r.phase = "planned", r.status = "solved", r.safety = safety;
  r.seed = seed, r.turn = turn, r.alpha = 0.75, r.rmse = rmse, r.relative_regret = relative, r.unsafe_m = 0;
  if (std::string(safety) == "unsafe") r.unsafe_m = 4;
  return r;
}

// R1 over fields: a field where every kernel's plan has the same outcome tests
// nothing; it is counted as untested and shown, never dropped from the table.
TEST(RegretSummary, AFieldWhereEveryKernelTiesIsCountedAsUntested) {
  std::vector<RegretRow> rows;
  for (std::uint64_t seed : {1, 2})
    for (const char* k : {"low", "high"}) {
      const bool low = std::string(k) == "low";
      // seed 1: the low-RMSE kernel's plan is the better one; seed 2: both the same.
      rows.push_back(summary_row("a", k, seed, 6, low ? 0.1 : 0.2, "safe", seed == 1 && low ? 0.01 : 0.02));
    }
  const std::vector<FieldOutcome> o = regret_field_outcomes(rows, 0.75, "astar", "planned",
                                                            scenario::FieldMode::Realisations);
  ASSERT_EQ(o.size(), 2u);
  EXPECT_EQ(o[0].field, "a#1");
  EXPECT_EQ(o[0].role, FieldRole::Claimed);
  EXPECT_TRUE(o[0].holds);
  EXPECT_EQ(o[1].field, "a#2");
  EXPECT_EQ(o[1].role, FieldRole::Untested);
  const auto v = judge_over_fields(o, {});
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].claimed.n, 1u);
  EXPECT_EQ(v[0].untested, 1u);
}

TEST(RegretSummary, LowestRmseLowestRegretIsCountedPerCellAndSeed) {
  // Two kernels, two scenarios x two checkpoints, three seeds: "good" has the
  // lower RMSE everywhere and the lower regret except on seed 3.
  std::vector<RegretRow> rows;
  for (std::uint64_t seed : {1, 2, 3})
    for (const char* sc : {"a", "b"})
      for (int turn : {6, 51})
        for (const char* k : {"good", "bad"}) {
          const bool good = std::string(k) == "good";
          rows.push_back(summary_row(sc, k, seed, turn, good ? 0.1 : 0.2, "safe", (good == (seed != 3)) ? 0.01 : 0.02));
        }
  const ClaimCheck c = check_lowest_rmse_lowest_regret(rows, 0.75, "astar", "planned");
  EXPECT_EQ(c.verdict, kHoldsAsStated);  // 8 of the 12 pooled cells
  EXPECT_EQ(c.n_seeds, 3u);
  EXPECT_EQ(c.seeds_holding, 2u);
  EXPECT_NEAR(c.sign_p, 0.5, 1e-12);  // P(X >= 2), X ~ B(3, 1/2)
  const R1Counts n = count_r1(rows, 0.75, "astar", "planned");
  EXPECT_EQ(n.hits, 8u);
  EXPECT_EQ(n.misses, 4u);
  EXPECT_EQ(n.ties, 0u);
  EXPECT_NEAR(n.mean_rho, (8.0 - 4.0) / 12.0, 1e-12);  // +1 in hits, -1 in misses
}

TEST(RegretSummary, WhereNoPlanRanksDecidesACellAndIsAReading) {
  // The lowest-RMSE kernel crosses an obstacle; the other plans nothing.
  std::vector<RegretRow> rows{summary_row("a", "low", 1, 6, 0.1, "unsafe", kNaN),
                              summary_row("a", "high", 1, 6, 0.2, "unsolved", kNaN)};
  EXPECT_EQ(count_r1(rows, 0.75, "astar", "planned").hits, 1u);  // no plan last: the unsafe plan is the best
  EXPECT_EQ(count_r1(rows, 0.75, "astar", "planned", 0, NoPlanRank::AboveUnsafe).misses, 1u);
  EXPECT_EQ(to_string(R1Reading{}), "ties as half a hit, no plan last");
}

TEST(RegretSummary, AKernelThatFailsToPlanNeverRanksAboveOneThatPlansSafely) {
  // "blind" never plans (so never crosses an obstacle); "careful" plans safely
  // in every cell but one, where it crosses an obstacle. Ranked on the unsafe
  // rate alone, "blind" would come first.
  TempDir dir;
  std::ostringstream csv;
  csv << schema::kernel_regret::schema().header() << "\n";
  for (int turn : {6, 12, 18, 24}) {
    const bool bad = turn == 24;
    for (const char* phase : {"planned", "executed"}) {
      csv << "a,careful,1," << turn << ",0.1,0.75,astar," << phase << ",solved," << (bad ? "unsafe" : "safe")
          << ",100,100,0,0.01," << (bad ? "3" : "0") << ",0,1,0.5,101,100,1,0.01\n";
      csv << "a,blind,1," << turn << ",0.3,0.75,astar," << phase << ",endpoint_blocked,unsolved"
          << ",nan,100,nan,nan,nan,nan,nan,nan,nan,100,nan,nan\n";
    }
  }
  const std::string rows = dir.write("kernel_regret.csv", csv.str());
  write_regret_tables(rows, dir.path().string(), dir.path().string());
  const std::string page = slurp(dir.file("kernel_compare.md"));
  const auto careful = page.find("| 1 | careful |"), blind = page.find("| 2 | blind |");
  EXPECT_NE(careful, std::string::npos) << page;
  EXPECT_NE(blind, std::string::npos) << page;
}

TEST(RegretSummary, AnUnsafePlanIsAMissHoweverCheapAndTiesAreNotHits) {
  std::vector<RegretRow> rows;
  // Cell 1: the lowest-RMSE kernel crosses an obstacle; the other is safe.
  rows.push_back(summary_row("a", "low", 1, 6, 0.1, "unsafe", -0.3));
  rows.push_back(summary_row("a", "high", 1, 6, 0.2, "safe", 0.05));
  // Cells 2 and 3: both plans the same (a tie for the best).
  for (int turn : {12, 18}) {
    rows.push_back(summary_row("a", "low", 1, turn, 0.1, "safe", 0.01));
    rows.push_back(summary_row("a", "high", 1, turn, 0.2, "safe", 0.01));
  }
  // Cell 4: a third kernel ties the lowest-RMSE kernel for the best, one is worse.
  rows.push_back(summary_row("a", "low", 1, 24, 0.1, "safe", 0.0));
  rows.push_back(summary_row("a", "high", 1, 24, 0.2, "safe", 0.0));
  rows.push_back(summary_row("a", "mid", 1, 24, 0.15, "unsolved", kNaN));
  const R1Counts n = count_r1(rows, 0.75, "astar", "planned");
  EXPECT_EQ(n.misses, 1u);
  EXPECT_EQ(n.ties, 1u);      // cell 4
  EXPECT_EQ(n.undecided, 2u);  // cells 2 and 3: one outcome for all
  EXPECT_EQ(n.hits, 0u);
  EXPECT_DOUBLE_EQ(r1_fraction(n, TieRule::Half), 0.25);
  EXPECT_DOUBLE_EQ(r1_fraction(n, TieRule::Miss), 0.0);
  EXPECT_DOUBLE_EQ(r1_fraction(n, TieRule::Hit), 0.5);
  EXPECT_DOUBLE_EQ(r1_fraction(n, TieRule::LeftOut), 0.0);
  EXPECT_EQ(check_lowest_rmse_lowest_regret(rows, 0.75, "astar", "planned").verdict, kDoesNotHold);
  EXPECT_EQ(check_lowest_rmse_lowest_regret(rows, 0.75, "astar", "planned", {TieRule::Hit}).verdict, kDoesNotHold);
}

using test::tiny_field;

}  // namespace
}  // namespace safepath::study

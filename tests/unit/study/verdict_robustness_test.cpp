// Verdict robustness: claims judged again under other readings of the
// thresholds the suite chose, on small hand-made data sets whose verdict does
// or does not turn on the reading; the headline reading agrees with the claims
// table; the CSV round-trips and the report gathers every *_robustness.csv.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>
#include <stdexcept>

#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"
#include "safepath/study/analysis/kernel_ranking.hpp"
#include "safepath/study/analysis/path_claims.hpp"
#include "safepath/study/report/claims_tables.hpp"
#include "safepath/study/report/report.hpp"
#include "safepath/study/analysis/verdict_robustness.hpp"
#include "support/temp_dir.hpp"

namespace safepath::study {
namespace {

using safepath::testing::slurp;
using safepath::testing::TempDir;

const std::vector<std::string> kSix{"a", "b", "c", "d", "e", "f"};
const std::vector<std::string> kKernels{"se", "matern3", "matern5", "nn", "matern_add"};

std::vector<ReadingVerdict> rows_of(const std::vector<ReadingVerdict>& all, const std::string& claim) {
  std::vector<ReadingVerdict> out;
  for (const auto& r : all)
    if (r.claim == claim) out.push_back(r);
  return out;
}
const ReadingVerdict& headline_of(const std::vector<ReadingVerdict>& one_claim) {
  for (const auto& r : one_claim)
    if (r.headline) return r;
  throw std::runtime_error("no headline row");
}
const ClaimCheck& claim(const std::vector<ClaimCheck>& claims, const std::string& id) {
  for (const auto& c : claims)
    if (c.id == id) return c;
  throw std::runtime_error("no claim " + id);
}

// Every claim has one headline row, and its verdict is the claims table's.
template <class Checks>
void expect_headlines_match(const std::vector<ReadingVerdict>& all, const Checks& checks) {
  std::map<std::string, int> headlines;
  for (const auto& r : all) headlines[r.claim] += r.headline;
  ASSERT_FALSE(headlines.empty());
  for (const auto& [id, n] : headlines) {
    EXPECT_EQ(n, 1) << id;
    const auto rows = rows_of(all, id);
    EXPECT_GE(rows.size(), 3u) << id << ": the headline and at least two alternatives";
    EXPECT_EQ(headline_of(rows).verdict, claim(checks, id).verdict) << id;
    EXPECT_EQ(headline_of(rows).found, claim(checks, id).found) << id;
  }
}

// paths.csv rows for one seed: a–f, A* and RRT*, α ∈ {0, 0.75, 2}, planned and
// executed. Length rises and χ falls with α by far more than 2 %. In c at
// α = 0.75 A*'s planned cost is 3 % below RRT*'s. Executed paths are 0.3 %
// longer and costlier than planned, their χ 0.4 % (A*) or 0.2 % (RRT*) higher.
std::vector<PathRow> path_rows() {
  std::vector<PathRow> rows;
  for (const auto& s : kSix)
    for (const std::string p : {"astar", "rrtstar"})
      for (double a : {0.0, 0.75, 2.0}) {
        PathRow planned;
        planned.scenario = s, planned.planner = p, planned.alpha = a, planned.seed = 1, planned.phase = "planned";
        planned.status = "solved";
        planned.length_m = (a == 0 ? 300 : a == 0.75 ? 320 : 325) * (p == "rrtstar" ? 1.02 : 1.0);
        planned.complexity_gp = a == 0 ? 100 : a == 0.75 ? 80 : 75;
        planned.cost = planned.length_m + a * planned.complexity_gp;
        if (s == "c" && a == 0.75 && p == "astar") planned.cost = 0.97 * ((320 * 1.02) + 0.75 * 80);
        planned.complexity_truth = planned.complexity_gp, planned.mean_c = 0.3, planned.max_c = 0.5;
        PathRow executed = planned;
        executed.phase = "executed", executed.status = "reached";
        executed.length_m *= 1.003, executed.cost *= 1.003;
        executed.complexity_gp *= p == "astar" ? 1.004 : 1.002;
        rows.push_back(planned), rows.push_back(executed);
      }
  return rows;
}

TEST(VerdictRobustness, AThresholdThatFlipsAPathVerdictDependsOnTheReading) {
  const auto rows = path_rows();
  const auto robust = path_robustness(rows);
  expect_headlines_match(robust, check_path_claims(rows));

  // P4: A* 3 % cheaper holds when any lower cost is "clearly" lower, not at 5 % or 10 %.
  const auto p4 = rows_of(robust, "P4");
  ASSERT_EQ(p4.size(), 3u);
  std::size_t holding = 0;
  for (const auto& r : p4) holding += r.verdict == kHoldsAsStated;
  EXPECT_EQ(holding, 1u);
  EXPECT_EQ(headline_of(p4).verdict, kDoesNotHold);
  const std::string s4 = robustness_summary(p4);
  EXPECT_EQ(s4.rfind("depends on the reading: ", 0), 0u) << s4;
  for (const auto& r : p4) EXPECT_NE(s4.find(r.reading), std::string::npos) << s4;
  EXPECT_NE(s4.find(std::string(kDoesNotHold) + " under " + headline_of(p4).reading + " (headline)"), std::string::npos)
      << s4;

  // P5 and P7: executed 0.2–0.4 % above planned counts at a zero gap, not at 0.5 % or 1 %.
  for (const char* id : {"P5", "P7"}) {
    const auto r = rows_of(robust, id);
    ASSERT_EQ(r.size(), 3u) << id;
    EXPECT_EQ(headline_of(r).verdict, kHoldsAsStated) << id << ": " << headline_of(r).found;
    for (const auto& alt : r) {
      if (!alt.headline) {
        EXPECT_EQ(alt.verdict, kDoesNotHold) << id << " " << alt.reading << ": " << alt.found;
      }
    }
    EXPECT_EQ(robustness_summary(r).rfind("depends on the reading: ", 0), 0u) << robustness_summary(r);
  }
}

// The executed claims read again on the runs without the goal-capture
// manoeuvre: here the manoeuvre alone made the executed paths longer and
// costlier (without it they end where the plan does), so P5 and P7 hold only
// with it, and the table says the verdict depends on that reading.
TEST(VerdictRobustness, TheExecutedClaimsAreReadWithoutTheGoalCaptureManoeuvreToo) {
  const auto rows = path_rows();
  std::vector<PathRow> no_capture;
  for (const PathRow& r : rows)
    if (r.phase == "planned") {
      PathRow e = r;
      e.phase = "executed", e.status = "missed_goal";
      if (r.scenario != "f") no_capture.push_back(e);  // f has no such run: its captured rows stay
    }
  const auto replaced = with_executed(rows, no_capture);
  ASSERT_EQ(replaced.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const bool swapped = rows[i].phase == "executed" && rows[i].scenario != "f";
    EXPECT_EQ(replaced[i].length_m, swapped ? rows[i - 1].length_m : rows[i].length_m) << i;
    EXPECT_EQ(replaced[i].status, swapped ? "missed_goal" : rows[i].status) << i;
  }
  const auto robust = path_robustness(rows, &no_capture);
  for (const char* id : {"P5", "P7"}) {
    const auto r = rows_of(robust, id);
    ASSERT_EQ(r.size(), 4u) << id;
    EXPECT_EQ(headline_of(r).verdict, kHoldsAsStated) << id;
    EXPECT_EQ(r.back().reading, "without the goal-capture manoeuvre") << id;
    EXPECT_EQ(r.back().verdict, kDoesNotHold) << id << ": " << r.back().found;
    EXPECT_EQ(robustness_summary(r).rfind("depends on the reading: ", 0), 0u) << robustness_summary(r);
  }
  const auto p6 = rows_of(robust, "P6");
  ASSERT_EQ(p6.size(), 2u);
  EXPECT_EQ(headline_of(p6).verdict, claim(check_path_claims(rows), "P6").verdict);
  // Without the CSV of runs, the table is the one before.
  EXPECT_TRUE(rows_of(path_robustness(rows), "P6").empty());
}

// The readings reach the verdicts over fields too: one field per family
// (a#1 ... f#1, six clusters), executed 0.3 % above planned in each. P5 holds
// on 6 of 6 at a zero gap (interval above 1/2) and on 0 of 6 at 1 % (below):
// over fields the verdict depends on the reading, and the table says so.
TEST(VerdictRobustness, AReadingThatFlipsAVerdictOverFieldsIsShownAsDependingOnIt) {
  const auto readings = path_field_readings(path_rows(), nullptr);
  const auto p5 = rows_of(readings, "P5");
  ASSERT_EQ(p5.size(), 3u);
  EXPECT_EQ(headline_of(p5).verdict, kHoldsOverFields) << headline_of(p5).found;
  EXPECT_EQ(headline_of(p5).found, "6 of 6 in 6 clusters (54–100 %)");
  EXPECT_EQ(p5.back().reading, "gap > 1 %");
  EXPECT_EQ(p5.back().verdict, kFailsOverFields) << p5.back().found;
  EXPECT_EQ(robustness_summary(p5).rfind("depends on the reading: ", 0), 0u) << robustness_summary(p5);
  // P4 speaks of c alone: one field, under every reading.
  for (const auto& r : rows_of(readings, "P4")) EXPECT_EQ(r.verdict, "cannot be decided with 1 field");
  TempDir d;
  write_field_readings(d.path().string(), "path_fields_readings", readings);
  const std::string md = slurp(d.file("path_fields_readings.md"));
  EXPECT_NE(md.find("- **P5**: depends on the reading: "), std::string::npos) << md;
  EXPECT_EQ(read_robustness(d.file("path_fields_readings.csv")).size(), readings.size());
}

TEST(VerdictRobustness, AClearMarginIsRobust) {
  // P1's curves move by 6 % and more per step: monotone under any slack up to 2 %.
  const auto p1 = rows_of(path_robustness(path_rows()), "P1");
  ASSERT_EQ(p1.size(), 3u);
  EXPECT_EQ(robustness_summary(p1), std::string("robust: ") + kHoldsAsStated + " under every reading");
  std::map<std::string, int> readings;
  for (const auto& r : p1) ++readings[r.reading];
  EXPECT_EQ(readings.size(), 3u) << "each reading named differently";
}

// One seed's RMSE curves at turns 1, 8, 12, 18 and 24: `level` scales `shape`.
std::vector<RmseRecord> kernel_records(const std::function<double(const std::string&, const std::string&)>& level,
                                       const std::function<double(const std::string&, int)>& shape) {
  std::vector<RmseRecord> out;
  for (const auto& s : kSix)
    for (const auto& k : kKernels)
      for (int turn : {1, 8, 12, 18, 24}) out.push_back({s, k, 1, turn, level(s, k) * shape(k, turn)});
  return out;
}

TEST(VerdictRobustness, KernelReadingsThatFlipAndThatDoNot) {
  // K2: Matérn 3/2 below SE everywhere but d, Matérn 5/2 above SE in e: "both"
  // fails in e, "the best of them" holds with d as the stated exception.
  const auto k2_records = kernel_records(
      [](const std::string& s, const std::string& k) {
        if (s == "d" && k == "se") return 0.19;
        if (s == "e" && k == "matern5") return 0.32;
        return k == "matern_add" ? 0.20 : k == "matern3" ? 0.22 : k == "matern5" ? 0.24 : k == "se" ? 0.30 : 0.50;
      },
      [](const std::string&, int turn) { return 1.0 / turn; });
  const auto k2_robust = kernel_robustness(k2_records);
  expect_headlines_match(k2_robust, check_kernel_claims(k2_records));
  const auto k2 = rows_of(k2_robust, "K2");
  ASSERT_EQ(k2.size(), 4u);
  EXPECT_EQ(headline_of(k2).verdict, kDoesNotHold) << headline_of(k2).found;
  std::map<std::string, std::string> by_reading;
  for (const auto& r : k2) by_reading[r.reading] = r.verdict;
  EXPECT_EQ(by_reading.at("matern3 + matern5: the best below SE"), kHoldsAsStated);
  EXPECT_EQ(by_reading.at("matern3 + matern5 + matern_add: each below SE"), kDoesNotHold);
  EXPECT_EQ(by_reading.at("matern3 + matern5 + matern_add: the best below SE"), kHoldsAsStated);
  EXPECT_EQ(robustness_summary(k2).rfind("depends on the reading: ", 0), 0u);

  // K4: additive Matérn falls 10 % by turn 8 (the others 30 %), then 50 % by
  // turn 12 and more later (the others 40 %): only the 1–8 window fails.
  const auto k4_records = kernel_records(
      [](const std::string&, const std::string& k) { return k == "nn" ? 0.5 : k == "matern_add" ? 0.2 : 0.3; },
      [](const std::string& k, int turn) {
        const std::map<int, double> add{{1, 1}, {8, 0.9}, {12, 0.5}, {18, 0.45}, {24, 0.4}};
        const std::map<int, double> rest{{1, 1}, {8, 0.7}, {12, 0.6}, {18, 0.55}, {24, 0.5}};
        return (k == "matern_add" ? add : rest).at(turn);
      });
  const auto k4_robust = kernel_robustness(k4_records);
  expect_headlines_match(k4_robust, check_kernel_claims(k4_records));
  const auto k4 = rows_of(k4_robust, "K4");
  ASSERT_EQ(k4.size(), 4u);
  for (const auto& r : k4)
    EXPECT_EQ(r.verdict, r.reading == "turns 1-8" ? kDoesNotHold : kHoldsAsStated) << r.reading << ": " << r.found;
  const std::string s = robustness_summary(k4);
  EXPECT_EQ(s, std::string("depends on the reading: ") + kDoesNotHold + " under turns 1-8; " + kHoldsAsStated +
                   " under turns 1-12 (headline), turns 1-18, turns 1-last");

  // Additive Matérn falls 2 % a turn, the others as 1/turn: it is slower in every window.
  const auto slow_records = kernel_records(
      [](const std::string&, const std::string& k) { return k == "nn" ? 0.5 : k == "matern_add" ? 0.2 : 0.3; },
      [](const std::string& k, int turn) { return k == "matern_add" ? 1 - 0.02 * (turn - 1) : 1.0 / turn; });
  const auto slow = rows_of(kernel_robustness(slow_records), "K4");
  EXPECT_EQ(robustness_summary(slow), std::string("robust: ") + kDoesNotHold + " under every reading");
  EXPECT_EQ(headline_of(slow).verdict, claim(check_kernel_claims(slow_records), "K4").verdict);
}

TEST(VerdictRobustness, CsvRoundTripsAndTheReportGathersEveryStudysFile) {
  TempDir dir;
  const auto tables = dir.path() / "tables";
  std::filesystem::create_directories(tables);
  const auto rows = path_rows();
  write_robustness(tables.string(), "path", path_robustness(rows));
  const io::TextTable t = io::read_text_csv((tables / "path_robustness.csv").string());
  EXPECT_EQ(t.columns, (std::vector<std::string>{"claim", "reading", "headline", "verdict", "found"}));
  const auto back = read_robustness((tables / "path_robustness.csv").string());
  const auto original = path_robustness(rows);
  ASSERT_EQ(back.size(), original.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].claim, original[i].claim);
    EXPECT_EQ(back[i].reading, original[i].reading);
    EXPECT_EQ(back[i].headline, original[i].headline);
    EXPECT_EQ(back[i].verdict, original[i].verdict);
  }
  // Another study's file in the same format (R1's, say) is picked up too.
  write_robustness(tables.string(), "regret",
                   {{"R1", "ties count for it", true, kHoldsAsStated, "8 of 12 cells"},
                    {"R1", "ties count against it", false, kDoesNotHold, "5 of 12 cells"}});
  const std::string md = robustness_markdown(tables.string());
  for (const char* words : {"| P1 |", "| P4 |", "| R1 | **ties count for it** (headline) | holds as stated | 8 of 12 cells |",
                            "- **R1**: depends on the reading: holds as stated under ties count for it (headline); "
                            "does not hold under ties count against it",
                            "- **P1**: robust: holds as stated under every reading"})
    EXPECT_NE(md.find(words), std::string::npos) << words << "\n" << md;
  EXPECT_LT(md.find("| P1 |"), md.find("| R1 |")) << "files in name order";

  write_report(dir.path().string());
  const std::string report = slurp(dir.file("REPORT.md"));
  EXPECT_NE(report.find("### Verdict robustness"), std::string::npos);
  EXPECT_NE(report.find(md), std::string::npos);

  // Without any such file the report says so.
  TempDir empty;
  EXPECT_EQ(robustness_markdown(empty.path().string()), "");
  write_report(empty.path().string());
  EXPECT_NE(slurp(empty.file("REPORT.md")).find("no `tables/*_robustness.csv`"), std::string::npos);
}

TEST(VerdictRobustness, MalformedRowsAreRefused) {
  TempDir dir;
  const std::string d = dir.path().string();
  EXPECT_THROW(write_robustness(d, "x", {{"P1", "a", true, kHoldsAsStated, ""}, {"P1", "b", true, kDoesNotHold, ""}}),
               core::InputError)
      << "two headline readings";
  EXPECT_THROW(write_robustness(d, "x", {{"P1", "a", false, kHoldsAsStated, ""}}), core::InputError) << "no headline";
  EXPECT_THROW(write_robustness(d, "x",
                                {{"P1", "a", true, kHoldsAsStated, ""}, {"P4", "a", true, kHoldsAsStated, ""},
                                 {"P1", "b", false, kHoldsAsStated, ""}}),
               core::InputError)
      << "a claim's rows split";
  EXPECT_FALSE(std::filesystem::exists(dir.file("x_robustness.csv")));
  dir.write("bad_robustness.csv", "claim,reading,headline,verdict,found\nP1,a,yes,holds as stated,\n");
  EXPECT_THROW(read_robustness(dir.file("bad_robustness.csv")), core::InputError);
  EXPECT_THROW(robustness_markdown(d), core::InputError);
}

}  // namespace
}  // namespace safepath::study

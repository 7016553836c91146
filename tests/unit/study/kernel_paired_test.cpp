// The candidate kernel paired with each baseline over fields: family rows
// make one field per seed (one field under --fields fixed) and a fixed field
// averages its seeds; the Wilcoxon test and counts on a hand-made pair of
// CSVs; a candidate equal to its baseline ties on every field (p = 1); one
// kernel has no baseline; and kernel_rmse writes the tables and the figure's
// data.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "safepath/io/csv.hpp"
#include "safepath/study/analysis/kernel_paired.hpp"
#include "safepath/study/report/kernel_tables.hpp"
#include "safepath/study/run/kernel_regret.hpp"
#include "safepath/study/schema/kernel_regret.hpp"
#include "support/study_fixtures.hpp"
#include "support/temp_dir.hpp"

namespace safepath::study {
namespace {

using safepath::testing::slurp;
using safepath::testing::TempDir;

RmseRecord rmse(const char* scenario, const char* kernel, std::uint64_t seed, int turn, double value) {
  return {scenario, kernel, seed, turn, value};
}

RegretRow plan(const char* scenario, const char* kernel, std::uint64_t seed, int turn, const char* safety,
               double relative_regret = 0.0) {
  RegretRow r;
  r.scenario = scenario, r.kernel = kernel, r.seed = seed, r.turn = turn, r.safety = safety;
  r.alpha = 0.75, r.planner = "astar", r.phase = "planned", r.status = "solved";
  r.relative_regret = relative_regret, r.unsafe_m = std::string(safety) == "unsafe" ? 3.0 : 0.0, r.margin_m = 0;
  return r;
}

const FieldValues* find_field(const std::vector<FieldValues>& v, const std::string& field) {
  for (const auto& f : v)
    if (f.field == field) return &f;
  return nullptr;
}

TEST(KernelPaired, AFamilyGivesAFieldPerSeedAndAFixedFieldAveragesItsSeeds) {
  std::vector<RmseRecord> rows;
  for (std::uint64_t seed : {1, 2})
    for (const char* k : {"new", "old"}) {
      const double s = static_cast<double>(seed), o = std::string(k) == "old" ? 0.1 : 0.0;
      rows.push_back(rmse("a", k, seed, 1, 0.9));
      rows.push_back(rmse("a", k, seed, 10, 0.1 * s + o));  // the last recorded turn counts
      rows.push_back(rmse("volcano", k, seed, 1, 0.9));
      rows.push_back(rmse("volcano", k, seed, 8, 0.2 * s + o));
    }
  const std::vector<FieldValues> f = final_rmse_by_field(rows);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].field, "a#1");
  EXPECT_EQ(f[1].field, "a#2");
  EXPECT_EQ(f[2].field, "volcano");
  EXPECT_EQ(f[0].seeds, 1u);
  EXPECT_EQ(f[2].seeds, 2u);
  EXPECT_DOUBLE_EQ(f[1].by_kernel.at("new"), 0.2);
  EXPECT_DOUBLE_EQ(f[2].by_kernel.at("new"), 0.3);  // (0.2 + 0.4) / 2
  EXPECT_DOUBLE_EQ(f[2].by_kernel.at("old"), 0.4);
  // --fields fixed: every seed of a family is on its committed grid, one field.
  const std::vector<FieldValues> fixed = final_rmse_by_field(rows, FieldMode::Fixed);
  ASSERT_EQ(fixed.size(), 2u);
  EXPECT_EQ(fixed[0].field, "a");
  EXPECT_EQ(fixed[0].seeds, 2u);
  EXPECT_DOUBLE_EQ(fixed[0].by_kernel.at("new"), 0.15);

  // The outcome: volcano's two seeds are one field, its cells pooled.
  std::vector<RegretRow> plans{plan("a", "new", 1, 6, "safe", 0.01),     plan("a", "old", 1, 6, "unsafe"),
                               plan("a", "new", 2, 6, "safe", 0.02),     plan("a", "old", 2, 6, "safe", 0.02),
                               plan("volcano", "new", 1, 6, "unsolved"), plan("volcano", "old", 1, 6, "safe", 0.1),
                               plan("volcano", "new", 2, 6, "safe", 0.0), plan("volcano", "old", 2, 6, "safe", 0.1),
                               plan("volcano", "new", 2, 9, "safe", 0.0), plan("volcano", "old", 2, 9, "safe", 0.1)};
  const auto d = outcome_differences(plans, {}, "new", "old");
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].field, "a#1");
  EXPECT_DOUBLE_EQ(d[0].difference, -1.0);  // a safe plan beats an unsafe one
  EXPECT_DOUBLE_EQ(d[1].difference, 0.0);   // equal outcomes
  EXPECT_EQ(d[2].field, "volcano");
  EXPECT_EQ(d[2].seeds, 2u);
  EXPECT_DOUBLE_EQ(d[2].difference, (1.0 - 1.0 - 1.0) / 3.0);  // no plan loses; lower regret wins twice
  EXPECT_DOUBLE_EQ(d[2].candidate + d[2].baseline, 3.0);        // ranks in the pair
  const auto pooled = outcome_differences(plans, {}, "new", "old", FieldMode::Fixed);
  ASSERT_EQ(pooled.size(), 2u);
  EXPECT_DOUBLE_EQ(pooled[0].difference, -0.5);  // a's two seeds: one cell won, one equal
  // Rows of another setting are not read.
  plans.push_back(plan("a", "new", 1, 12, "unsafe"));
  plans.back().alpha = 2;
  plans.push_back(plan("a", "old", 1, 12, "safe"));
  plans.back().alpha = 2;
  EXPECT_DOUBLE_EQ(outcome_differences(plans, {}, "new", "old")[0].difference, -1.0);
  const auto ranks = outcome_rank_by_field(plans, {});
  EXPECT_DOUBLE_EQ(find_field(ranks, "a#1")->by_kernel.at("new"), 1.0);
  EXPECT_DOUBLE_EQ(find_field(ranks, "volcano")->by_kernel.at("old"), (1.0 + 2 + 2) / 3);
}

// kernel_rmse.csv and kernel_regret.csv rows as the studies write them.
std::string rmse_csv(const std::vector<RmseRecord>& rows) {
  std::ostringstream s;
  s << "scenario,kernel,seed,turn,n_obs,refit,rmse,nlml,hyperparameters\n";
  for (const auto& r : rows)
    s << r.scenario << "," << r.kernel << "," << r.seed << "," << r.turn << ",10,1," << io::format_number(r.rmse)
      << ",-1,log_ell=1\n";
  return s.str();
}
std::string regret_csv(const std::vector<RegretRow>& rows) {
  std::ostringstream s;
  s << schema::kernel_regret::schema().header() << "\n";
  for (const auto& r : rows)
    s << r.scenario << "," << r.kernel << "," << r.seed << "," << r.turn << ",0.1," << io::format_number(r.alpha)
      << "," << r.planner << "," << r.phase << "," << r.status << "," << r.safety << ",100,100,0,"
      << io::format_number(r.relative_regret) << "," << io::format_number(r.unsafe_m) << ",0,1,0.5,101,100,1,0.01\n";
  return s.str();
}

// Six family fields b#1..b#6; "new" (first, so the candidate) against "old"
// and "copy" (identical to "new").
struct HandMade {
  TempDir dir;
  std::string regret;
  std::vector<RegretRow> plans;
  HandMade() {
    // new − old: −0.01 ... −0.05 and +0.005 (the smallest |d|): W+ = 1, W− = 20.
    const double diff[] = {-0.01, -0.02, -0.03, -0.04, -0.05, 0.005};
    std::vector<RmseRecord> rows;
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      const double base = 0.1 + 0.01 * static_cast<double>(seed);
      rows.push_back(rmse("b", "new", seed, 12, base + diff[seed - 1]));
      rows.push_back(rmse("b", "old", seed, 12, base));
      rows.push_back(rmse("b", "copy", seed, 12, base + diff[seed - 1]));
      // Outcomes: "new" safer than "old" on seeds 1-4, equal on 5, worse on 6.
      for (int turn : {6, 12}) {
        plans.push_back(plan("b", "new", seed, turn, seed == 6 ? "unsafe" : "safe", 0.01));
        plans.push_back(plan("b", "old", seed, turn, seed <= 4 ? "unsafe" : "safe", 0.01));
        plans.push_back(plan("b", "copy", seed, turn, seed == 6 ? "unsafe" : "safe", 0.01));
      }
    }
    dir.write("kernel_rmse.csv", rmse_csv(rows));
    regret = dir.write("kernel_regret.csv", regret_csv(plans));
  }
};

TEST(KernelPaired, WilcoxonOverFieldsOnAHandMadeRun) {
  HandMade h;
  const std::string md =
      write_paired_comparison(h.regret, read_regret_rows(h.regret), {}, h.dir.path().string(), h.dir.path().string());
  const io::TextTable t = io::read_text_csv(h.dir.file("kernel_paired.csv"));
  ASSERT_EQ(t.rows.size(), 4u);  // old, copy × final RMSE, outcome
  const auto cell = [&](std::size_t row, const char* column) { return t.rows[row][t.column_index(column)]; };
  EXPECT_EQ(cell(0, "candidate"), "new");
  EXPECT_EQ(cell(0, "baseline"), "old");
  EXPECT_EQ(cell(0, "quantity"), "final_rmse");
  EXPECT_EQ(cell(0, "fields"), "6");
  EXPECT_EQ(cell(0, "better") + cell(0, "equal") + cell(0, "worse"), "501");
  EXPECT_EQ(cell(0, "w_plus"), "1");
  EXPECT_EQ(cell(0, "w_minus"), "20");
  EXPECT_EQ(cell(0, "p"), "0.0625");  // 2 · P(W+ ≤ 1) = 2 · 2/64; R: wilcox.test(c(-1,-2,-3,-4,-5,0.5))$p.value
  EXPECT_EQ(cell(0, "exact"), "1");
  EXPECT_NEAR(std::stod(cell(0, "rank_biserial")), -19.0 / 21.0, 1e-15);
  EXPECT_NEAR(std::stod(cell(0, "median_difference")), -0.025, 1e-15);
  // Outcome: better on 4 fields, equal on 1, worse on 1; |d| = 1 everywhere (ranks tie at 3).
  EXPECT_EQ(cell(1, "quantity"), "outcome");
  EXPECT_EQ(cell(1, "better") + cell(1, "equal") + cell(1, "worse"), "411");
  EXPECT_EQ(cell(1, "n"), "5");
  EXPECT_EQ(cell(1, "zeros"), "1");
  EXPECT_EQ(cell(1, "w_plus"), "3");
  EXPECT_EQ(cell(1, "w_minus"), "12");
  EXPECT_EQ(cell(1, "p"), "0.375");  // 2 · P(at most 1 of 5 signs +) = 2 · 6/32
  EXPECT_NE(md.find("## Paired over fields: new against each baseline"), std::string::npos) << md;
  EXPECT_NE(md.find("| old | final RMSE | 6 | 5 / 0 / 1 | 83.3 % [35.9 %, 99.6 %] | 1 | 20 | 0.062 (exact) | -0.90 |"),
            std::string::npos)
      << md;
  // The per-field differences: against the best baseline of each quantity.
  const io::TextTable f = io::read_text_csv(h.dir.file("kernel_paired_fields.csv"));
  ASSERT_EQ(f.rows.size(), 12u);  // 6 fields × 2 quantities
  EXPECT_EQ(f.rows[0][f.column_index("field")], "b#1");
  EXPECT_EQ(f.rows[0][f.column_index("baseline")], "copy");  // the lowest mean RMSE of the baselines
  EXPECT_EQ(f.rows[0][f.column_index("difference")], "0");
}

TEST(KernelPaired, ACandidateEqualToItsBaselineTiesOnEveryField) {
  HandMade h;
  const PairedComparison pc =
      compare_paired(read_kernel_rmse(h.dir.file("kernel_rmse.csv")), read_regret_rows(h.regret), {});
  ASSERT_EQ(pc.tests.size(), 4u);
  for (const PairedTest& t : {pc.tests[2], pc.tests[3]}) {
    EXPECT_EQ(t.baseline, "copy");
    EXPECT_EQ(t.fields, 6u);
    EXPECT_EQ(t.equal, 6u);
    EXPECT_EQ(t.wilcoxon.n, 0u);
    EXPECT_EQ(t.wilcoxon.p, 1.0);
    EXPECT_EQ(t.wilcoxon.median, 0.0);
  }
  // Equal values share their rank in every field.
  ASSERT_EQ(pc.standings.size(), 3u);
  EXPECT_EQ(pc.standings[0].kernel, "new");
  EXPECT_DOUBLE_EQ(pc.standings[0].rmse_rank, pc.standings[2].rmse_rank);
  EXPECT_DOUBLE_EQ(pc.standings[0].rmse_rank + pc.standings[1].rmse_rank + pc.standings[2].rmse_rank, 6.0);
}

TEST(KernelPaired, OneKernelHasNoBaselineAndNoRmseFileIsSaid) {
  TempDir dir;
  const std::string regret = dir.write("kernel_regret.csv", regret_csv({plan("a", "solo", 1, 6, "safe")}));
  const std::string md = write_paired_comparison(regret, read_regret_rows(regret), {}, dir.path().string(),
                                                 dir.path().string());
  EXPECT_NE(md.find("No baseline: this run has one kernel, solo."), std::string::npos) << md;
  EXPECT_EQ(io::read_text_csv(dir.file("kernel_paired.csv")).rows.size(), 0u);
  EXPECT_EQ(io::read_text_csv(dir.file("kernel_paired_fields.csv")).rows.size(), 0u);
  // Two kernels without kernel_rmse.csv beside the regret rows: outcomes only.
  const std::string two = dir.write(
      "kernel_regret.csv", regret_csv({plan("a", "solo", 1, 6, "safe"), plan("a", "duo", 1, 6, "unsafe")}));
  const std::string md2 = write_paired_comparison(two, read_regret_rows(two), {}, dir.path().string(),
                                                  dir.path().string());
  EXPECT_NE(md2.find("No kernel_rmse.csv beside kernel_regret.csv"), std::string::npos) << md2;
  EXPECT_NE(md2.find("| duo | outcome | 1 | 1 / 0 / 0 |"), std::string::npos) << md2;
  EXPECT_EQ(md2.find("final RMSE | 0"), std::string::npos) << md2;
}

// Fields of one family are not independent: ten fields of one family that all
// favour the candidate are one cluster's evidence, not ten fields'. The test
// on the clusters' mean differences says so where the test over fields does not.
TEST(KernelPaired, TheTestByClusterCountsAFamilyOnce) {
  std::vector<FieldDifference> d;
  for (int k = 1; k <= 10; ++k) d.push_back({"a#" + std::to_string(k), "a", 1, 0.1, 0.2, -0.1 - 0.01 * k});
  for (const char* s : {"b", "c", "volcano"}) d.push_back({std::string(s) + "#1", s, 1, 0.2, 0.1, 0.05});
  const PairedTest t = paired_test(PairedQuantity::FinalRmse, "se", d);
  EXPECT_EQ(t.fields, 13u);
  EXPECT_EQ(t.clusters, 4u);
  EXPECT_LT(t.wilcoxon.p, 0.05);          // over fields: 10 of 13 favour the candidate
  EXPECT_EQ(t.by_cluster.n, 4u);
  EXPECT_GT(t.by_cluster.p, 0.5);         // by cluster: 1 of 4
  EXPECT_EQ(t.by_cluster.w_minus, 4.0);   // a's mean difference is the largest |d|: rank 4
}

}  // namespace
}  // namespace safepath::study

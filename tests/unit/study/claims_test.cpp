// The claims' verdicts and seed statistics on small synthetic data sets: the
// paper's stated exceptions, per-seed counts, the sign test, mean ± sd, the
// one-seed case, and the path tables' spreads over seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>

#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"
#include "safepath/study/analysis/claims.hpp"
#include "safepath/study/analysis/kernel_ranking.hpp"
#include "safepath/study/analysis/path_claims.hpp"
#include "safepath/study/analysis/path_rows.hpp"
#include "safepath/study/report/claims_tables.hpp"
#include "safepath/study/report/path_tables.hpp"
#include "support/temp_dir.hpp"

namespace safepath::study {
namespace {

using safepath::testing::slurp;
using safepath::testing::TempDir;

const std::vector<std::string> kKernels{"se", "matern3", "matern5", "nn", "matern_add"};
const std::vector<std::string> kSix{"a", "b", "c", "d", "e", "f"};

// RMSE curves over turns 1 and 12 for every scenario × kernel of one seed;
// `rmse` gives the turn-1 value, the turn-12 value is half of it.
using RmseOf = std::function<double(const std::string& scenario, const std::string& kernel)>;
void add_seed(std::vector<RmseRecord>& out, std::uint64_t seed, const RmseOf& rmse) {
  for (const auto& s : kSix)
    for (const auto& k : kKernels)
      for (int turn : {1, 12}) out.push_back({s, k, seed, turn, turn == 1 ? rmse(s, k) : rmse(s, k) / 2});
}

// matern_add lowest (0.20), matern3 next (0.22), the rest above; `d_winner`
// takes d instead of matern_add when given.
RmseOf paper_like(const std::string& d_winner) {
  return [d_winner](const std::string& s, const std::string& k) {
    double v = k == "matern_add" ? 0.20 : k == "matern3" ? 0.22 : k == "matern5" ? 0.24 : k == "se" ? 0.30 : 0.50;
    if (s == "d" && !d_winner.empty() && k == d_winner) v = 0.10;
    return v;
  };
}

const ClaimCheck& claim(const std::vector<ClaimCheck>& claims, const std::string& id) {
  for (const auto& c : claims)
    if (c.id == id) return c;
  throw std::runtime_error("no claim " + id);
}

TEST(KernelClaimVerdicts, K1StatedExceptionIsCheckedInScenarioD) {
  std::vector<RmseRecord> everywhere, not_d, loses_in_c;
  add_seed(everywhere, 1, paper_like(""));  // matern_add wins in d as well
  add_seed(not_d, 1, paper_like("se"));     // SE takes d: the paper's exception
  add_seed(loses_in_c, 1, [](const std::string& s, const std::string& k) {
    return s == "c" && k == "matern3" ? 0.19 : paper_like("se")(s, k);
  });
  const ClaimCheck k1_everywhere = claim(check_kernel_claims(everywhere), "K1");
  EXPECT_EQ(k1_everywhere.verdict, kHoldsExceptException) << k1_everywhere.found;
  EXPECT_EQ(k1_everywhere.exception_seeds, 0u);
  const ClaimCheck k1_not_d = claim(check_kernel_claims(not_d), "K1");
  EXPECT_EQ(k1_not_d.verdict, kHoldsAsStated) << k1_not_d.found;
  EXPECT_EQ(k1_not_d.exception_seeds, 1u);
  EXPECT_NEAR(k1_not_d.margin_mean, (0.22 - 0.20) / 0.20, 1e-12);  // matern3's lead over matern_add
  const ClaimCheck k1_loses = claim(check_kernel_claims(loses_in_c), "K1");
  EXPECT_EQ(k1_loses.verdict, kDoesNotHold) << k1_loses.found;
  EXPECT_NEAR(k1_loses.margin_mean, (0.19 - 0.20) / 0.20, 1e-12);
  EXPECT_NE(k1_loses.found.find("c (matern3)"), std::string::npos) << k1_loses.found;
}

TEST(KernelClaimVerdicts, K2AndK3ReportAnExceptionThatIsNotReproduced) {
  // Matérn below SE in d too, and NN worst everywhere (b and d included).
  std::vector<RmseRecord> records;
  add_seed(records, 1, paper_like(""));
  const auto claims = check_kernel_claims(records);
  EXPECT_EQ(claim(claims, "K2").verdict, kHoldsExceptException) << claim(claims, "K2").found;
  EXPECT_EQ(claim(claims, "K3").verdict, kHoldsExceptException) << claim(claims, "K3").found;
  // NN not worst in b and d: both of K3's exceptions behave as stated.
  std::vector<RmseRecord> nn_mild;
  add_seed(nn_mild, 1, [](const std::string& s, const std::string& k) {
    return (s == "b" || s == "d") && k == "nn" ? 0.21 : paper_like("")(s, k);
  });
  EXPECT_EQ(claim(check_kernel_claims(nn_mild), "K3").verdict, kHoldsAsStated);
  // Only b behaves: the exception as a whole is not reproduced.
  std::vector<RmseRecord> only_b;
  add_seed(only_b, 1, [](const std::string& s, const std::string& k) {
    return s == "b" && k == "nn" ? 0.21 : paper_like("")(s, k);
  });
  EXPECT_EQ(claim(check_kernel_claims(only_b), "K3").verdict, kHoldsExceptException);
}

TEST(KernelClaimVerdicts, MissingScenarioOrKernelIsNotTested) {
  std::vector<RmseRecord> records;
  add_seed(records, 1, paper_like("se"));
  std::vector<RmseRecord> no_f;
  for (const auto& r : records)
    if (r.scenario != "f") no_f.push_back(r);
  for (const auto& c : check_kernel_claims(no_f)) {
    EXPECT_EQ(c.verdict.rfind("not tested: ", 0), 0u) << c.id << ": " << c.verdict;
    EXPECT_EQ(c.n_seeds, 0u);
  }
}

TEST(ClaimSeedStatistics, SignTestIsTheUpperBinomialTail) {
  EXPECT_DOUBLE_EQ(sign_test_p(5, 5), 1.0 / 32);
  EXPECT_DOUBLE_EQ(sign_test_p(3, 5), 0.5);
  EXPECT_DOUBLE_EQ(sign_test_p(0, 5), 1.0);
  for (std::size_t n : {1u, 2u, 5u, 8u, 13u})
    for (std::size_t k = 0; k <= n; ++k) {
      double p = 0;  // Σ_{i ≥ k} n! / (i! (n − i)!) / 2^n
      for (std::size_t i = k; i <= n; ++i)
        p += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0)) / std::pow(2.0, n);
      EXPECT_NEAR(sign_test_p(k, n), p, 1e-12) << k << " of " << n;
    }
}

TEST(ClaimSeedStatistics, MeanSdFormatting) {
  const MeanSd m = mean_sd({1.0, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(m.mean, 2.0);
  EXPECT_DOUBLE_EQ(m.sd, 1.0);  // n − 1 in the denominator
  EXPECT_EQ(format_mean_sd(m, 2), "2.00 ± 1.00");
  EXPECT_EQ(format_mean_sd(mean_sd({0.1234}), 3), "0.123");
  EXPECT_EQ(format_mean_sd(mean_sd({}), 3), "–");
  EXPECT_EQ(format_mean_sd(mean_sd({NAN, 4.0}), 1), "4.0") << "NaN values are left out";
  // Margins keep three significant digits, from P6's hundredths of a percent to P5's halves.
  EXPECT_EQ(format_margin(mean_sd({-0.000924})), "-0.000924");
  EXPECT_EQ(format_margin(mean_sd({0.5})), "0.500");
  EXPECT_EQ(format_margin(mean_sd({0.01, 0.03})), "0.0200 ± 0.0141");
  EXPECT_EQ(format_margin(mean_sd({})), "–");
}

TEST(ClaimSeedStatistics, ClaimHoldingOnThreeOfFiveSeedsSaysSo) {
  // matern_add best in a on seeds 1–3 by 0.02, behind matern3 by 0.005 on
  // seeds 4 and 5; on the means it still leads.
  std::vector<RmseRecord> records;
  for (std::uint64_t seed = 1; seed <= 5; ++seed)
    add_seed(records, seed, [seed](const std::string& s, const std::string& k) {
      if (s == "a" && k == "matern3") return seed <= 3 ? 0.22 : 0.195;
      return paper_like("se")(s, k);
    });
  const ClaimCheck k1 = claim(check_kernel_claims(records), "K1");
  EXPECT_EQ(k1.verdict, kHoldsAsStated) << k1.found;
  EXPECT_EQ(k1.n_seeds, 5u);
  EXPECT_EQ(k1.seeds_holding, 3u);
  EXPECT_EQ(k1.exception_seeds, 5u);
  EXPECT_DOUBLE_EQ(k1.sign_p, 0.5);  // P(X ≥ 3), X ~ Binomial(5, 1/2)
  const MeanSd expected = mean_sd({0.1, 0.1, 0.1, -0.025, -0.025});
  EXPECT_NEAR(k1.margin_mean, expected.mean, 1e-12);
  EXPECT_NEAR(k1.margin_sd, expected.sd, 1e-12);

  TempDir dir;
  write_claims(dir.path().string(), "k", check_kernel_claims(records));
  const io::TextTable t = io::read_text_csv(dir.file("k.csv"));
  EXPECT_EQ(t.columns, (std::vector<std::string>{"claim", "paper", "found", "verdict", "seeds_holding", "exception",
                                                 "margin", "sign_p"}));
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.rows[0][4], "3 of 5");
  EXPECT_EQ(t.rows[0][5], "5 of 5");
  EXPECT_EQ(t.rows[0][6], format_margin(expected));
  EXPECT_EQ(t.rows[0][7], "0.500");
  EXPECT_EQ(t.rows[3][5], "–") << "K4 states no exception";
}

TEST(ClaimSeedStatistics, OneSeedHasNoSignTest) {
  std::vector<RmseRecord> records;
  add_seed(records, 7, paper_like("se"));
  TempDir dir;
  write_claims(dir.path().string(), "k", check_kernel_claims(records));
  const io::TextTable t = io::read_text_csv(dir.file("k.csv"));
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.rows[0][3], kHoldsAsStated);
  EXPECT_EQ(t.rows[0][4], "1 of 1");
  EXPECT_EQ(t.rows[0][5], "1 of 1");
  EXPECT_EQ(t.rows[0][6], "0.100") << "a plain value with one seed";
  EXPECT_EQ(t.rows[0][7], "–");
  const std::string md = slurp(dir.file("k.md"));
  for (const char* words : {"holds as stated", "holds except the stated exception", "does not hold", "1/32",
                            "| seeds holding | exception | margin | sign p |", "- K1: "})
    EXPECT_NE(md.find(words), std::string::npos) << words;
}

// paths.csv rows: scenarios a–f, A* and RRT*, α ∈ {0, 0.75, 2}, planned and
// executed, for the given seeds. RRT* is 2 % longer than A* in c–f and 2 %
// shorter in a and b; executed paths are 1 m longer and 1 more χ than planned.
std::vector<PathRow> path_rows(const std::vector<std::uint64_t>& seeds) {
  std::vector<PathRow> rows;
  for (auto seed : seeds)
    for (const auto& s : kSix)
      for (const std::string p : {"astar", "rrtstar"})
        for (double a : {0.0, 0.75, 2.0})
          for (const std::string phase : {"planned", "executed"}) {
            PathRow r;
            r.scenario = s, r.planner = p, r.alpha = a, r.seed = seed, r.phase = phase;
            r.status = phase == "planned" ? "solved" : "reached";
            r.length_m = 300 + (a == 0 ? 0 : a == 0.75 ? 20 : 25) + static_cast<double>(seed);
            r.complexity_gp = 100 - (a == 0 ? 0 : a == 0.75 ? 20 : 25);
            if (p == "rrtstar") r.length_m *= (s == "a" || s == "b") ? 0.98 : 1.02;
            if (phase == "executed") r.length_m += 1, r.complexity_gp += 1;
            r.complexity_truth = r.complexity_gp;
            r.cost = r.length_m + a * r.complexity_gp;
            r.mean_c = r.complexity_gp / r.length_m;
            r.max_c = 0.5;
            rows.push_back(r);
          }
  return rows;
}

TEST(PathClaimVerdicts, P3ChecksTheImpliedExceptionsAAndB) {
  auto rows = path_rows({1});
  EXPECT_EQ(claim(check_path_claims(rows), "P3").verdict, kHoldsAsStated);
  for (auto& r : rows)
    if (r.scenario == "a" && r.planner == "rrtstar") r.length_m *= 1.1;  // now longer in a too
  const ClaimCheck p3 = claim(check_path_claims(rows), "P3");
  EXPECT_EQ(p3.verdict, kHoldsExceptException) << p3.found;
  EXPECT_NEAR(p3.margin_mean, 0.02, 1e-12);
  EXPECT_EQ(claim(check_path_claims(rows), "P1").verdict, kHoldsAsStated);
}

TEST(PathClaimVerdicts, PerSeedCountsAndTheExecutedClaimsAlone) {
  // A* 10 % cheaper than RRT* in c on seeds 1–3, as costly on seeds 4 and 5:
  // the mean is 6 % cheaper, so P4 holds on the means and on 3 of 5 seeds.
  auto rows = path_rows({1, 2, 3, 4, 5});
  std::map<std::uint64_t, double> rrt_cost;
  for (const auto& r : rows)
    if (r.scenario == "c" && r.planner == "rrtstar" && r.alpha == 0.75 && r.phase == "planned") rrt_cost[r.seed] = r.cost;
  for (auto& r : rows)
    if (r.scenario == "c" && r.planner == "astar" && r.alpha == 0.75 && r.phase == "planned")
      r.cost = (r.seed <= 3 ? 0.9 : 1.0) * rrt_cost[r.seed];
  const auto claims = check_path_claims(rows);
  ASSERT_EQ(claims.size(), 7u);
  const ClaimCheck& p4 = claim(claims, "P4");
  EXPECT_EQ(p4.verdict, kHoldsAsStated) << p4.found;
  EXPECT_EQ(p4.n_seeds, 5u);
  EXPECT_EQ(p4.seeds_holding, 3u);
  EXPECT_FALSE(p4.has_exception);
  EXPECT_NEAR(p4.margin_mean, (3 * 0.05 + 2 * -0.05) / 5, 1e-12);

  // The executed claims alone, from a CSV with extra columns in another order.
  TempDir dir;
  std::string csv = "switch_distance_m,scenario,planner,alpha,seed,phase,length_m,complexity_gp,complexity_truth,cost,"
                    "mean_c,max_c,status,vessel_length_m\n";
  for (const auto& r : rows)
    csv += "12," + r.scenario + "," + r.planner + "," + io::format_number(r.alpha) + "," + std::to_string(r.seed) + "," +
           r.phase + "," + io::format_number(r.length_m) + "," + io::format_number(r.complexity_gp) + "," +
           io::format_number(r.complexity_truth) + "," + io::format_number(r.cost) + "," + io::format_number(r.mean_c) +
           "," + io::format_number(r.max_c) + "," + r.status + ",6\n";
  const auto read = read_path_rows(dir.write("sens.csv", csv));
  ASSERT_EQ(read.size(), rows.size());
  EXPECT_EQ(read[7].seed, rows[7].seed);
  EXPECT_EQ(read[7].length_m, rows[7].length_m);
  const auto executed = check_executed_claims(read);
  ASSERT_EQ(executed.size(), 3u);
  EXPECT_EQ(executed[0].id, "P5");
  // Every pair longer and costlier, but for A* in c on seeds 4 and 5, whose
  // planned cost was raised to RRT*'s above the executed one: 11 of 12 pairs.
  EXPECT_EQ(executed[0].verdict, kHoldsAsStated) << executed[0].found;
  EXPECT_EQ(executed[0].seeds_holding, 5u);
  EXPECT_DOUBLE_EQ(executed[0].sign_p, 1.0 / 32);
  EXPECT_NEAR(executed[0].margin_mean, (3 * 0.5 + 2 * (11.0 / 12 - 0.5)) / 5, 1e-12);
  EXPECT_EQ(executed[2].id, "P7");
  EXPECT_EQ(executed[1].verdict, claim(claims, "P6").verdict);

  EXPECT_THROW(read_path_rows(dir.write("bad.csv", "scenario,planner,alpha,seed,phase,length_m,complexity_gp,"
                                                   "complexity_truth,cost,mean_c,max_c,status\n"
                                                   "a,astar,0.75,x,planned,1,1,1,1,1,1,solved\n")),
               core::InputError);
}

TEST(PathTables, ShowMeanAndSdAndWriteSeedRangesForTheFigures) {
  TempDir dir;
  auto write_paths = [&](const std::vector<PathRow>& rows) {
    io::CsvWriter w(dir.file("paths.csv"), {"scenario", "planner", "alpha", "seed", "phase", "length_m", "complexity_gp",
                                            "complexity_truth", "cost", "mean_c", "max_c", "status"});
    for (const auto& r : rows)
      w.row(r.scenario, r.planner, r.alpha, static_cast<unsigned long long>(r.seed), r.phase, r.length_m, r.complexity_gp,
            r.complexity_truth, r.cost, r.mean_c, r.max_c, r.status);
    w.commit();
  };
  write_paths(path_rows({1, 2, 3}));
  write_path_tables(dir.file("paths.csv"), dir.path().string(), dir.path().string());
  // A* planned length at α = 0 in a is 301, 302, 303 m: 302.0 ± 1.0.
  EXPECT_NE(slurp(dir.file("paths.md")).find("| a | A* | planned | 302.0 ± 1.0 | 302.0 ± 1.0 | 100.0 ± 0.0 |"),
            std::string::npos)
      << slurp(dir.file("paths.md"));
  const io::TextTable wide = io::read_text_csv(dir.file("paths_wide_a0.csv"));
  EXPECT_EQ(wide.columns.size(), 1u + 12u + 24u);
  EXPECT_EQ(wide.rows[0][wide.column_index("length_m_astar_planned")], "302");
  EXPECT_EQ(wide.rows[0][wide.column_index("length_m_astar_planned_min")], "301");
  EXPECT_EQ(wide.rows[0][wide.column_index("length_m_astar_planned_max")], "303");
  const io::TextTable summary = io::read_text_csv(dir.file("paths_summary.csv"));
  EXPECT_EQ(summary.rows[0][summary.column_index("length_m_sd")], "1");
  // α figure: each seed's mean over scenarios; A* planned at α = 0 is 301 + seed throughout.
  const io::TextTable alpha = io::read_text_csv(dir.file("alpha_summary.csv"));
  EXPECT_EQ(alpha.columns.size(), 3u + 4u + 8u);
  EXPECT_EQ(alpha.rows[0][alpha.column_index("length_m")], "302");
  EXPECT_EQ(alpha.rows[0][alpha.column_index("length_m_min")], "301");
  EXPECT_EQ(alpha.rows[0][alpha.column_index("length_m_max")], "303");

  // One seed: plain means, the ranges collapse onto them.
  write_paths(path_rows({4}));
  write_path_tables(dir.file("paths.csv"), dir.path().string(), dir.path().string());
  EXPECT_NE(slurp(dir.file("paths.md")).find("| a | A* | planned | 304.0 | 304.0 | 100.0 |"), std::string::npos);
  const io::TextTable one = io::read_text_csv(dir.file("paths_wide_a0.csv"));
  EXPECT_EQ(one.rows[0][one.column_index("length_m_astar_planned_min")], "304");
  EXPECT_EQ(one.rows[0][one.column_index("length_m_astar_planned_max")], "304");
  EXPECT_NE(slurp(dir.file("path_claims.md")).find("| 1 of 1 |"), std::string::npos);
}

}  // namespace
}  // namespace safepath::study

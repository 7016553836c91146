// Verdicts over fields (docs/design.md §4.7): rates, intervals, the undecided
// verdict, exceptions counted apart, and fields that follow --fields.
#include "safepath/study/analysis/field_verdicts.hpp"

#include <gtest/gtest.h>

#include "safepath/io/csv.hpp"
#include "safepath/study/analysis/kernel_ranking.hpp"
#include "safepath/study/report/claims_tables.hpp"
#include "support/temp_dir.hpp"

namespace safepath::study {
namespace {

using safepath::testing::slurp;
using safepath::testing::TempDir;

FieldOutcome outcome(const std::string& scenario, int realisation, bool holds, FieldRole role = FieldRole::Claimed) {
  return {"X", scenario, realisation > 0 ? scenario + "#" + std::to_string(realisation) : scenario, role, holds};
}

TEST(FieldVerdicts, IntervalDecidesHoldsFailsOrUndecided) {
  // 27 of 30: Clopper-Pearson 0.7347-0.9789 (R: binom.test(27, 30)), wholly above 1/2.
  EXPECT_EQ(verdict_over_fields(rate_of(27, 30)), kHoldsOverFields);
  EXPECT_NEAR(rate_of(27, 30).ci.lower, 0.73471154952579187, 1e-12);
  EXPECT_EQ(verdict_over_fields(rate_of(0, 10)), kFailsOverFields);  // upper 0.3085
  // 5 of 5: lower 0.478, and no outcome of five fields could do better.
  EXPECT_EQ(verdict_over_fields(rate_of(5, 5)), "cannot be decided with 5 fields");
  EXPECT_FALSE(decidable(rate_of(3, 5), 0.5));
  EXPECT_TRUE(decidable(rate_of(3, 6), 0.5));  // 6 of 6 would: lower 0.541
  EXPECT_EQ(verdict_over_fields(rate_of(3, 6)), kUndecided);
  EXPECT_EQ(verdict_over_fields(rate_of(27, 30), 0.8), kUndecided);  // the strict boundary lies inside
  EXPECT_EQ(format_rate(rate_of(27, 30)), "27 of 30 (73–98 %)");
  EXPECT_EQ(format_rate(rate_of(0, 0)), "–");
  EXPECT_NE(verdict_over_fields(rate_of(0, 0)).find("not tested"), std::string::npos);
}

TEST(FieldVerdicts, ExceptionsRealFieldsAndSubBinFamiliesAreCountedApart) {
  std::vector<FieldOutcome> o;
  for (int k = 1; k <= 10; ++k) o.push_back(outcome("a", k, true));
  for (int k = 1; k <= 10; ++k) o.push_back(outcome("e", k, false));  // a sub-bin family where the rule fails
  for (int k = 1; k <= 5; ++k) o.push_back(outcome("d", k, true, FieldRole::Exception));
  o.push_back(outcome("volcano", 0, true));
  o.push_back(outcome("vancouver", 0, false));
  const auto v = judge_over_fields(o, {"e"});
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].claimed.k, 11u);
  EXPECT_EQ(v[0].claimed.n, 22u);  // the exception's fields are not among them
  EXPECT_EQ(v[0].synthetic.n, 20u);
  EXPECT_EQ(v[0].real.k, 1u);
  EXPECT_EQ(v[0].real.n, 2u);
  EXPECT_EQ(v[0].exception.k, 5u);
  EXPECT_EQ(v[0].claimed.clusters(), 4u);  // a, e and the two real fields
  // 11 of 22 straddles 1/2; 22 of 22 in these clusters would not (lower 0.675).
  EXPECT_EQ(v[0].verdict, kUndecided);
  // 11 of 12 without e, but in 3 clusters (a's ten fields and two real ones):
  // even 12 of 12 there would leave the interval below 1/2 ...
  EXPECT_EQ(v[0].verdict_resolvable, "cannot be decided with 12 fields in 3 clusters");
  // ... where the fields as independent trials would have decided it.
  EXPECT_EQ(verdict_over_fields(rate_of(11, 12)), kHoldsOverFields);
  EXPECT_EQ(v[0].verdict_pooled, kUndecided);  // 11 of 22 pooled
  EXPECT_EQ(v[0].by_scenario.at("e").k, 0u);
  EXPECT_EQ(v[0].order.front(), "a");
}

// Windows of one raster ("etopo_hawaii", "etopo_azores") are one cluster by
// default, the safe side; counted as clusters of their own they narrow the
// interval, and the verdicts table shows that reading beside the headline.
TEST(FieldVerdicts, WindowsOfOneRasterAreOneClusterUnlessReadOtherwise) {
  std::vector<FieldOutcome> o;
  for (const char* w : {"etopo_hawaii", "etopo_azores", "etopo_atlantic", "etopo_galapagos"})
    o.push_back(outcome(w, 0, true));
  for (const char* s : {"volcano", "bei", "gorillas", "olinda"}) o.push_back(outcome(s, 0, true));
  o.push_back(outcome("luxembourg", 0, false));
  const auto v = judge_over_fields(o, {});
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].claimed.n, 9u);
  EXPECT_EQ(v[0].claimed.clusters(), 6u);  // etopo, volcano, bei, gorillas, olinda, luxembourg
  EXPECT_EQ(v[0].windows.clusters(), 9u);
  EXPECT_EQ(v[0].real.clusters(), 6u);
  EXPECT_LT(v[0].claimed.ci.lower, v[0].windows.ci.lower);
  EXPECT_EQ(v[0].by_scenario.size(), 9u);  // each window still has its own row
}

// What more clusters would buy: drawn from clusters that are all alike, every
// draw is the same study, so the mean width is that study's interval exactly;
// drawn from mixed clusters the interval narrows as clusters are added; and
// the same seed gives the same widths.
TEST(FieldVerdicts, IntervalWidthShrinksWithTheNumberOfClusters) {
  const auto alike = interval_width_by_clusters({{4, 5}, {4, 5}}, {2, 4, 6}, 50);
  ASSERT_EQ(alike.size(), 3u);
  EXPECT_EQ(alike[1].clusters, 4u);
  const Rate four = clustered_rate_of({{4, 5}, {4, 5}, {4, 5}, {4, 5}});
  EXPECT_NEAR(alike[1].mean_width, four.ci.upper - four.ci.lower, 1e-12);
  const std::vector<ClusterCount> mixed = {{5, 5}, {0, 5}, {4, 5}, {1, 5}, {3, 5}};
  const auto w = interval_width_by_clusters(mixed);
  ASSERT_EQ(w.size(), kWidthSizes.size());
  EXPECT_EQ(w.front().clusters, 2u);
  EXPECT_EQ(w.back().clusters, 40u);
  for (std::size_t i = 3; i + 1 < w.size(); ++i)  // from 5 clusters on, each size narrower than the last
    EXPECT_GT(w[i].mean_width, w[i + 1].mean_width) << w[i + 1].clusters;
  EXPECT_LT(w.back().mean_width, 0.5 * w[3].mean_width);  // 40 clusters against 5
  const auto again = interval_width_by_clusters(mixed);
  for (std::size_t i = 0; i < w.size(); ++i) EXPECT_EQ(w[i].mean_width, again[i].mean_width);
  EXPECT_NE(interval_width_by_clusters(mixed, kWidthSizes, kWidthDraws, 7)[3].mean_width, w[3].mean_width);
  EXPECT_TRUE(interval_width_by_clusters({}).empty());
}

// Outcomes that cluster by family: three families hold on all their fields,
// three on none but one. Pooled, 16 of 30 fields look like independent
// evidence; by family the rate is far less certain, and the interval says so.
TEST(FieldVerdicts, FieldsOfOneFamilyCountAsOneClusterNotAsIndependentTrials) {
  std::vector<FieldOutcome> o;
  for (const char* s : {"a", "b", "c"})
    for (int k = 1; k <= 5; ++k) o.push_back(outcome(s, k, true));
  for (const char* s : {"d", "e", "f"})
    for (int k = 1; k <= 5; ++k) o.push_back(outcome(s, k, std::string(s) == "d" && k == 1));
  const auto v = judge_over_fields(o, {});
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].claimed.k, 16u);
  EXPECT_EQ(v[0].claimed.clusters(), 6u);
  const Interval pooled = v[0].pooled.ci, clustered = v[0].claimed.ci;
  EXPECT_LT(clustered.lower, pooled.lower - 0.1);
  EXPECT_GT(clustered.upper, pooled.upper + 0.1);
  EXPECT_EQ(format_rate(v[0].claimed).rfind("16 of 30 in 6 clusters (", 0), 0u) << format_rate(v[0].claimed);
  // A family's own count keeps its independent-trials interval.
  EXPECT_EQ(v[0].by_scenario.at("a").ci.lower, clopper_pearson(5, 5).lower);
}

// A claim about a mean curve, read field by field, says so in its row.
TEST(FieldVerdicts, ALabelledClaimSaysWhatItsRowReads) {
  TempDir d;
  std::vector<FieldOutcome> o{outcome("a", 1, true), outcome("b", 1, false)};
  for (auto& x : o) x.claim = "P1";
  write_field_verdicts(d.path().string(), "path_fields", o, {}, {{"P1", "the suite's reading"}});
  const std::string md = slurp(d.file("path_fields.md"));
  EXPECT_NE(md.find("| P1 (the suite's reading) |"), std::string::npos) << md;
  EXPECT_EQ(io::read_text_csv(d.file("path_fields.csv")).rows[0][0], "P1");  // the CSV's key stays the id
}

TEST(FieldVerdicts, AFamilyHeldOnOneFieldIsStillSynthetic) {
  // Under --fields fixed a family's field is labelled by its id alone; it is
  // still a synthetic field, never a real one.
  const auto v = judge_over_fields({outcome("a", 0, true), outcome("volcano", 0, false)}, {});
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].synthetic.n, 1u);
  EXPECT_EQ(v[0].real.n, 1u);
  EXPECT_EQ(v[0].real.k, 0u);
}

TEST(FieldVerdicts, KernelRulesFollowTheFieldMode) {
  // Two seeds of family b and of a fixed field: matern_add lowest in b#1, se in b#2.
  std::vector<RmseRecord> records;
  auto add = [&](const std::string& sc, std::uint64_t seed, const std::string& k, double rmse) {
    for (int t : {1, 12}) records.push_back({sc, k, seed, t, rmse});
  };
  const char* kernels[] = {"se", "matern3", "matern5", "nn", "matern_add"};
  for (std::uint64_t seed : {1, 2})
    for (const char* k : kernels) {
      const bool add_best = seed == 1;
      double v = std::string(k) == "nn" ? 0.5 : 0.2;
      if (std::string(k) == "matern_add") v = add_best ? 0.1 : 0.3;
      if (std::string(k) == "se") v = add_best ? 0.25 : 0.05;
      add("b", seed, k, v);
      add("mine", seed, k, v);
    }
  auto k1 = [](const std::vector<FieldOutcome>& all) {
    std::vector<FieldOutcome> out;
    for (const auto& o : all)
      if (o.claim == "K1") out.push_back(o);
    return out;
  };
  const auto realisations = k1(kernel_field_outcomes(records, scenario::FieldMode::Realisations));
  ASSERT_EQ(realisations.size(), 3u);  // in first appearance: b#1, mine (both seeds), b#2
  EXPECT_EQ(realisations[0].field, "b#1");
  EXPECT_TRUE(realisations[0].holds);
  EXPECT_EQ(realisations[1].field, "mine");
  EXPECT_EQ(realisations[2].field, "b#2");
  EXPECT_FALSE(realisations[2].holds);
  const auto fixed = k1(kernel_field_outcomes(records, scenario::FieldMode::Fixed));
  ASSERT_EQ(fixed.size(), 2u);  // b and mine, each the mean over its seeds
  EXPECT_EQ(fixed[0].field, "b");
}

}  // namespace
}  // namespace safepath::study

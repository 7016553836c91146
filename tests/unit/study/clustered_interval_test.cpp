// The interval for a proportion over clustered trials (stats.hpp,
// korn_graubard): against R's survey package on over-dispersed clusters, the
// suite's two cautious choices (no more than independent trials; no interval
// narrower than that where the clusters show no spread), one cluster, and a
// coverage simulation of studies whose fields cluster by family, where the
// pooled Clopper–Pearson interval, which treats the fields as independent,
// covers the true rate too rarely.
#include <gtest/gtest.h>

#include <random>

#include "safepath/core/error.hpp"
#include "safepath/study/analysis/stats.hpp"

namespace safepath::study {
namespace {

std::vector<ClusterCount> counts(const std::vector<std::size_t>& k, const std::vector<std::size_t>& n) {
  std::vector<ClusterCount> out;
  for (std::size_t i = 0; i < k.size(); ++i) out.push_back({k[i], n[i]});
  return out;
}

// Reference: R 4.2 with survey 4.1-1 (Debian r-cran-survey),
//   d <- svydesign(ids = ~cl, data = data.frame(cl, y), weights = ~1)
//   svyciprop(~y, d, method = "beta")
// with one row per trial and its cluster's id.
TEST(KornGraubard, MatchesRsSurveyPackageOnOverDispersedClusters) {
  const ClusteredInterval a = korn_graubard(counts({5, 5, 0, 4, 3, 5, 1, 5, 2}, std::vector<std::size_t>(9, 5)));
  EXPECT_DOUBLE_EQ(a.estimate, 30.0 / 45);
  EXPECT_NEAR(a.ci.lower, 0.32118837421274576, 1e-10);
  EXPECT_NEAR(a.ci.upper, 0.91474828470933467, 1e-10);
  EXPECT_EQ(a.clusters, 9u);
  EXPECT_LT(a.n_effective, 45.0 / 3);  // 5 of 5 or 0 of 5 in most clusters: a third of the trials' worth or less
  const ClusteredInterval b = korn_graubard(counts({1, 0, 0, 0, 0}, std::vector<std::size_t>(5, 5)));
  EXPECT_NEAR(b.ci.lower, 5.6528700346462198e-05, 1e-12);
  EXPECT_NEAR(b.ci.upper, 0.30535381488403590, 1e-10);
  // Pooled Clopper–Pearson treats the 45 trials as independent: far narrower.
  const Interval pooled = clopper_pearson(30, 45);
  EXPECT_GT(pooled.lower, a.ci.lower + 0.15);
  EXPECT_LT(pooled.upper, a.ci.upper);
}

TEST(KornGraubard, NeverNarrowerThanIndependentTrials) {
  // Under-dispersed clusters (R: 0.536–0.709, from 16 trials): capped at the 16.
  const auto c = counts({2, 3, 1, 4}, {3, 5, 2, 6});
  const ClusteredInterval k = korn_graubard(c);
  EXPECT_EQ(k.n_effective, 16.0);
  EXPECT_LT(k.ci.lower, 0.53554875093616017);
  EXPECT_GT(k.ci.upper, 0.70858242097289126);
  // Every cluster at the rate, and every trial a success: no spread to measure, the trials count as they are
  // (with 3 clusters' degrees of freedom); R gives no interval here.
  const ClusteredInterval all = korn_graubard(counts({5, 5, 5}, {5, 5, 5}));
  EXPECT_EQ(all.n_effective, 15.0);
  EXPECT_EQ(all.ci.upper, 1.0);
  // By hand: N_eff = 15 (t_14 / t_2)^2 = 15 (2.1448 / 4.3027)^2 = 3.727, lower = 0.025^(1 / 3.727).
  EXPECT_NEAR(all.ci.lower, 0.3717, 5e-4);
  EXPECT_LT(all.ci.lower, clopper_pearson(15, 15).lower);  // 0.782: three clusters are not fifteen trials
}

TEST(KornGraubard, OneClusterDecidesNothingAndBadInputIsRefused) {
  const ClusteredInterval one = korn_graubard(counts({5, 0}, {5, 0}));  // an empty cluster holds no trial
  EXPECT_EQ(one.clusters, 1u);
  EXPECT_EQ(one.ci.lower, 0.0);
  EXPECT_EQ(one.ci.upper, 1.0);
  EXPECT_THROW(korn_graubard({}), core::InputError);
  EXPECT_THROW(korn_graubard(counts({3}, {2})), core::InputError);
  EXPECT_THROW(korn_graubard(counts({1, 1}, {2, 2}), 1.0), core::InputError);
}

// Studies like the suite's: 9 clusters (six families, three real fields) of 5
// fields, each cluster's rate drawn from Beta(mu phi, (1 - mu) phi), so that
// fields of one cluster agree far more often than fields of two (phi = 2: an
// intra-cluster correlation of 1/3). The estimand is mu, the expected rate
// over clusters. Seeded; 4000 studies.
TEST(KornGraubard, CoversTheTrueRateNearlyAsOftenAsItSaysWherePooledIntervalsDoNot) {
  std::mt19937_64 rng(42);
  for (const double mu : {0.5, 0.7}) {
    const double phi = 2;
    std::gamma_distribution<double> ga(mu * phi, 1.0), gb((1 - mu) * phi, 1.0);
    int clustered = 0, pooled = 0;
    const int studies = 4000;
    for (int s = 0; s < studies; ++s) {
      std::vector<ClusterCount> c;
      std::size_t k = 0;
      for (int i = 0; i < 9; ++i) {
        const double x = ga(rng), y = gb(rng), rate = x / (x + y);
        std::binomial_distribution<std::size_t> trials(5, rate);
        c.push_back({trials(rng), 5});
        k += c.back().k;
      }
      const Interval a = korn_graubard(c).ci, b = clopper_pearson(k, 45);
      clustered += a.lower <= mu && mu <= a.upper;
      pooled += b.lower <= mu && mu <= b.upper;
    }
    const double cov = static_cast<double>(clustered) / studies, cov_pooled = static_cast<double>(pooled) / studies;
    EXPECT_GE(cov, 0.92) << "mu " << mu;
    EXPECT_LE(cov, 0.98) << "mu " << mu;
    EXPECT_LT(cov_pooled, 0.85) << "mu " << mu;
    std::printf("mu %.1f: coverage Korn-Graubard %.3f, pooled Clopper-Pearson %.3f\n", mu, cov, cov_pooled);
  }
}

}  // namespace
}  // namespace safepath::study

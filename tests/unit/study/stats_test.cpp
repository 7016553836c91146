// The exact statistics behind verdicts over fields: the Clopper–Pearson
// interval and the Wilcoxon signed-rank test against values computed by R
// 4.2.2 (Debian's r-base-core; each R command is beside its value), and
// their properties: the interval holds k/n, widens with the confidence and
// mirrors under k -> n - k; the exact p equals a brute-force enumeration of
// every sign assignment, ties and zeros included; bad input is one error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "safepath/core/error.hpp"
#include "safepath/study/analysis/stats.hpp"

namespace safepath::study {
namespace {

constexpr double kTol = 1e-13;  // R prints 17 digits; the values agree to about 1e-15

TEST(ClopperPearson, MatchesR) {
  struct Case {
    std::size_t k, n;
    double confidence, lower, upper;
  } cases[] = {
      {27, 30, 0.95, 0.73471154952579187, 0.97888286297027738},  // binom.test(27, 30)$conf.int
      {0, 5, 0.95, 0.0, 0.52182375010498139},                     // binom.test(0, 5)$conf.int
      {5, 5, 0.95, 0.47817624989501861, 1.0},                     // binom.test(5, 5)$conf.int
      {3, 10, 0.95, 0.066739511177734495, 0.65245285005999731},   // binom.test(3, 10)$conf.int
      {1, 1, 0.95, 0.025000000000000022, 1.0},                    // binom.test(1, 1)$conf.int
      {50, 100, 0.95, 0.39832112950330101, 0.60167887049669899},  // binom.test(50, 100)$conf.int
      {3, 10, 0.99, 0.037007221096232092, 0.73511398528713079},   // binom.test(3, 10, conf.level = 0.99)$conf.int
      {27, 30, 0.80, 0.79070053441297583, 0.96269225970949646},   // binom.test(27, 30, conf.level = 0.8)$conf.int
  };
  for (const Case& c : cases) {
    const Interval ci = clopper_pearson(c.k, c.n, c.confidence);
    EXPECT_NEAR(ci.lower, c.lower, kTol) << c.k << " of " << c.n << " at " << c.confidence;
    EXPECT_NEAR(ci.upper, c.upper, kTol) << c.k << " of " << c.n << " at " << c.confidence;
  }
  // The ends are exact, not approached.
  EXPECT_EQ(clopper_pearson(0, 5).lower, 0.0);
  EXPECT_EQ(clopper_pearson(5, 5).upper, 1.0);
}

TEST(ClopperPearson, HoldsTheProportionWidensWithConfidenceAndMirrors) {
  for (std::size_t n : {1u, 2u, 7u, 30u, 101u, 1000u})
    for (std::size_t k = 0; k <= n; k += (n > 40 ? n / 10 : 1)) {
      const double share = static_cast<double>(k) / static_cast<double>(n);
      const Interval narrow = clopper_pearson(k, n, 0.8), mid = clopper_pearson(k, n), wide = clopper_pearson(k, n, 0.99);
      EXPECT_LE(mid.lower, share) << k << "/" << n;
      EXPECT_GE(mid.upper, share) << k << "/" << n;
      EXPECT_LE(wide.lower, mid.lower) << k << "/" << n;
      EXPECT_LE(mid.lower, narrow.lower) << k << "/" << n;
      EXPECT_GE(wide.upper, mid.upper) << k << "/" << n;
      EXPECT_GE(mid.upper, narrow.upper) << k << "/" << n;
      if (k > 0 && k < n) {
        EXPECT_LT(wide.lower, narrow.lower) << k << "/" << n;  // strictly, inside the range
      }
      const Interval mirror = clopper_pearson(n - k, n);
      EXPECT_NEAR(mid.lower, 1.0 - mirror.upper, kTol) << k << "/" << n;
      EXPECT_NEAR(mid.upper, 1.0 - mirror.lower, kTol) << k << "/" << n;
    }
}

TEST(ClopperPearson, BadInputIsAnInputError) {
  EXPECT_THROW(clopper_pearson(0, 0), core::InputError);
  EXPECT_THROW(clopper_pearson(6, 5), core::InputError);
  for (double c : {0.0, 1.0, -0.5, 2.0, std::numeric_limits<double>::quiet_NaN()})
    EXPECT_THROW(clopper_pearson(1, 5, c), core::InputError) << c;
  try {
    clopper_pearson(6, 5);
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "clopper_pearson: k = 6 successes of n = 5: k between 0 and n");
  }
}

TEST(Wilcoxon, ExactMatchesR) {
  // d1 <- c(0.5, -1.25, 2, 3.5, -0.75, 4, 5.5, 6.25)
  const std::vector<double> d1{0.5, -1.25, 2, 3.5, -0.75, 4, 5.5, 6.25};
  const WilcoxonResult w1 = wilcoxon_signed_rank(d1);
  EXPECT_TRUE(w1.exact);
  EXPECT_EQ(w1.n, 8u);
  EXPECT_DOUBLE_EQ(w1.w_plus, 31);  // wilcox.test(d1, exact = TRUE)$statistic
  EXPECT_DOUBLE_EQ(w1.w_minus, 5);
  EXPECT_NEAR(w1.p, 0.078125000000000028, kTol);  // wilcox.test(d1, exact = TRUE)$p.value
  EXPECT_NEAR(w1.rank_biserial, 26.0 / 36.0, kTol);
  EXPECT_DOUBLE_EQ(w1.median, 2.75);
  EXPECT_DOUBLE_EQ(w1.hodges_lehmann, 2.4375);  // wilcox.test(d1, exact = TRUE, conf.int = TRUE)$estimate
  // d2 <- c(-3, -1, 2, 4, 5, 6, 7, 8, 9, 10, 11, 12)
  const WilcoxonResult w2 = wilcoxon_signed_rank({-3, -1, 2, 4, 5, 6, 7, 8, 9, 10, 11, 12});
  EXPECT_DOUBLE_EQ(w2.w_plus, 74);                 // wilcox.test(d2, exact = TRUE)$statistic
  EXPECT_NEAR(w2.p, 0.0034179687500000026, kTol);  // wilcox.test(d2, exact = TRUE)$p.value
  // d3 <- -(1:6): every difference on one side, the smallest p of n = 6.
  const WilcoxonResult w3 = wilcoxon_signed_rank({-1, -2, -3, -4, -5, -6});
  EXPECT_DOUBLE_EQ(w3.w_plus, 0);                 // wilcox.test(d3, exact = TRUE)$statistic
  EXPECT_NEAR(w3.p, 0.031250000000000014, kTol);  // wilcox.test(d3, exact = TRUE)$p.value
  EXPECT_DOUBLE_EQ(w3.rank_biserial, -1);
}

TEST(Wilcoxon, NormalApproximationMatchesR) {
  // The z of d1 gives R's approximate p: 2 * pnorm(-|z|).
  // wilcox.test(d1, exact = FALSE, correct = TRUE)$p.value
  const WilcoxonResult w1 = wilcoxon_signed_rank({0.5, -1.25, 2, 3.5, -0.75, 4, 5.5, 6.25});
  EXPECT_NEAR(std::erfc(std::abs(w1.z) / std::sqrt(2.0)), 0.080057919984434747, kTol);
  // Above 50 non-zero differences the p is the normal approximation's, with
  // ties and zeros: d5 <- ((1:60) * 37) %% 23 - 8 (2 zeros, n = 58).
  std::vector<double> d5;
  for (int i = 1; i <= 60; ++i) d5.push_back(static_cast<double>((i * 37) % 23 - 8));
  const WilcoxonResult w5 = wilcoxon_signed_rank(d5);
  EXPECT_FALSE(w5.exact);
  EXPECT_EQ(w5.n, 58u);
  EXPECT_EQ(w5.zeros, 2u);
  EXPECT_DOUBLE_EQ(w5.w_plus, 1267);            // wilcox.test(d5, exact = FALSE, correct = TRUE)$statistic
  EXPECT_NEAR(w5.p, 0.001448586795459592, kTol);  // wilcox.test(d5, exact = FALSE, correct = TRUE)$p.value
  // d6 <- ((1:70) * 41) %% 97 / 10 - 4 (no zeros)
  std::vector<double> d6;
  for (int i = 1; i <= 70; ++i) d6.push_back(static_cast<double>((i * 41) % 97) / 10 - 4);
  const WilcoxonResult w6 = wilcoxon_signed_rank(d6);
  EXPECT_DOUBLE_EQ(w6.w_plus, 1621.5);             // wilcox.test(d6, exact = FALSE, correct = TRUE)$statistic
  EXPECT_NEAR(w6.p, 0.013422197669567006, kTol);  // wilcox.test(d6, exact = FALSE, correct = TRUE)$p.value
}

TEST(Wilcoxon, ExactWithTiesAndZerosMatchesREnumeration) {
  // d4 <- c(0, 1, -1, 2, 2, -2, 3, 3, 3, 4, 0, 5). R's wilcox.test gives only
  // the normal approximation here:
  //   wilcox.test(d4, exact = FALSE, correct = TRUE)$statistic, $p.value -> 49.5, 0.027495967938017184
  // and the exact p comes from enumerating all 2^10 sign assignments in R:
  //   d <- d4[d4 != 0]; r <- rank(abs(d)); obs <- sum(r[d > 0])
  //   s <- apply(as.matrix(expand.grid(rep(list(0:1), 10))), 1, function(b) sum(r * b))
  //   min(1, 2 * min(mean(s <= obs), mean(s >= obs)))   -> 0.025390625
  const WilcoxonResult w = wilcoxon_signed_rank({0, 1, -1, 2, 2, -2, 3, 3, 3, 4, 0, 5});
  EXPECT_TRUE(w.exact);
  EXPECT_EQ(w.n, 10u);
  EXPECT_EQ(w.zeros, 2u);
  EXPECT_DOUBLE_EQ(w.w_plus, 49.5);
  EXPECT_DOUBLE_EQ(w.p, 0.025390625);
  EXPECT_NEAR(std::erfc(std::abs(w.z) / std::sqrt(2.0)), 0.027495967938017184, kTol);
}

// The two-sided exact p by its definition: the share of the 2^n sign
// assignments of the non-zero |d| whose W+ lies at least as far from its
// mean n(n+1)/4 as the observed one (the null distribution is symmetric, so
// this is twice the smaller tail). Midranks by counting, not by sorting.
double brute_force_p(const std::vector<double>& d) {
  std::vector<double> a;
  for (double x : d)
    if (x != 0) a.push_back(std::abs(x));
  const std::size_t n = a.size();
  std::vector<double> rank(n);
  for (std::size_t i = 0; i < n; ++i) {
    double below = 0, same = 0;
    for (std::size_t j = 0; j < n; ++j) below += a[j] < a[i], same += a[j] == a[i];
    rank[i] = below + (same + 1) / 2;
  }
  double observed = 0, centre = 0;
  std::size_t i = 0;
  for (double x : d)
    if (x != 0) observed += x > 0 ? rank[i] : 0, centre += rank[i] / 2, ++i;
  std::uint64_t far = 0;
  for (std::uint64_t mask = 0; mask < (std::uint64_t{1} << n); ++mask) {
    double w = 0;
    for (std::size_t j = 0; j < n; ++j)
      if (mask >> j & 1) w += rank[j];
    far += std::abs(w - centre) >= std::abs(observed - centre) - 1e-9;
  }
  return static_cast<double>(far) / std::ldexp(1.0, static_cast<int>(n));
}

TEST(Wilcoxon, ExactPIsTheEnumerationOfEverySignAssignment) {
  std::mt19937 rng(20240611);
  std::uniform_int_distribution<int> value(-4, 4), size(1, 14);  // small integers: many ties and zeros
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<double> d(static_cast<std::size_t>(size(rng)));
    for (double& x : d) x = 0.5 * value(rng);
    const WilcoxonResult w = wilcoxon_signed_rank(d);
    EXPECT_TRUE(w.exact);
    EXPECT_DOUBLE_EQ(w.p, w.n ? brute_force_p(d) : 1.0) << "trial " << trial;
    EXPECT_DOUBLE_EQ(w.w_plus + w.w_minus, static_cast<double>(w.n * (w.n + 1)) / 2) << "trial " << trial;
  }
}

TEST(Wilcoxon, MirrorsUnderNegationAndSwitchesToNormalAbove50) {
  const std::vector<double> d{0.3, -1.1, 2.4, 2.4, -0.2, 5.0, 0.0, 3.3};
  std::vector<double> neg;
  for (double x : d) neg.push_back(-x);
  const WilcoxonResult a = wilcoxon_signed_rank(d), b = wilcoxon_signed_rank(neg);
  EXPECT_DOUBLE_EQ(a.w_plus, b.w_minus);
  EXPECT_DOUBLE_EQ(a.p, b.p);
  EXPECT_DOUBLE_EQ(a.rank_biserial, -b.rank_biserial);
  EXPECT_DOUBLE_EQ(a.median, -b.median);
  // 50 positive differences: exact, p = 2 / 2^50; one more: the approximation.
  std::vector<double> up;
  for (int i = 1; i <= 50; ++i) up.push_back(i);
  const WilcoxonResult w50 = wilcoxon_signed_rank(up);
  EXPECT_TRUE(w50.exact);
  EXPECT_DOUBLE_EQ(w50.p, std::ldexp(1.0, -49));
  up.push_back(51);
  EXPECT_FALSE(wilcoxon_signed_rank(up).exact);
}

TEST(Wilcoxon, NoEvidenceAndBadInput) {
  const WilcoxonResult none = wilcoxon_signed_rank({});
  EXPECT_EQ(none.n, 0u);
  EXPECT_EQ(none.p, 1.0);
  EXPECT_TRUE(std::isnan(none.median));
  const WilcoxonResult zeros = wilcoxon_signed_rank({0, 0, 0});  // e.g. a kernel against itself
  EXPECT_EQ(zeros.n, 0u);
  EXPECT_EQ(zeros.zeros, 3u);
  EXPECT_EQ(zeros.p, 1.0);
  EXPECT_EQ(zeros.median, 0.0);
  EXPECT_TRUE(std::isnan(zeros.rank_biserial));
  EXPECT_TRUE(std::isnan(zeros.z));
  EXPECT_THROW(wilcoxon_signed_rank({1, std::numeric_limits<double>::quiet_NaN()}), core::InputError);
  EXPECT_THROW(wilcoxon_signed_rank({std::numeric_limits<double>::infinity()}), core::InputError);
  try {
    wilcoxon_signed_rank({1, std::nan("")});
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "wilcoxon_signed_rank: difference 2 (nan): a finite number");
  }
}

TEST(Median, OddEvenAndEmpty) {
  EXPECT_DOUBLE_EQ(median_of({3, 1, 2}), 2);
  EXPECT_DOUBLE_EQ(median_of({4, 1, 3, 2}), 2.5);
  EXPECT_TRUE(std::isnan(median_of({})));
}

}  // namespace
}  // namespace safepath::study

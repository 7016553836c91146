#pragma once
// Exact small-sample statistics for verdicts over many fields (docs/design.md
// §4.8, "Paired comparison over fields"): the Clopper–Pearson interval of a
// binomial proportion and the Wilcoxon signed-rank test of paired differences.
// Both are computed exactly where the suite's sample sizes allow (a handful
// to a few dozen fields), so a p-value or an interval never rests on a
// large-sample approximation that the sample cannot support.
#include <cstddef>
#include <vector>

#include "safepath/core/math.hpp"

namespace safepath::study {

struct Interval {
  double lower = 0.0, upper = 1.0;
};

// The exact (central) confidence interval for the success probability of k
// successes in n trials: C. J. Clopper and E. S. Pearson, "The use of
// confidence or fiducial limits illustrated in the case of the binomial",
// Biometrika 26 (1934) 404–413. With a = (1 − confidence)/2, `lower` solves
// P(X ≥ k | p) = a and `upper` solves P(X ≤ k | p) = a for X ~ Binomial(n, p);
// lower = 0 for k = 0 and upper = 1 for k = n. Each limit is found by
// bisection on p of the binomial tail, summed term by term in log space
// (log C(n, i) from lgamma), to the last bit of a double; the tails are
// monotone in p, so the bisection cannot miss. (The same limits are the
// a and 1 − a quantiles of Beta(k, n − k + 1) and Beta(k + 1, n − k); R's
// binom.test gives them so.) Costs O(n) per bisection step.
// Throws core::InputError for n = 0, k > n, or a confidence outside (0, 1).
Interval clopper_pearson(std::size_t k, std::size_t n, double confidence = 0.95);

// A proportion over trials that come in clusters (fields of one family, or
// of one real raster, are not independent): the interval of E. L. Korn and
// B. I. Graubard, "Confidence intervals for proportions with small expected
// number of positive counts estimated from survey data", Survey Methodology
// 24 (1998) 193–201, as R's survey::svyciprop(method = "beta") computes it:
//   p = K / N (K successes of N trials over C clusters);
//   v = C / (C − 1) · Σ_c (k_c − p n_c)² / N², the between-cluster
//       (with-replacement) variance of p;
//   N_eff = p (1 − p) / v, times (t_{N−1} / t_{C−1})² at the interval's
//       tail (fewer clusters, fewer degrees of freedom);
//   the Clopper–Pearson limits at N_eff·p successes of N_eff trials, from the
//       beta quantiles (real-valued counts).
// Two choices of the suite's own, both towards the cautious side: N_eff is
// capped at N (clusters never count as more than independent trials; R lets
// under-dispersed clusters raise it), and where v = 0 (p is 0 or 1, or every
// cluster at p) N_eff is N (R gives no interval there). With one cluster the
// interval is [0, 1]: there is no between-cluster spread to measure.
// Throws core::InputError for no trials, a cluster with k > n, or a
// confidence outside (0, 1).
struct ClusterCount {
  std::size_t k = 0, n = 0;  // successes and trials in one cluster
};
struct ClusteredInterval {
  std::size_t k = 0, n = 0, clusters = 0;
  double estimate = kNaN;     // K / N
  double n_effective = kNaN;  // N_eff before the degrees-of-freedom factor
  Interval ci;
};
ClusteredInterval korn_graubard(const std::vector<ClusterCount>& clusters, double confidence = 0.95);

// The Wilcoxon signed-rank test of "the differences are symmetric about 0"
// against either direction (F. Wilcoxon, "Individual comparisons by ranking
// methods", Biometrics Bulletin 1 (1945) 80–83).
//
// - Zeros are dropped before ranking (Wilcoxon's original rule, also R's
//   wilcox.test): n counts the non-zero differences, and a difference of
//   exactly 0 is evidence for neither side.
// - |d| are ranked 1..n; equal |d| (compared exactly) share their mean rank.
// - p is two-sided, p = min(1, 2·min(P(W+ ≤ w), P(W+ ≥ w))) under the null in
//   which each difference's sign is + or − with probability 1/2 independently,
//   given the |d|. For n ≤ kWilcoxonExactMax it is exact: the null
//   distribution of W+ over all 2^n sign assignments, enumerated by dynamic
//   programming over the ranks. With ties the ranks are the midranks; doubled
//   they are integers, so the same DP gives the exact conditional
//   distribution (R's wilcox.test instead falls back to the normal
//   approximation whenever there are ties or zeros).
// - For larger n, the normal approximation with the tie correction of the
//   variance, Var = n(n+1)(2n+1)/24 − Σ(t³ − t)/48 over groups of t tied |d|,
//   and a continuity correction of 1/2 towards the mean (as R's
//   wilcox.test(correct = TRUE)).
// - n = 0 (no differences, or all zero): p = 1, W± = 0, z and r NaN.
// Throws core::InputError naming the first difference that is NaN or infinite.
inline constexpr std::size_t kWilcoxonExactMax = 50;

struct WilcoxonResult {
  std::size_t n = 0;      // non-zero differences, the ones ranked
  std::size_t zeros = 0;  // differences equal to 0, dropped
  double w_plus = 0.0, w_minus = 0.0;  // rank sums of the positive and of the negative differences
  double p = 1.0;                      // two-sided
  bool exact = true;                   // p from the exact null distribution (else the normal approximation)
  // (W+ − n(n+1)/4 ∓ 1/2) / sd: the normal approximation's statistic, given
  // whichever p is reported (NaN for n = 0).
  double z = kNaN;
  // The matched-pairs rank-biserial correlation r = (W+ − W−)/(W+ + W−)
  // (D. S. Kerby, "The simple difference formula: an approach to teaching
  // nonparametric correlation", Comprehensive Psychology 3 (2014)): the share
  // of the rank weight on the positive side minus that on the negative, in
  // [−1, 1]; NaN for n = 0.
  double rank_biserial = kNaN;
  // Of every difference given, zeros included; NaN without differences.
  double median = kNaN;
  // The Hodges–Lehmann estimator: the median of the Walsh averages
  // (d_i + d_j)/2, i ≤ j, of every difference given (O(N²) of them).
  double hodges_lehmann = kNaN;
};

WilcoxonResult wilcoxon_signed_rank(const std::vector<double>& differences);

// The median of `values` (the mean of the middle two for an even count); NaN
// when empty.
double median_of(std::vector<double> values);

// The q-quantile of v by linear interpolation between order statistics
// (NaN for none; an infinite neighbour gives the upper one).
double quantile(std::vector<double> v, double q);

// P(X ≥ k) for X ~ Binomial(n, 1/2): the one-sided exact sign test.
double sign_test_p(std::size_t k, std::size_t n);


struct MeanSd {
  double mean = kNaN, sd = kNaN;  // sd with n − 1; NaN with fewer than 2 values
  std::size_t n = 0;
  double min = kNaN, max = kNaN;  // of the values summarised
};
MeanSd mean_sd(const std::vector<double>& values);  // non-finite values are left out


// Ranks from 1 of v, ascending; ties share their mean rank.
std::vector<double> ranks(const std::vector<double>& v);

// Spearman's rank correlation of x and y (ties share their mean rank); NaN
// with fewer than two pairs or a constant side.
double spearman(const std::vector<double>& x, const std::vector<double>& y);


}  // namespace safepath::study

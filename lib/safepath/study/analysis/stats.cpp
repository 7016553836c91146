#include "safepath/study/analysis/stats.hpp"

#include <algorithm>
#include <numeric>
#include <cmath>
#include <cstdint>
#include <string>

#include <boost/math/distributions/students_t.hpp>
#include <boost/math/special_functions/beta.hpp>

#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"
#include "safepath/core/math.hpp"

namespace safepath::study {

namespace {

// Σ_{i = from..to} C(n, i) p^i (1 − p)^(n − i) for 0 < p < 1, each term in log
// space and summed relative to the largest, so neither a tiny p nor a large n
// underflows the terms that matter or overflows C(n, i).
double binomial_range(std::size_t from, std::size_t to, std::size_t n, double p) {
  const double nd = static_cast<double>(n), lp = std::log(p), lq = std::log1p(-p);
  const double lgn = std::lgamma(nd + 1);
  std::vector<double> logs;
  logs.reserve(to - from + 1);
  for (std::size_t i = from; i <= to; ++i) {
    const double id = static_cast<double>(i);
    logs.push_back(lgn - std::lgamma(id + 1) - std::lgamma(nd - id + 1) + id * lp + (nd - id) * lq);
  }
  const double top = *std::max_element(logs.begin(), logs.end());
  double sum = 0;
  for (double l : logs) sum += std::exp(l - top);
  return std::exp(top) * sum;
}

// The p in (0, 1) where the monotone tail(p) crosses `target`: bisection
// until the bracket cannot shrink in double precision. `rising`: tail
// increases with p.
template <class Tail>
double solve_tail(const Tail& tail, double target, bool rising) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if ((tail(mid) < target) == rising)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

Interval clopper_pearson(std::size_t k, std::size_t n, double confidence) {
  const std::string where = "clopper_pearson";
  if (n == 0) throw core::InputError(where, "n = 0 trials", "at least one trial");
  if (k > n)
    throw core::InputError(where, "k = " + std::to_string(k) + " successes of n = " + std::to_string(n),
                         "k between 0 and n");
  if (!(confidence > 0.0 && confidence < 1.0))
    throw core::InputError(where, "confidence " + io::format_number(confidence), "a level in (0, 1), e.g. 0.95");
  const double a = 0.5 * (1.0 - confidence);
  Interval ci;
  // P(X ≥ k | p) rises with p; the lower limit is where it reaches a.
  if (k > 0) ci.lower = solve_tail([&](double p) { return binomial_range(k, n, n, p); }, a, true);
  // P(X ≤ k | p) falls with p; the upper limit is where it falls to a.
  if (k < n) ci.upper = solve_tail([&](double p) { return binomial_range(0, k, n, p); }, a, false);
  return ci;
}

double median_of(std::vector<double> values) {
  if (values.empty()) return kNaN;
  const std::size_t m = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(m), values.end());
  const double upper = values[m];
  if (values.size() % 2) return upper;
  return 0.5 * (*std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(m)) + upper);
}

ClusteredInterval korn_graubard(const std::vector<ClusterCount>& clusters, double confidence) {
  const std::string where = "korn_graubard";
  if (!(confidence > 0.0 && confidence < 1.0))
    throw core::InputError(where, "confidence " + io::format_number(confidence), "a level in (0, 1), e.g. 0.95");
  ClusteredInterval out;
  for (const ClusterCount& c : clusters) {
    if (c.k > c.n)
      throw core::InputError(where, "a cluster of k = " + std::to_string(c.k) + " successes of n = " + std::to_string(c.n),
                             "k between 0 and n");
    if (c.n == 0) continue;  // an empty cluster holds no trial
    out.k += c.k, out.n += c.n, ++out.clusters;
  }
  if (out.n == 0) throw core::InputError(where, "no trials", "at least one trial");
  const double n = static_cast<double>(out.n), p = static_cast<double>(out.k) / n;
  out.estimate = p;
  if (out.clusters < 2) {
    out.n_effective = n;
    return out;  // [0, 1]
  }
  const double m = static_cast<double>(out.clusters);
  double ss = 0;
  for (const ClusterCount& c : clusters) {
    const double d = static_cast<double>(c.k) - p * static_cast<double>(c.n);
    ss += d * d;
  }
  const double v = m / (m - 1) * ss / (n * n);
  out.n_effective = v > 0 ? std::min(n, p * (1 - p) / v) : n;
  const double a = (1 - confidence) / 2;
  const auto t = [&](double df) { return boost::math::quantile(boost::math::students_t(df), a); };
  // N >= C >= 2 here: both t's have at least one degree of freedom.
  const double scale = t(n - 1) / t(m - 1);
  const double ne = out.n_effective * scale * scale, x = ne * p;
  out.ci.lower = out.k == 0 ? 0.0 : boost::math::ibeta_inv(x, ne - x + 1, a);
  out.ci.upper = out.k == out.n ? 1.0 : boost::math::ibeta_inv(x + 1, ne - x, 1 - a);
  return out;
}

WilcoxonResult wilcoxon_signed_rank(const std::vector<double>& differences) {
  WilcoxonResult w;
  std::vector<double> nonzero;
  for (std::size_t i = 0; i < differences.size(); ++i) {
    const double d = differences[i];
    if (!std::isfinite(d))
      throw core::InputError("wilcoxon_signed_rank", "difference " + std::to_string(i + 1) + " (" + io::format_number(d) + ")",
                           "a finite number");
    if (d == 0.0)
      ++w.zeros;
    else
      nonzero.push_back(d);
  }
  w.median = median_of(differences);
  if (!differences.empty()) {
    std::vector<double> walsh;
    walsh.reserve(differences.size() * (differences.size() + 1) / 2);
    for (std::size_t i = 0; i < differences.size(); ++i)
      for (std::size_t j = i; j < differences.size(); ++j) walsh.push_back(0.5 * (differences[i] + differences[j]));
    w.hodges_lehmann = median_of(std::move(walsh));
  }
  const std::size_t n = nonzero.size();
  w.n = n;
  if (n == 0) return w;  // p = 1: nothing speaks for either side

  // Midranks of |d|, doubled so that they are integers: 2·rank = i + j + 2
  // for the tied run at sorted positions i..j.
  std::sort(nonzero.begin(), nonzero.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  std::vector<std::uint64_t> twice(n);
  double tie_term = 0;  // Σ (t³ − t) over runs of t equal |d|
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j + 1 < n && std::abs(nonzero[j + 1]) == std::abs(nonzero[i])) ++j;
    for (std::size_t k = i; k <= j; ++k) twice[k] = i + j + 2;
    const double t = static_cast<double>(j - i + 1);
    tie_term += t * t * t - t;
    i = j + 1;
  }
  std::uint64_t twice_plus = 0, twice_total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    twice_total += twice[i];
    if (nonzero[i] > 0) twice_plus += twice[i];
  }
  w.w_plus = 0.5 * static_cast<double>(twice_plus);
  w.w_minus = 0.5 * static_cast<double>(twice_total - twice_plus);
  w.rank_biserial = (w.w_plus - w.w_minus) / (w.w_plus + w.w_minus);

  const double nd = static_cast<double>(n);
  const double mean = nd * (nd + 1) / 4;
  const double sd = std::sqrt(nd * (nd + 1) * (2 * nd + 1) / 24 - tie_term / 48);
  const double off = w.w_plus - mean;
  const double correction = off > 0 ? 0.5 : off < 0 ? -0.5 : 0.0;
  w.z = sd > 0 ? (off - correction) / sd : kNaN;

  w.exact = n <= kWilcoxonExactMax;
  if (w.exact) {
    // count[s]: sign assignments whose doubled W+ is s. At most 2^50 of
    // them, exact in 64 bits; the doubled sums reach n(n + 1) ≤ 2550.
    std::vector<std::uint64_t> count(twice_total + 1, 0);
    count[0] = 1;
    std::uint64_t reached = 0;
    for (std::uint64_t r : twice) {
      for (std::uint64_t s = reached + 1; s-- > 0;)
        if (count[s]) count[s + r] += count[s];
      reached += r;
    }
    std::uint64_t at_most = 0, at_least = 0;
    for (std::uint64_t s = 0; s <= twice_total; ++s) (s <= twice_plus ? at_most : at_least) += count[s];
    at_least += count[twice_plus];  // the observed sum belongs to both tails
    const double all = std::ldexp(1.0, static_cast<int>(n));
    w.p = std::min(1.0, 2.0 * static_cast<double>(std::min(at_most, at_least)) / all);
  } else {
    w.p = std::isfinite(w.z) ? std::erfc(std::abs(w.z) / std::sqrt(2.0)) : 1.0;
  }
  return w;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const double at = q * (v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at)), hi = static_cast<std::size_t>(std::ceil(at));
  if (std::isinf(v[lo]) || std::isinf(v[hi])) return v[hi];
  return v[lo] + (at - lo) * (v[hi] - v[lo]);
}

double sign_test_p(std::size_t k, std::size_t n) {
  if (k > n) return 0.0;
  // Σ_{i=k..n} C(n, i) / 2^n, with C(n, i) built up as a double (exact for the
  // few seeds a study runs, and no overflow for many).
  double term = std::pow(0.5, static_cast<double>(n));  // C(n, 0) / 2^n
  double p = 0;
  for (std::size_t i = 0; i <= n; ++i) {
    if (i >= k) p += term;
    term = term * static_cast<double>(n - i) / static_cast<double>(i + 1);
  }
  return std::min(p, 1.0);
}

MeanSd mean_sd(const std::vector<double>& values) {
  MeanSd m;
  double sum = 0;
  for (double v : values)
    if (std::isfinite(v)) {
      sum += v, ++m.n;
      m.min = m.n == 1 ? v : std::min(m.min, v);
      m.max = m.n == 1 ? v : std::max(m.max, v);
    }
  if (m.n == 0) return m;
  m.mean = sum / static_cast<double>(m.n);
  if (m.n < 2) return m;
  double ss = 0;
  for (double v : values)
    if (std::isfinite(v)) ss += (v - m.mean) * (v - m.mean);
  m.sd = std::sqrt(ss / static_cast<double>(m.n - 1));
  return m;
}

std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    const double mean_rank = 0.5 * static_cast<double>(i + j) + 1.0;  // ranks from 1; ties share their mean
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = mean_rank;
    i = j + 1;
  }
  return r;
}

double spearman(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2) return kNaN;
  const std::vector<double> rx = ranks(x), ry = ranks(y);
  const double mx = mean_sd(rx).mean, my = mean_sd(ry).mean;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    sxy += (rx[i] - mx) * (ry[i] - my), sxx += (rx[i] - mx) * (rx[i] - mx), syy += (ry[i] - my) * (ry[i] - my);
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : kNaN;
}

}  // namespace safepath::study

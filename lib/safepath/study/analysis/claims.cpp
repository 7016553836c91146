#include "safepath/study/analysis/claims.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "safepath/core/atomic_file.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/core/text.hpp"

namespace safepath::study {

std::string verdict_of(const Evaluation& e) {
  if (!e.tested) return "not tested: " + e.why_not;
  if (!e.holds) return kDoesNotHold;
  return e.exception_as_stated.value_or(true) ? kHoldsAsStated : kHoldsExceptException;
}

namespace {

using core::fixed;

}  // namespace

ClaimCheck judge(const Claim& claim, const Evaluation& on_means, const std::vector<Evaluation>& on_seeds) {
  ClaimCheck c;
  c.id = claim.id;
  c.paper = claim.paper;
  c.margin_definition = claim.margin;
  c.found = on_means.found;
  c.verdict = verdict_of(on_means);
  c.has_exception = on_means.exception_as_stated.has_value();
  if (!on_means.tested) return c;  // no headline, so nothing for the seeds to agree with
  std::vector<double> margins;
  for (const auto& e : on_seeds) {
    if (!e.tested) continue;
    ++c.n_seeds;
    c.seeds_holding += e.holds;
    c.exception_seeds += e.exception_as_stated.value_or(false);
    margins.push_back(e.margin);
  }
  const MeanSd m = mean_sd(margins);
  c.margin_mean = m.mean, c.margin_sd = m.sd, c.margin_n = m.n;
  // Seeds agreeing with the headline's direction: holding if it holds, failing if not.
  const std::size_t agree = on_means.holds ? c.seeds_holding : c.n_seeds - c.seeds_holding;
  if (c.n_seeds >= 2) c.sign_p = sign_test_p(agree, c.n_seeds);
  return c;
}

std::string format_mean_sd(const MeanSd& m, int decimals) {
  if (m.n == 0 || !std::isfinite(m.mean)) return "–";
  if (m.n < 2 || !std::isfinite(m.sd)) return fixed(m.mean, decimals);
  return fixed(m.mean, decimals) + " ± " + fixed(m.sd, decimals);
}

std::string format_margin(const MeanSd& m) {
  // Margins range from a few hundredths of a percent (P6) to one half (P5):
  // three significant digits of the larger of mean and sd, at most 6 decimals
  // (the 1e-9 keeps 0.0999999… at the decimals of 0.1).
  const double scale = std::max(std::abs(m.mean), std::isfinite(m.sd) ? m.sd : 0.0);
  int decimals = 3;
  if (std::isfinite(scale) && scale > 0) decimals = std::clamp(2 - static_cast<int>(std::floor(std::log10(scale) + 1e-9)), 0, 6);
  return format_mean_sd(m, decimals);
}

std::string claims_preamble() {
  return "Verdicts are judged on the means over seeds. **holds as stated**: the main part of the claim holds and "
         "every exception the paper states is one here too (the rule fails in that scenario). **holds except the "
         "stated exception**: the main part holds, but a scenario the paper names as an exception satisfies the "
         "rule as well, so the paper's exception is not reproduced. **does not hold**: the main part fails. "
         "**not tested**: the run lacks what the claim needs.\n\n"
         "Then every seed alone (with `--fields realisations` a seed is a new realisation of every family, so each "
         "seed is a fresh draw of the six-scenario study; the real fields are the same in every seed): *seeds "
         "holding* counts the seeds on which the main part holds; *exception* the "
         "seeds on which every stated exception behaves as stated (– when the claim states none); *margin* is the "
         "claim's deciding quantity, positive where the main part holds, as mean ± sd over seeds (defined below the "
         "table); *sign p* is a one-sided exact sign test, p = P(X ≥ k) for X ~ Binomial(N, 1/2), with k the seeds "
         "agreeing with the headline verdict (holding if it holds, failing if it does not). With N = 5 seeds the "
         "smallest p is 1/32 ≈ 0.031, reached only when all 5 agree; with one seed there is no test (–).\n\n";
}

std::string as_percent(double share, int decimals) {
  return std::isfinite(share) ? core::fixed(100 * share, decimals) + " %" : "–";
}

}  // namespace safepath::study

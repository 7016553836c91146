#include "safepath/study/analysis/claims.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "safepath/core/atomic_file.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/core/text.hpp"
#include "safepath/study/report/markdown_table.hpp"

namespace safepath::study {

std::string verdict_of(const Evaluation& e) {
  if (!e.tested) return "not tested: " + e.why_not;
  if (!e.holds) return kDoesNotHold;
  return e.exception_as_stated.value_or(true) ? kHoldsAsStated : kHoldsExceptException;
}

namespace {

using core::fixed;
std::string format_p(double p) {
  if (!std::isfinite(p)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, p >= 0.001 ? "%.3f" : "%.1e", p);
  return buf;
}

// The seed columns as the tables show them ("–" where nothing was judged).
std::string seeds_holding_cell(const ClaimCheck& c) { return c.n_seeds ? count_of(c.seeds_holding, c.n_seeds) : "–"; }
std::string exception_cell(const ClaimCheck& c) {
  return c.has_exception && c.n_seeds ? count_of(c.exception_seeds, c.n_seeds) : "–";
}
std::string margin_cell(const ClaimCheck& c) { return format_margin(MeanSd{c.margin_mean, c.margin_sd, c.margin_n}); }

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

void write_claims(const std::string& tables_dir, const std::string& stem, const std::vector<ClaimCheck>& claims) {
  // The suite's CSVs are unquoted, so cells must not hold commas.
  auto nocomma = [](std::string s) {
    std::replace(s.begin(), s.end(), ',', ';');
    return s;
  };
  io::CsvWriter csv(tables_dir + "/" + stem + ".csv",
                    {"claim", "paper", "found", "verdict", "seeds_holding", "exception", "margin", "sign_p"});
  std::ostringstream md;
  md << claims_preamble();
  MarkdownTable table({"claim", "the paper", "this run (means over seeds)", "verdict", "seeds holding", "exception",
                       "margin", "sign p"});
  for (const auto& c : claims) {
    csv.row(c.id, nocomma(c.paper), nocomma(c.found), nocomma(c.verdict), seeds_holding_cell(c), exception_cell(c),
            margin_cell(c), format_p(c.sign_p));
    table.row({c.id, c.paper, c.found.empty() ? "–" : c.found, c.verdict, seeds_holding_cell(c), exception_cell(c),
               margin_cell(c), format_p(c.sign_p)});
  }
  md << table.str();
  md << "\nMargins:\n";
  for (const auto& c : claims)
    if (!c.margin_definition.empty()) md << "- " << c.id << ": " << c.margin_definition << "\n";
  csv.commit();
  core::write_file_atomically(tables_dir + "/" + stem + ".md", md.str());
}

}  // namespace safepath::study

#pragma once
// A claim of the paper set beside what a run found (docs/design.md §4.7 item 8), and
// the markdown + CSV tables the report embeds.
//
// Every claim is judged twice: on the means over seeds (the headline finding and
// verdict) and on each seed alone (how often the finding recurs, and a sign test
// of that). One function per claim evaluates a data set of either kind and
// returns an Evaluation; judge() turns the evaluations into a ClaimCheck.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "safepath/core/math.hpp"
#include "safepath/study/analysis/stats.hpp"

namespace safepath::study {

// One claim judged on one data set (the means over seeds, or one seed's rows).
struct Evaluation {
  bool tested = false;
  std::string why_not;  // when !tested: what the data set lacks ("needs α = 0.75")
  bool holds = false;   // the main part of the claim
  // Whether every exception the paper states behaves as stated, i.e. the
  // exception scenario does NOT satisfy the rule; nullopt: the claim states none.
  std::optional<bool> exception_as_stated;
  std::string found;
  double margin = kNaN;  // the deciding quantity (> 0 where the main part holds); NaN if none
};

inline Evaluation not_tested(std::string why) {
  Evaluation e;
  e.why_not = std::move(why);
  return e;
}

// What a claim says and how its margin is defined (for the table's preamble).
struct Claim {
  std::string id;      // "K1"
  std::string paper;   // what the paper says, exceptions included
  std::string margin;  // what the margin measures; empty when the claim has none
};

struct ClaimCheck {
  std::string id;       // "K1"
  std::string paper;    // what the paper says
  std::string found;    // what this run found (on the means over seeds)
  std::string verdict;  // kVerdict* below, or "not tested: ..."
  std::string margin_definition;
  // Each seed alone. n_seeds counts the seeds the claim could be judged on.
  std::size_t n_seeds = 0, seeds_holding = 0;
  bool has_exception = false;
  std::size_t exception_seeds = 0;  // seeds on which every stated exception is an exception
  double margin_mean = kNaN, margin_sd = kNaN;  // over seeds (sd with n − 1)
  std::size_t margin_n = 0;                              // seeds with a finite margin
  double sign_p = kNaN;  // one-sided sign test over seeds; NaN with fewer than 2 seeds
};

inline const char* const kHoldsAsStated = "holds as stated";
inline const char* const kHoldsExceptException = "holds except the stated exception";
inline const char* const kDoesNotHold = "does not hold";

// The verdict of one evaluation, as judge() gives it for the means.
std::string verdict_of(const Evaluation& e);

// The headline verdict from the means and the seed columns from each seed alone.
ClaimCheck judge(const Claim& claim, const Evaluation& on_means, const std::vector<Evaluation>& on_seeds);

// "3 of 6": how claims report a count.
inline std::string count_of(std::size_t k, std::size_t n) { return std::to_string(k) + " of " + std::to_string(n); }

// "1.23 ± 0.04" with several values, "1.23" with one, "–" with none.
std::string format_mean_sd(const MeanSd& m, int decimals);

// A share as a percentage: 0.25 -> "25.0 %" at one decimal; "–" when not finite.
std::string as_percent(double share, int decimals);

// A margin with three significant digits (of the larger of mean and sd).
std::string format_margin(const MeanSd& m);

// The table's preamble, saying what the verdicts and seed columns mean.
std::string claims_preamble();

}  // namespace safepath::study

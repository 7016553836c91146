#pragma once
// A claim of the paper set beside what a run found (docs/design.md §4.7 item 8), and
// the markdown + CSV tables the report embeds.
#include <cstddef>
#include <string>
#include <vector>

namespace safepath::study {

struct ClaimCheck {
  std::string id;       // "K1"
  std::string paper;    // what the paper says
  std::string found;    // what this run found
  std::string verdict;  // "holds", "does not hold", "not tested: ..."
};

// "3 of 6": how claims report a count.
inline std::string count_of(std::size_t k, std::size_t n) { return std::to_string(k) + " of " + std::to_string(n); }

// <tables_dir>/<stem>.md and <stem>.csv (claim, paper, found, verdict).
void write_claims(const std::string& tables_dir, const std::string& stem, const std::vector<ClaimCheck>& claims);

}  // namespace safepath::study

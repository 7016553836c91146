#pragma once
// Verdict robustness (docs/design.md §4.7): a claim judged again under other
// defensible readings of a threshold or term the paper leaves open (P1's 1 %
// slack, P4's "clearly", what "the Matérn kernels" are, ...), so a verdict that
// turns on the suite's own choice says so.
//
// Each study judges its claims under every reading with the same claim code as
// its claims table (the headline reading is that code's default argument) and
// writes tables/<study>_robustness.csv; the report gathers every such file.
#include <string>
#include <vector>

namespace safepath::study {

// One claim judged on the means over seeds under one reading.
struct ReadingVerdict {
  std::string claim;      // "P1"
  std::string reading;    // "slack 1 %"; no commas
  bool headline = false;  // the reading the claims table uses (one per claim)
  std::string verdict;    // as the claims table spells it (kHoldsAsStated, ..., "not tested: ...")
  std::string found;      // what the run found under this reading
};

// "1 %", "0.5 %": a fraction as the readings name it.
std::string percent_label(double fraction);

// The columns of a readings CSV: claim,reading,headline,verdict,found.
const std::vector<std::string>& robustness_columns();

// Throws core::InputError naming `where` unless every claim's rows are
// contiguous with exactly one headline row among them.
void check_readings(const std::vector<ReadingVerdict>& rows, const std::string& where);

// The rows of one such file (InputError naming the file and line otherwise).
std::vector<ReadingVerdict> read_robustness(const std::string& csv_path);

// One claim's rows: "robust: <verdict> under every reading" when they agree,
// else "depends on the reading: <verdict> under <readings>; <verdict> under
// <readings>", verdicts in order of first appearance, the headline reading
// marked "(headline)".
std::string robustness_summary(const std::vector<ReadingVerdict>& one_claim);

}  // namespace safepath::study

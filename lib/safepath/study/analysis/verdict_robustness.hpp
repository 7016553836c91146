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

// <tables_dir>/<study>_robustness.csv with the columns
// claim,reading,headline,verdict,found (headline 1 or 0; commas in cells become
// ';'), written atomically. Throws InputError unless every claim has exactly one
// headline row and its rows are contiguous.
void write_robustness(const std::string& tables_dir, const std::string& study, const std::vector<ReadingVerdict>& rows);

// The rows of one such file (InputError naming the file and line otherwise).
std::vector<ReadingVerdict> read_robustness(const std::string& csv_path);

// One claim's rows: "robust: <verdict> under every reading" when they agree,
// else "depends on the reading: <verdict> under <readings>; <verdict> under
// <readings>", verdicts in order of first appearance, the headline reading
// marked "(headline)".
std::string robustness_summary(const std::vector<ReadingVerdict>& one_claim);

// A table of `rows` (claim, reading, verdict, and what the run found, headed
// `found`) and one robustness_summary line per claim.
std::string readings_markdown(const std::vector<ReadingVerdict>& rows, const std::string& found);

// The verdicts over fields under every reading (field_verdicts.hpp):
// <tables_dir>/<stem>.csv, write_robustness's columns and checks, and
// <stem>.md, readings_markdown. Not named *_robustness.csv: the report's
// robustness table reads the claims on the means over seeds; this one goes
// with the verdicts over fields.
void write_field_readings(const std::string& tables_dir, const std::string& stem, const std::vector<ReadingVerdict>& rows);

// The report's "Verdict robustness" table and per-claim summary lines from every
// <tables_dir>/*_robustness.csv (files in name order, claims in file order);
// empty when there is none.
std::string robustness_markdown(const std::string& tables_dir);

}  // namespace safepath::study

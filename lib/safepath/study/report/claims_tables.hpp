#pragma once
// The claims' tables: each claim beside what a run found (claims.hpp), the
// verdicts over fields (field_verdicts.hpp) and under each reading
// (verdict_robustness.hpp), as the markdown and CSV files the report embeds.
#include <map>
#include <string>
#include <vector>

#include "safepath/study/analysis/claims.hpp"
#include "safepath/study/analysis/field_verdicts.hpp"
#include "safepath/study/analysis/verdict_robustness.hpp"

namespace safepath::study {

// <tables_dir>/<stem>.md and <stem>.csv
// (claim, paper, found, verdict, seeds_holding, exception, margin, sign_p).
void write_claims(const std::string& tables_dir, const std::string& stem, const std::vector<ClaimCheck>& claims);

// <tables_dir>/<stem>.md and .csv: each claim's verdict over fields with its
// rates, <stem>_outcomes.csv: every field's outcome, and <stem>_widths.csv:
// claim,kind,clusters,width, the claimed rate's interval width against the
// number of clusters (kind "resampled", interval_width_by_clusters) and as
// observed (kind "observed").
// `labels`: text shown after a claim's id in the markdown (e.g. that a
// claim about a mean curve is read field by field here by the suite's rule).
void write_field_verdicts(const std::string& tables_dir, const std::string& stem,
                          const std::vector<FieldOutcome>& outcomes, const std::vector<std::string>& sub_bin,
                          const std::map<std::string, std::string>& labels = {});

// <tables_dir>/<study>_robustness.csv with the columns
// claim,reading,headline,verdict,found (headline 1 or 0; commas in cells become
// ';'), written atomically. Throws InputError unless every claim has exactly one
// headline row and its rows are contiguous.
void write_robustness(const std::string& tables_dir, const std::string& study, const std::vector<ReadingVerdict>& rows);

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

#pragma once
// The paper's planning claims (docs/design.md §4.7 item 8, P1–P7) judged on a
// path study's rows: on the means over seeds (path_summary.hpp), on every
// seed alone, in every field and under each reading of their thresholds.
#include <vector>

#include "safepath/scenario/family.hpp"
#include "safepath/study/analysis/claims.hpp"
#include "safepath/study/analysis/field_verdicts.hpp"
#include "safepath/study/analysis/path_rows.hpp"
#include "safepath/study/analysis/verdict_robustness.hpp"

namespace safepath::study {

// The thresholds the suite chose where the paper gives none. Each sets its
// claim's headline reading (the claims table's); path_robustness() judges the
// claim again under the alternatives of docs/design.md §4.7.
inline constexpr double kP1Slack = 0.01;     // P1: "monotone" within 1 %
inline constexpr double kP4Clearly = 0.05;   // P4: "clearly" lower = at least 5 % lower
inline constexpr double kExecutedGap = 0.0;  // P5, P7: executed exceeds planned by more than this fraction

// P1–P7, each judged on the means over seeds and on every seed alone.
std::vector<ClaimCheck> check_path_claims(const std::vector<PathRow>& rows);

// P1–P7's rules in every field (study/analysis/field_verdicts.hpp): a family's
// realisation per seed, a fixed field over its seeds' mean. P3 covers the
// families only (a and b its exceptions), P4 the fields of family c only.
std::vector<FieldOutcome> path_field_outcomes(const std::vector<PathRow>& rows,
                                             scenario::FieldMode fields = scenario::FieldMode::Realisations);

// P5–P7 only (executed vs planned at α = 0.75), with the same seed statistics:
// for a sensitivity study, called once per setting on that setting's rows.
std::vector<ClaimCheck> check_executed_claims(const std::vector<PathRow>& rows);

// P1, P4, P5 and P7 on the means over seeds under each reading of their
// threshold, the headline reading among them (tables/path_robustness.csv);
// given `no_capture` (paths_no_capture.csv: each executed run again without
// the vessel's goal-capture manoeuvre), P5-P7 also read on those executed
// runs, beside P6's headline.
std::vector<ReadingVerdict> path_robustness(const std::vector<PathRow>& rows,
                                            const std::vector<PathRow>* no_capture = nullptr);

// The verdicts over fields (path_field_outcomes) of P1, P4, P5 and P7 under
// each reading path_robustness judges the means under, and, given
// `no_capture`, P5-P7 without the goal-capture manoeuvre beside P6's headline.
std::vector<ReadingVerdict> path_field_readings(const std::vector<PathRow>& rows, const std::vector<PathRow>* no_capture,
                                                scenario::FieldMode fields = scenario::FieldMode::Realisations);

// `rows` with each executed row replaced by the row of `executed` for the same
// scenario, planner, alpha and seed (kept where there is none).
std::vector<PathRow> with_executed(const std::vector<PathRow>& rows, const std::vector<PathRow>& executed);

}  // namespace safepath::study

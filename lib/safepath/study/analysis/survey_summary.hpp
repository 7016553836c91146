#pragma once
// What the online survey study found (docs/design.md §4.11), read from
// survey_study.csv so that the tables can be rewritten without rerunning.
//
// A strategy's *stop* is the first leg of its trace at which the stopping
// rule holds (for `persistence` legs in a row); the lawnmower does not stop
// (its stop is its last leg), and `lawnmower_stop` is the lawnmower's trace
// under the rule. The plan there is *good* if it is safe on the truth and
// within kRegretGoal of the oracle's cost; the goal of issue #33 is a good
// plan within kDistanceGoal of the full lawnmower's distance on at least
// kFieldGoal of the fields.
#include <cstdint>
#include <string>
#include <vector>

#include "safepath/core/math.hpp"
#include "safepath/online/stopping_rule.hpp"
#include "safepath/problem/truth_score.hpp"

namespace safepath::study {

using problem::kRegretGoal;  // the one definition of a good plan
inline constexpr double kDistanceGoal = 0.5;
inline constexpr double kFieldGoal = 0.8;

// One leg of one unit, as survey_study.csv holds it.
struct SurveyRow {
  std::string scenario, field, kernel, strategy, safety;
  std::uint64_t seed = 0;
  int legs = 0;
  double distance_m = 0, fraction = 0, rmse = 0;
  bool planned = false;
  double crossing_probability = 1, path_crossing_probability = 1, relative_spread = 1;
  double corridor_sensed = 0;  // share of the plan's corridor sensed (online/stopping_rule.hpp)
  double relative_regret = 0, unsafe_m = 0, margin_m = 0;
};
std::vector<SurveyRow> read_survey_rows(const std::string& csv);

// How a trace's stop is read: the rule, on the corridor's crossing (the
// headline) or the centre line's, held for `persistence` legs in a row.
struct StopReading {
  online::StoppingRule rule;
  int persistence = 1;
  bool centre_line = false;
};

// Safety first: 0 safe, 1 margin, 2 unsafe, 3 no plan.
int safety_tier(const SurveyRow& row);

// The index in `trace` (one unit's rows, by leg) of its stop, or -1 if the rule never holds.
int stop_index(const std::vector<SurveyRow>& trace, const StopReading& reading);
// A plan safe on the truth within kRegretGoal of the oracle.
bool good_plan(const SurveyRow& r);
// Safety first: -1 if a is the better outcome, 1 if b, 0 if equal (safe
// plans by relative regret, equal within 1e-9; then margin plans by their
// metres; then unsafe plans by theirs; then no plan).
int compare_outcomes(const SurveyRow& a, const SurveyRow& b);

// A paired comparison of `mine` with the comparator's row: Missing when there
// is none (the comparator had flown no leg by then), which the tables count
// apart; a missing result is never a win.
enum class PairOutcome { Better, Equal, Worse, Missing };
PairOutcome paired_outcome(const SurveyRow& mine, const SurveyRow* other);
// The state of `trace` once the survey has flown `distance_m`: its last row
// within that distance, or null (nothing flown yet: no plan).
const SurveyRow* at_distance(const std::vector<SurveyRow>& trace, double distance_m);

// Is the stated crossing probability calibrated? Plans binned by the
// posterior probability that they enter an obstacle within the dilation
// (crossing_probability), against the share that do enter the dilated truth's
// obstacles (margin_m > 0) and the share unsafe on the undilated truth.
// Rows without a plan or a stated probability (leg 0, the straight line) are
// left out. Bins: [0, 0.01), [0.01, 0.05), [0.05, 0.1), [0.1, 0.2), [0.2, 0.5), [0.5, 1].
struct CalibrationBin {
  double lo = 0, hi = 0;
  int n = 0, entered = 0, unsafe = 0;
  double mean_stated = kNaN;  // the mean stated probability in the bin
};
std::vector<CalibrationBin> calibration(const std::vector<const SurveyRow*>& rows);

struct SurveySummaryOptions {
  online::StoppingRule rule;  // the headline rule; the sensitivity table varies it
};

}  // namespace safepath::study

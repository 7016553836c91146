#include "safepath/study/analysis/survey_summary.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

#include "safepath/core/atomic_file.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"
#include "safepath/core/math.hpp"
#include "safepath/core/text.hpp"
#include "safepath/online/strategy.hpp"
#include "safepath/plan/risk.hpp"
#include "safepath/problem/truth_score.hpp"
#include "safepath/scenario/family.hpp"
#include "safepath/scenario/generator.hpp"
#include "safepath/study/analysis/claims.hpp"
#include "safepath/study/analysis/field_verdicts.hpp"
#include "safepath/study/analysis/path_queries.hpp"
#include "safepath/study/analysis/stats.hpp"
#include "safepath/study/schema/survey_study.hpp"

namespace safepath::study {

std::vector<SurveyRow> read_survey_rows(const std::string& csv) {
  namespace col = schema::survey_study;
  const io::SchemaTable t = io::read_schema_csv(csv, col::schema());
  std::vector<SurveyRow> out;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto number = [&](col::Column c) { return t.number(i, c); };
    SurveyRow r;
    r.scenario = t.text(i, col::scenario), r.field = t.text(i, col::field), r.kernel = t.text(i, col::kernel);
    r.strategy = t.text(i, col::strategy), r.safety = t.text(i, col::safety);
    r.seed = static_cast<std::uint64_t>(number(col::seed));
    r.legs = static_cast<int>(number(col::legs));
    r.distance_m = number(col::distance_m);
    r.fraction = number(col::fraction_of_lawnmower);
    r.rmse = number(col::rmse);
    r.planned = t.text(i, col::planned) == "1";
    r.crossing_probability = number(col::crossing_probability);
    r.path_crossing_probability = number(col::path_crossing_probability);
    r.relative_spread = number(col::relative_spread);
    r.relative_regret = number(col::relative_regret);
    r.unsafe_m = number(col::unsafe_m);
    r.margin_m = number(col::margin_m);
    r.corridor_sensed = number(col::corridor_sensed);
    out.push_back(r);
  }
  return out;
}

int stop_index(const std::vector<SurveyRow>& trace, const StopReading& reading) {
  int run = 0;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const SurveyRow& r = trace[i];
    const double cp = reading.centre_line ? r.path_crossing_probability : r.crossing_probability;
    run = r.planned && online::rule_met(reading.rule, cp, r.relative_spread, r.corridor_sensed) ? run + 1 : 0;
    if (run >= std::max(1, reading.persistence)) return static_cast<int>(i);
  }
  return -1;
}

bool good_plan(const SurveyRow& r) { return problem::is_good(r.safety, r.relative_regret); }

int safety_tier(const SurveyRow& r) {
  if (r.safety == "safe") return 0;
  if (r.safety == "margin") return 1;
  if (r.safety == "unsafe") return 2;
  return 3;
}

int compare_outcomes(const SurveyRow& a, const SurveyRow& b) {
  const auto tier = safety_tier;
  const auto measure = [](const SurveyRow& r) {
    return r.safety == "safe" ? r.relative_regret : r.safety == "margin" ? r.margin_m : r.unsafe_m;
  };
  const int ta = tier(a), tb = tier(b);
  if (ta != tb) return ta < tb ? -1 : 1;
  if (ta == 3) return 0;
  const double ma = measure(a), mb = measure(b);
  if (std::fabs(ma - mb) <= 1e-9 * std::max({1.0, std::fabs(ma), std::fabs(mb)})) return 0;
  return ma < mb ? -1 : 1;
}

PairOutcome paired_outcome(const SurveyRow& mine, const SurveyRow* other) {
  if (other == nullptr) return PairOutcome::Missing;
  const int c = compare_outcomes(mine, *other);
  return c < 0 ? PairOutcome::Better : c > 0 ? PairOutcome::Worse : PairOutcome::Equal;
}

const SurveyRow* at_distance(const std::vector<SurveyRow>& trace, double distance_m) {
  const SurveyRow* out = nullptr;
  for (const auto& r : trace)
    if (r.distance_m <= distance_m + 1e-9) out = &r;
  return out;
}

std::vector<CalibrationBin> calibration(const std::vector<const SurveyRow*>& rows) {
  const double edges[] = {0, 0.01, 0.05, 0.1, 0.2, 0.5, 1};
  std::vector<CalibrationBin> bins;
  for (std::size_t i = 0; i + 1 < std::size(edges); ++i) bins.push_back({edges[i], edges[i + 1]});
  std::vector<double> sums(bins.size(), 0.0);
  for (const SurveyRow* r : rows) {
    const double p = r->crossing_probability;
    if (!r->planned || !std::isfinite(p)) continue;
    std::size_t b = 0;
    while (b + 1 < bins.size() && p >= bins[b].hi) ++b;
    CalibrationBin& bin = bins[b];
    ++bin.n, sums[b] += p;
    bin.entered += r->margin_m > 0, bin.unsafe += r->unsafe_m > 0;
  }
  for (std::size_t b = 0; b < bins.size(); ++b)
    if (bins[b].n) bins[b].mean_stated = sums[b] / bins[b].n;
  return bins;
}

}  // namespace safepath::study

#pragma once
// The online survey study (docs/design.md §4.11, beyond the paper): per field
// (each family's realisation per seed, each fixed field once), kernel and
// survey strategy, an online survey's trace: after every leg the survey
// distance, the stopping rule's statistics and the A* plan on the GP's mean
// scored on the truth, safety first, against the oracle (A* on the truth).
// Each strategy is flown past its stop, to a budget, so that one run gives
// both where it stops (the first leg at which the rule holds: the same as a
// run that obeys the rule, tested) and its whole curve of regret against
// distance; every other stopping rule is read from the same traces.
#include <cstdint>
#include <string>
#include <vector>

#include "safepath/core/settings.hpp"
#include "safepath/core/sweep.hpp"
#include "safepath/online/stopping_rule.hpp"
#include "safepath/online/strategy.hpp"
#include "safepath/plan/risk.hpp"
#include "safepath/scenario/family.hpp"
#include "safepath/scenario/scenario.hpp"
#include "safepath/survey/survey_config.hpp"
#include "safepath/study/paper.hpp"
#include "safepath/study/run/study_options.hpp"

namespace safepath::study {

struct SurveyStudyConfig {
  std::vector<std::string> scenarios = paper::names(paper::kScenarios);
  std::string scenario_dir = scenario::default_scenario_dir();
  std::vector<std::string> kernels{"matern3"};
  // lawnmower_stop flies the lawnmower's legs, so the summary reads it from
  // the lawnmower's trace; name it here to run it on its own.
  std::vector<std::string> strategies{"lawnmower", "variance", "path_aware"};
  std::vector<std::uint64_t> seeds{1};
  scenario::FieldMode fields = scenario::FieldMode::Realisations;
  survey::SurveyConfig survey;
  online::StoppingRule rule;
  int draws = 256;
  // Strategies other than the lawnmower fly to this share of the full
  // lawnmower's survey distance (the lawnmower flies all its legs).
  double budget_fraction = 0.5;
  // The quantile factors of the risk-aware plans at the stop and the end
  // (survey_risk.csv; 0, the plan on the mean, is always written too).
  std::vector<double> kappas{plan::kRiskKappa, 1.0, 3.0};
  std::string out_dir = "reports/data";
  int jobs = 1;
  int gp_threads = 0;  // OpenBLAS threads per unit (0: cores / jobs)
  core::Sweep sweep;     // every unit, one shard, or a merge of saved units (core/sweep.hpp)
};

template <class V, class S>
core::if_settings<S, SurveyStudyConfig> describe(V& v, S& c) {
  describe_study_common(v, c);
  v.unit("kernels", c.kernels, "kernels");
  v.unit("strategies", c.strategies, "survey strategies");
  v.group("survey", c.survey);
  v.group("rule", c.rule);
  v.setting("draws", c.draws, "posterior draws of the path's cost");
  v.setting("budget_fraction", c.budget_fraction, "survey budget as a share of the full lawnmower");
  v.setting("kappas", c.kappas, "risk-aware plans' quantile factors");
}

// The full lawnmower's survey distance over `extent` launched at `launch`:
// its legs and the transits to and between them.
double full_lawnmower_distance(const field::Field& extent, const survey::SurveyConfig& config,
                               const field::Point& launch);

// Writes out_dir/survey_study.csv (every leg of every unit, from leg 0: the
// plan on the GP before any data, the rule not read; and the straight
// baseline's row per field and kernel), survey_tracks.csv
// (every leg flown), survey_plans.csv (the plans at the headline stop and at
// the end), survey_risk.csv (the risk-aware plans there) and units/survey/
// (resume state). Returns the number of units
// computed (not resumed). A shard computes its units and writes no CSV; a
// merge computes nothing and fails, naming the unit, unless all are saved.
int run_survey_study(const SurveyStudyConfig& config);

// One unit's lines in each of the study's five CSVs, without their headers
// (study/schema/survey_study.hpp): what run_survey_study saves per unit.
struct SurveyUnitRows {
  std::string study, tracks, plans, risk, timing;
};

// One unit of the study: the trace of the strategy registered as
// `strategy_name` or, given `strategy`, of that object under that name (one
// outside the registry, e.g. written in Python) on `field` (seed `seed`'s)
// with `kernel` (a canonical name, gp::kernel_info(spec).name); "straight"
// gives the baseline's row. The name also sets the budget (the lawnmowers fly
// all their legs). Only config's survey, rule, draws, budget, kappas and
// field mode are read, unchecked (run_survey_study checks them).
SurveyUnitRows survey_unit_rows(const scenario::Scenario& field, std::uint64_t seed, const std::string& kernel,
                                const std::string& strategy_name, online::SurveyStrategy* strategy,
                                const SurveyStudyConfig& config);

// The units' keys in the study's fixed order (shard i/N runs every N-th from i).
std::vector<std::string> survey_study_units(const SurveyStudyConfig& config);

}  // namespace safepath::study

#pragma once
// One online survey (docs/design.md §4.11): the strategy picks a leg, the AUV
// flies it, the GP is updated on everything seen, A* plans on the GP's mean
// (alpha = 0.75, dilated 5 m, obstacles above 0.9, as the path study), and
// the plan's posterior decides whether the safe path is known. The run never
// reads the truth except through the sonar.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "safepath/core/settings.hpp"
#include "safepath/field/field.hpp"
#include "safepath/gp/fit/refit_schedule.hpp"
#include "safepath/gp/fit/survey_model.hpp"
#include "safepath/online/belief.hpp"
#include "safepath/online/path_posterior.hpp"
#include "safepath/online/stopping_rule.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/path.hpp"
#include "safepath/survey/online_survey.hpp"

namespace safepath::online {

// A lawnmower leg of the paper's 256 m field, m.
inline constexpr double kPaperLegM = 256.0;

struct OnlineOptions {
  std::string strategy = "path_aware";
  std::string kernel = "matern3";
  survey::SurveyConfig survey;  // its seed is the run's (sensor noise)
  gp::SurveyModelOptions gp;        // its seed is set to the run's (refit halves)
  // The cost A* plans for, its obstacles, and what the plan's posterior is
  // of (the cost, the crossings, the corridor): one struct for all three.
  plan::CostSettings planning;
  PosteriorOptions posterior;  // draws, spacing, reach; its seed is derived per leg from the run's
  StoppingRule rule;
  // Obey the rule when the strategy says it stops (StrategyInfo::stops); false
  // records the rule's statistics at every leg but flies on (the study's traces).
  bool stop_at_rule = true;
  double budget_m = 0.0;  // > 0: stop once the survey has flown this far (the last leg cut to fit)
  // Hyperparameters are re-estimated after the first leg and then whenever
  // the survey has flown this far since the last estimate: the distance of
  // the paper's schedule (gp::EveryFourthTurn) on the paper's 256 m field,
  // whose lawnmower legs are 256 m, since online legs are shorter and more
  // numerous than turns.
  double refit_every_m = gp::EveryFourthTurn::kTurns * kPaperLegM;
  std::uint64_t seed = 1;
};

template <class V, class S>
core::if_settings<S, OnlineOptions> describe(V& v, S& c) {
  v.unit("strategy", c.strategy, "the unit's strategy");
  v.unit("kernel", c.kernel, "the unit's kernel");
  v.group("survey", c.survey);
  v.group("gp", c.gp);
  v.group("planning", c.planning);
  v.group("posterior", c.posterior);
  v.group("rule", c.rule);
  v.setting("stop_at_rule", c.stop_at_rule, "obey the rule when the strategy stops");
  v.setting("budget_m", c.budget_m, "survey distance budget, m (0: none)");
  v.setting("refit_every_m", c.refit_every_m, "re-estimation distance, m");
  v.unit("seed", c.seed, "the run's seed");
}

// After each leg (and, for a belief ready before any data, before the first: legs = 0).
struct OnlineStep {
  int legs = 0;
  double distance_m = 0.0, transit_m = 0.0;
  bool planned = false;         // A* found a path on the GP's mean
  plan::Path path;              // that path
  // The plan's posterior (path_posterior.hpp; all 1 without a plan).
  double crossing_probability = 1.0, path_crossing_probability = 1.0, relative_spread = 1.0;
  double corridor_sensed = 0.0;  // share of the plan's corridor sensed (stopping_rule.hpp)
  bool refitted = false;
  bool rule_met = false;
  double seconds = 0.0;         // this step's GP update, plan and posterior
};

struct OnlineRun {
  std::vector<OnlineStep> steps;
  std::vector<survey::Leg> legs;
  std::string end;  // "rule", "budget" or "exhausted" (the strategy had no leg left)
};

// `on_step` sees each step with the GP's predicted mean on the truth's grid
// (unclamped) and the survey so far, e.g. to score the plan on the truth.
using StepObserver = std::function<void(const OnlineStep&, const field::Field& predicted, const survey::OnlineSurvey&)>;

// The GpBelief a run of `options` holds when none is given: its kernel, GP
// options and refit distance, the GP seeded by the run's seed.
std::unique_ptr<GpBelief> gp_belief(const OnlineOptions& options);

class SurveyStrategy;

// Launches at the scenario's start. The belief is a GpBelief of the
// options' kernel unless one is given (it must outlive the call). Throws
// core::InputError for an unknown strategy or kernel, a bad rule or a negative budget.
OnlineRun run_online_survey(const field::Field& truth, const plan::Pose& start, const plan::Pose& goal,
                            const OnlineOptions& options, const StepObserver& on_step = {},
                            FieldBelief* belief = nullptr);

// The same run with the strategy given rather than named (options.strategy is
// not read), for one outside the registry, e.g. written in Python; `stops` is
// what StrategyInfo::stops would say: whether it obeys the rule.
OnlineRun run_online_survey(const field::Field& truth, const plan::Pose& start, const plan::Pose& goal,
                            const OnlineOptions& options, SurveyStrategy& strategy, bool stops,
                            const StepObserver& on_step = {}, FieldBelief* belief = nullptr);

}  // namespace safepath::online

#include "safepath/online/online_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "safepath/core/error.hpp"
#include "safepath/core/seeds.hpp"
#include "safepath/online/strategy.hpp"
#include "safepath/plan/astar.hpp"
#include "safepath/plan/cost_field.hpp"

namespace safepath::online {

namespace {

// A* on the model's mean, as the planners take a field (plan::cost_field_from_mean).
bool plan_on(const field::Field& mean, const plan::Pose& start, const plan::Pose& goal, const OnlineOptions& o,
             plan::Path& path) {
  const plan::CostField cost = plan::cost_field_from_mean(mean, o.planning);
  try {
    const plan::PlanResult r = plan::plan_astar(cost, start, goal, {o.planning.alpha, 8});
    if (r.status != plan::PlanStatus::Solved) return false;
    path = r.path;
    return true;
  } catch (const core::InputError&) {
    return false;  // the model puts the start or goal in an obstacle
  }
}

// `leg` shortened so that its transit and length fit in `left` metres, or none.
std::optional<survey::Leg> within(const survey::Leg& leg, const field::Point& at, double left) {
  const double transit = std::hypot(leg.from.x - at.x, leg.from.y - at.y);
  if (transit + leg.length() <= left) return leg;
  const double keep = left - transit;
  if (!(keep > 0)) return std::nullopt;
  const double t = keep / leg.length();
  return survey::Leg{leg.from, {leg.from.x + t * (leg.to.x - leg.from.x), leg.from.y + t * (leg.to.y - leg.from.y)}};
}

}  // namespace

std::unique_ptr<GpBelief> gp_belief(const OnlineOptions& o) {
  gp::SurveyModelOptions go = o.gp;
  go.seed = o.seed;
  return std::make_unique<GpBelief>(o.kernel, go, o.refit_every_m);
}

OnlineRun run_online_survey(const field::Field& truth, const plan::Pose& start, const plan::Pose& goal,
                            const OnlineOptions& o, const StepObserver& on_step, FieldBelief* given) {
  const bool stops = strategy_info(o.strategy).stops;
  const std::unique_ptr<SurveyStrategy> strategy = make_strategy(o.strategy);
  return run_online_survey(truth, start, goal, o, *strategy, stops, on_step, given);
}

OnlineRun run_online_survey(const field::Field& truth, const plan::Pose& start, const plan::Pose& goal,
                            const OnlineOptions& o, SurveyStrategy& strategy, bool stops, const StepObserver& on_step,
                            FieldBelief* given) {
  check_rule(o.rule);
  if (!(o.budget_m >= 0) || !std::isfinite(o.budget_m))
    throw core::InputError("--budget-m", std::to_string(o.budget_m), "a survey distance >= 0 (0: none)");
  survey::SurveyConfig sc = o.survey;
  sc.seed = o.seed;
  std::unique_ptr<FieldBelief> own;
  if (!given) own = gp_belief(o);
  FieldBelief& belief = given ? *given : *own;
  survey::OnlineSurvey survey(truth, sc, start.position());
  const CandidateSet candidates(survey.extent(), sc);

  OnlineRun run;
  plan::Path path;
  PathPosterior posterior;
  // Before any data the belief's mean is taken as 0 on the field's grid.
  field::Field mean = survey.extent();
  SurveyView view{survey, candidates, belief, &mean, nullptr, nullptr, o.rule, o.planning, o.posterior};
  // Plans on the belief and reads the plan's posterior: one step of the trace.
  const auto assess = [&](bool refitted, std::chrono::steady_clock::time_point t0) {
    mean = belief.mean(survey.extent());
    OnlineStep step;
    step.legs = survey.legs_flown();
    step.distance_m = survey.distance_m();
    step.transit_m = survey.transit_m();
    step.refitted = refitted;
    step.planned = plan_on(mean, start, goal, o, path);
    view.path = step.planned ? &path : nullptr;
    view.plan = nullptr;
    if (step.planned) {
      PosteriorOptions po = o.posterior;
      po.seed = seeds::posterior_draws(o.seed, step.legs);
      posterior = belief.posterior(path, survey.extent(), o.planning, po);
      view.plan = &posterior;
      step.path = path;
      step.crossing_probability = posterior.crossing_probability;
      step.path_crossing_probability = posterior.path_crossing_probability;
      step.relative_spread = posterior.relative_spread();
      step.corridor_sensed = corridor_sensed(path, survey.coverage(), o.planning.dilation_m);
      step.rule_met = rule_met(o.rule, posterior, step.corridor_sensed);
    }
    step.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    run.steps.push_back(step);
    if (on_step) on_step(step, mean, survey);
    return o.stop_at_rule && stops && step.rule_met;
  };
  if (belief.ready()) {
    if (assess(false, std::chrono::steady_clock::now())) {
      run.end = "rule";
      return run;
    }
  } else {
    // No data yet: the plan on an empty field steers the first choice.
    plan_on(survey.extent(), start, goal, o, path);
    view.path = path.empty() ? nullptr : &path;
  }
  for (;;) {
    std::optional<survey::Leg> leg = strategy.next_leg(view);
    if (!leg) {
      run.end = "exhausted";
      break;
    }
    if (o.budget_m > 0) {
      leg = within(*leg, survey.position(), o.budget_m - survey.distance_m());
      if (!leg) {
        run.end = "budget";
        break;
      }
    }
    survey.fly(*leg);
    run.legs.push_back(*leg);
    const auto t0 = std::chrono::steady_clock::now();
    const bool refitted = belief.update(survey);
    if (assess(refitted, t0)) {
      run.end = "rule";
      break;
    }
    if (o.budget_m > 0 && survey.distance_m() >= o.budget_m - 1e-9) {
      run.end = "budget";
      break;
    }
  }
  return run;
}

}  // namespace safepath::online

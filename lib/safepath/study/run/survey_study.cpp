#include "safepath/study/run/survey_study.hpp"
#include "safepath/study/run/unit_keys.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <memory>
#include <sstream>

#include "safepath/gp/fit/hyper_fit.hpp"
#include "safepath/gp/fit/refit_memo.hpp"
#include "safepath/gp/parallel.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"
#include "safepath/core/math.hpp"
#include "safepath/core/progress.hpp"
#include "safepath/core/unit_runner.hpp"
#include "safepath/core/unit_store.hpp"
#include "safepath/online/online_run.hpp"
#include "safepath/online/strategy.hpp"
#include "safepath/plan/astar.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/risk.hpp"
#include "safepath/problem/queries.hpp"
#include "safepath/study/run/kernel_regret.hpp"
#include "safepath/study/run/study_fields.hpp"
#include "safepath/gp/fit/surveyed_gp.hpp"
#include "safepath/study/schema/survey_study.hpp"
#include "safepath/survey/lawnmower.hpp"

namespace safepath::study {

namespace {


struct Unit {
  const scenario::Scenario* field;
  std::uint64_t seed;
  std::string kernel, strategy, key;
};

void check_config(const SurveyStudyConfig& c) {
  for (const auto& s : c.strategies)
    if (s != schema::survey_study::kStraight) online::strategy_info(s);
  for (const auto& k : c.kernels) gp::kernel_info(k, "--kernels");
  online::check_rule(c.rule);
  plan::check_kappas(c.kappas, "--kappas");
  if (!(c.budget_fraction > 0 && c.budget_fraction <= 1))
    throw core::InputError("--budget-fraction", io::format_number(c.budget_fraction),
                         "a share of the full lawnmower's distance in (0, 1]");
  if (c.draws < 2) throw core::InputError("--draws", std::to_string(c.draws), "a whole number >= 2");
}

}  // namespace

SurveyUnitRows survey_unit_rows(const scenario::Scenario& s, std::uint64_t seed, const std::string& kernel,
                                const std::string& strategy_name, online::SurveyStrategy* strategy,
                                const SurveyStudyConfig& cfg) {
  const plan::Pose start = s.start, goal = s.goal;
  online::OnlineOptions o;
  o.strategy = strategy_name;
  o.kernel = kernel;
  o.survey = cfg.survey;
  o.rule = cfg.rule;
  o.posterior.draws = cfg.draws;
  o.stop_at_rule = false;
  o.seed = seed;
  const double full = full_lawnmower_distance(s.truth, cfg.survey, start.position());
  if (strategy_name != "lawnmower" && strategy_name != "lawnmower_stop") o.budget_m = cfg.budget_fraction * full;
  const plan::CostField truth_cost = plan::cost_field(s.truth, o.planning);
  const plan::AStarOptions astar{o.planning.alpha, 8};
  // The unit's cells that begin every row of its four CSVs (study/schema/survey_study.hpp).
  const std::vector<std::string> key{s.id, scenario::field_label(s.id, seed, cfg.fields), std::to_string(seed), kernel,
                                     strategy_name};
  const auto with_key = [&](std::initializer_list<std::string> rest) {
    std::vector<std::string> cells = key;
    cells.insert(cells.end(), rest);
    return cells;
  };
  std::ostringstream rows, plans, timing, risk;
  plan::Path final_path;
  field::Field final_mean;  // the belief's mean at the last step, for the risk-aware plans there
  bool stop_saved = false;
  const auto save_plan = [&](const char* which, int legs, const plan::Path& path) {
    for (std::size_t i = 0; i < path.size(); ++i)
      plans << schema::survey_plans::schema().line(with_key({which, std::to_string(legs), std::to_string(i),
                                                             io::format_number(path[i].x),
                                                             io::format_number(path[i].y)}));
  };
  if (strategy_name == schema::survey_study::kStraight) {
    // The start-goal line, no survey and no model, rated as the field's query
    // 0 is (problem/queries.hpp): the polyline form against the oracle's path
    // in that form.
    const problem::Difficulty d = problem::rate_query(s, truth_cost, {0, start, goal}, o.planning.alpha);
    const plan::Path line{start.position(), goal.position()};
    const problem::TruthScore score = problem::score_on_truth(line, s.truth, truth_cost, d.straight_cost);
    std::vector<std::string> cells = with_key({"0"});
    for (double v : {0.0, 0.0, 0.0, kNaN}) cells.push_back(io::format_number(v));
    cells.insert(cells.end(), {"1", "nan", "nan", "nan", "0", score.safety});
    for (double v : {d.straight_cost, d.oracle_cost, d.straight_relative_regret, score.unsafe_m, score.margin_m, kNaN})
      cells.push_back(io::format_number(v));
    SurveyUnitRows out;  // one row, no track, plans or risk-aware plans
    out.study = schema::survey_study::schema().line(cells);
    return out;
  }
  // The oracle the strategies' plans are held to (A*'s own cost); the straight row has its own.
  double oracle = kNaN;
  try {
    const plan::PlanResult r = plan::plan_astar(truth_cost, start, goal, astar);
    if (r.status == plan::PlanStatus::Solved) oracle = plan::astar_path_cost(truth_cost, r.path, astar);
  } catch (const core::InputError&) {
    // the truth blocks the start or goal: no oracle, no regret
  }
  // A plan (or none) scored on the truth: safety, cost, relative regret, unsafe_m, margin_m.
  struct Scored {
    std::string safety = "unsolved";
    double cost = kNaN, regret = kNaN, unsafe = kNaN, margin = kNaN;
  };
  const auto scored = [&](const plan::Path* path) {
    Scored out;
    if (path) {
      out.cost = plan::astar_path_cost(truth_cost, *path, astar);
      const problem::TruthScore score = problem::score_on_truth(*path, s.truth, truth_cost, out.cost);
      out.safety = score.safety, out.unsafe = score.unsafe_m, out.margin = score.margin_m;
    }
    if (!std::isfinite(oracle)) out.safety = "no_oracle";
    out.regret = std::isfinite(oracle) ? (out.cost - oracle) / oracle : kNaN;
    return out;
  };
  const std::unique_ptr<online::GpBelief> belief = online::gp_belief(o);
  // The risk-aware plans (and kappa 0, the mean's) on the belief's `mean` as it stands after `legs` legs.
  const auto risk_rows = [&](const char* which, int legs, double distance, const field::Field& mean) {
    const field::Field sd = belief->sd(mean);
    for (double kappa : plan::kappas_with_mean(cfg.kappas)) {
      const plan::CostField cost = plan::cost_field(plan::upper_quantile(mean, sd, kappa), o.planning);
      plan::Path path;
      bool planned = false;
      try {
        const plan::PlanResult r = plan::plan_astar(cost, start, goal, astar);
        planned = r.status == plan::PlanStatus::Solved;
        path = r.path;
      } catch (const core::InputError&) {
        // the quantile puts the start or goal in an obstacle: no plan
      }
      const Scored sc = scored(planned ? &path : nullptr);
      std::vector<std::string> cells = with_key({which, std::to_string(legs), io::format_number(distance),
                                                 io::format_number(kappa), planned ? "1" : "0", sc.safety});
      for (double v : {sc.cost, oracle, sc.regret, sc.unsafe, sc.margin}) cells.push_back(io::format_number(v));
      risk << schema::survey_risk::schema().line(cells);
    }
  };
  const auto on_step = [&](const online::OnlineStep& step, const field::Field& predicted, const survey::OnlineSurvey&) {
    const Scored sc = scored(step.planned ? &step.path : nullptr);
    const std::string& safety = sc.safety;
    const double cost = sc.cost, regret = sc.regret, unsafe = sc.unsafe, margin = sc.margin;
    const double rmse = gp::field_rmse(
        Eigen::Map<const Eigen::VectorXd>(predicted.values().data(), static_cast<Eigen::Index>(predicted.size())),
        s.truth);
    std::vector<std::string> cells = with_key({std::to_string(step.legs)});
    for (double v : {step.distance_m, step.transit_m, step.distance_m / full, rmse}) cells.push_back(io::format_number(v));
    cells.insert(cells.end(), {step.planned ? "1" : "0", io::format_number(step.crossing_probability),
                               io::format_number(step.path_crossing_probability),
                               io::format_number(step.relative_spread), step.rule_met ? "1" : "0", safety});
    for (double v : {cost, oracle, regret, unsafe, margin, step.corridor_sensed}) cells.push_back(io::format_number(v));
    rows << schema::survey_study::schema().line(cells);
    // Wall time: apart, so the rows stay byte-identical.
    timing << schema::survey_study_timing::schema().line(
        with_key({std::to_string(step.legs), io::format_number(step.seconds)}));
    // The plans the figures draw: at the headline rule's first hold, and the last.
    if (step.rule_met && !stop_saved) {
      save_plan("stop", step.legs, step.path), stop_saved = true;
      risk_rows("stop", step.legs, step.distance_m, predicted);
    }
    final_path = step.path;
    final_mean = predicted;
  };
  {
    // Leg 0: the plan on the GP before any data, whose mean is 0 everywhere
    // (every cell free, the shortest grid path); the rule is not read without
    // data, so no strategy stops here.
    online::OnlineStep step;
    const plan::PlanResult r =
        problem::prior_plan(s.truth, start, goal, o.planning.alpha, o.planning.dilation_m, o.planning.obstacle_threshold);
    step.planned = r.status == plan::PlanStatus::Solved;
    step.path = r.path;
    step.crossing_probability = step.path_crossing_probability = step.relative_spread = kNaN;
    const survey::OnlineSurvey none(s.truth, cfg.survey, start.position());
    on_step(step, none.extent(), none);  // the prior's mean: 0 on the field's grid
    final_path.clear();
  }
  // Every trace flies past its stop (stop_at_rule is off), so whether a
  // given strategy obeys the rule is not read.
  const online::OnlineRun run =
      strategy ? online::run_online_survey(s.truth, start, goal, o, *strategy, false, on_step, belief.get())
               : online::run_online_survey(s.truth, start, goal, o, on_step, belief.get());
  std::ostringstream track;
  for (std::size_t i = 0; i < run.legs.size(); ++i) {
    const survey::Leg& l = run.legs[i];
    track << schema::survey_tracks::schema().line(with_key({std::to_string(i + 1), io::format_number(l.from.x),
                                                             io::format_number(l.from.y), io::format_number(l.to.x),
                                                             io::format_number(l.to.y), run.end}));
  }
  if (!run.steps.empty()) {
    save_plan("final", run.steps.back().legs, final_path);
    // The run ends on a step (an update is always followed by one), so the
    // belief's sd is that step's, beside its mean.
    risk_rows("final", run.steps.back().legs, run.steps.back().distance_m, final_mean);
  }
  return {rows.str(), track.str(), plans.str(), risk.str(), timing.str()};
}

double full_lawnmower_distance(const field::Field& extent, const survey::SurveyConfig& config,
                               const field::Point& launch) {
  const survey::LawnmowerSurvey lawnmower(extent, config);
  double d = 0;
  field::Point at = launch;
  for (int k = 0; k < lawnmower.num_legs(); ++k) {
    const survey::Leg leg = lawnmower.leg(k);
    d += std::hypot(leg.from.x - at.x, leg.from.y - at.y) + leg.length();
    at = leg.to;
  }
  return d;
}

namespace {

// The unit's rows into the unit store, a file per CSV.
void run_unit(const Unit& u, const SurveyStudyConfig& cfg, const core::UnitStore& store) {
  const SurveyUnitRows rows = survey_unit_rows(*u.field, u.seed, u.kernel, u.strategy, nullptr, cfg);
  store.save(u.key + "_track", rows.tracks);
  store.save(u.key + "_risk", rows.risk);
  store.save(u.key + "_plans", rows.plans);
  store.save(u.key + "_timing", rows.timing);
  store.save(u.key, rows.study);
}

std::vector<Unit> study_units(const SurveyStudyConfig& cfg, const std::vector<std::vector<scenario::Scenario>>& fields) {
  std::vector<Unit> units;
  for (std::size_t si = 0; si < fields.size(); ++si)
    for (std::size_t j = 0; j < cfg.seeds.size(); ++j) {
      const scenario::Scenario& s = fields[si][j];
      // A fixed field is one field whatever the seed: its seeds would change
      // only the sensor noise, which measures determinism, not generality.
      if (j > 0 && scenario::field_label(s.id, cfg.seeds[j], cfg.fields) == scenario::field_label(s.id, cfg.seeds[0], cfg.fields))
        continue;
      for (const auto& k : cfg.kernels) {
        const std::string kernel = gp::kernel_info(k).name;
        std::vector<std::string> strategies = cfg.strategies;
        if (std::find(strategies.begin(), strategies.end(), schema::survey_study::kStraight) == strategies.end())
          strategies.push_back(schema::survey_study::kStraight);  // the baseline beside every strategy
        for (const auto& st : strategies)
          units.push_back({&s, cfg.seeds[j], kernel, st,
                           "survey_" + s.id + "_seed" + std::to_string(cfg.seeds[j]) + "_" + kernel + "_" + st + "_" +
                               s.truth.content_hash()});
      }
    }
  return units;
}

}  // namespace

std::vector<std::string> survey_study_units(const SurveyStudyConfig& cfg) {
  check_config(cfg);
  const auto fields = load_study_fields(cfg.scenarios, cfg.seeds, cfg.scenario_dir, [](std::size_t) { return true; },
                                        cfg.fields, true);
  std::vector<std::string> keys;
  for (const Unit& u : study_units(cfg, fields)) keys.push_back(u.key);
  return keys;
}

int run_survey_study(const SurveyStudyConfig& cfg) {
  check_config(cfg);
  const auto fields = load_study_fields(cfg.scenarios, cfg.seeds, cfg.scenario_dir, [](std::size_t) { return true; },
                                        cfg.fields, true);
  const std::vector<Unit> units = study_units(cfg, fields);
  core::check_shard_count(cfg.sweep, units.size());
  const core::UnitStore store(cfg.out_dir + "/units/survey", survey_units_key(cfg));
  gp::share_cores(cfg.jobs, cfg.gp_threads);
  std::vector<std::string> keys, tracks, plan_keys, timing_keys, risk_keys, every_file;
  for (const auto& u : units) {
    keys.push_back(u.key), tracks.push_back(u.key + "_track"), plan_keys.push_back(u.key + "_plans");
    timing_keys.push_back(u.key + "_timing"), risk_keys.push_back(u.key + "_risk");
    every_file.insert(every_file.end(), {u.key, u.key + "_track", u.key + "_plans", u.key + "_timing", u.key + "_risk"});
  }
  if (cfg.sweep.merge_only) core::require_units(store, every_file);
  std::vector<const Unit*> mine;
  for (std::size_t i = 0; i < units.size(); ++i)
    if (cfg.sweep.runs(static_cast<int>(i))) mine.push_back(&units[i]);
  const auto unit = [&](int i) -> const Unit& { return *mine[static_cast<std::size_t>(i)]; };
  const int computed = core::run_units(
      {"survey_study", static_cast<int>(mine.size()), cfg.jobs,
       [&](int i) {
         return scenario::field_label(unit(i).field->id, unit(i).seed, cfg.fields) + "/" + unit(i).kernel + "/" +
                unit(i).strategy;
       },
       [&](int i) {
         const std::string& key = unit(i).key;
         return store.done(key) && store.done(key + "_track") && store.done(key + "_plans") &&
                store.done(key + "_timing") && store.done(key + "_risk");
       },
       [&](int i, core::Progress&) { run_unit(unit(i), cfg, store); }});
  gp::set_threads(0);
  if (!cfg.sweep.assembles()) return computed;
  store.assemble(cfg.out_dir + "/survey_study.csv", schema::survey_study::schema().header(), keys);
  store.assemble(cfg.out_dir + "/survey_tracks.csv", schema::survey_tracks::schema().header(), tracks);
  store.assemble(cfg.out_dir + "/survey_plans.csv", schema::survey_plans::schema().header(), plan_keys);
  store.assemble(cfg.out_dir + "/survey_study_timing.csv", schema::survey_study_timing::schema().header(), timing_keys);
  store.assemble(cfg.out_dir + "/survey_risk.csv", schema::survey_risk::schema().header(), risk_keys);
  return computed;
}

}  // namespace safepath::study

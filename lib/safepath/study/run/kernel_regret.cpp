#include "safepath/study/run/kernel_regret.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"
#include "safepath/core/math.hpp"
#include "safepath/metrics/path_metrics.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/astar.hpp"
#include "safepath/plan/planner.hpp"
#include "safepath/study/schema/kernel_regret.hpp"
#include "safepath/vessel/simulator.hpp"
#include "safepath/vessel/turning_circle.hpp"

namespace safepath::study {

std::vector<int> regret_checkpoints(const std::vector<int>& turns, int last_turn, const std::string& flag) {
  std::vector<int> out;
  for (std::size_t i = 0; i < turns.size(); ++i) {
    const int t = turns[i];
    if (t < 1 || t > last_turn)
      throw core::InputError(flag, "turn " + std::to_string(t),
                           "a survey turn in 1.." + std::to_string(last_turn) + " (the survey's last)");
    if (i > 0 && t <= turns[i - 1])
      throw core::InputError(flag, "turn " + std::to_string(t) + " after " + std::to_string(turns[i - 1]),
                           "strictly increasing turns");
    out.push_back(t);
  }
  if (out.empty() || out.back() != last_turn) out.push_back(last_turn);
  return out;
}

std::vector<int> regret_checkpoints(const RegretConfig& config, int last_turn) {
  if (config.turns_given) return regret_checkpoints(config.turns, last_turn);
  std::vector<int> within;
  for (int t : config.turns)
    if (t < last_turn) within.push_back(t);
  return regret_checkpoints(within, last_turn);
}

RegretScorer::RegretScorer(const scenario::Scenario& scenario, const RegretConfig& config, std::uint64_t seed)
    : scenario_(scenario),
      config_(config),
      seed_(seed),
      vessel_(vessel::default_vessel(config.vessel_length_m)),
      turning_radius_(vessel::dubins_turning_radius(vessel_)),
      truth_cost_(plan::cost_field(scenario.truth, config.dilation_m, config.obstacle_threshold)) {
  plan::check_planners(config.planners, "--regret-planners");
  for (double a : config.alphas) plan::check_alpha(a, "--regret-alphas");
  const plan::PlannerSettings settings{turning_radius_, config.rrt_iterations, seed};
  for (const auto& p : config.planners)
    for (double a : config.alphas) {
      plan::PlanResult r;
      try {
        r = plan::plan_path(p, truth_cost_, scenario.start, scenario.goal, a, settings);
      } catch (const core::InputError&) {
        r.status = plan::PlanStatus::NoPath;  // the truth itself blocks the start or goal: no oracle, no regret
      }
      Oracle o{p, a, r.status == plan::PlanStatus::Solved, kNaN, kNaN, kNaN};
      if (o.solved) {
        o.cost = plan::make_planner(p)->search_cost(truth_cost_, r.path, a, settings);
        o.polyline_cost = plan::polyline_search_cost(truth_cost_, r.path, a);
        o.undilated_cost = metrics::evaluate(r.path, scenario.truth, a).cost;
      }
      oracles_.push_back(o);
    }
  if (config.queries > 0) {
    plan::check_alpha(config.queries_alpha, "--regret-queries-alpha");
    plan::check_kappa(config.kappa, "--regret-kappa");
    plan::check_kappas(config.kappa_sensitivity, "--regret-kappa-sensitivity");
    const std::vector<problem::RatedQuery> all = problem::field_queries(scenario);
    queries_.assign(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(
                                                   std::min(all.size(), static_cast<std::size_t>(config.queries))));
    // Rated at this study's alpha, on the truth its rows are scored on.
    for (problem::RatedQuery& q : queries_)
      q.difficulty = problem::rate_query(scenario, truth_cost_, q.query, config.queries_alpha);
  }
}

std::string RegretScorer::query_row(const std::vector<std::string>& key, const problem::RatedQuery& q,
                                    const std::string& planner, double kappa, const char* phase,
                                    const std::string& status, const plan::Path* path) const {
  std::string safety = "unsolved";
  double length = kNaN, cost = kNaN, unsafe = kNaN, margin = kNaN;
  if (path) {
    const problem::PolylineScore score = problem::score_polyline(*path, scenario_.truth, truth_cost_, config_.queries_alpha);
    length = score.length_m, cost = score.cost;
    safety = score.truth.safety, unsafe = score.truth.unsafe_m, margin = score.truth.margin_m;
  }
  const double oracle = q.difficulty.oracle_cost;
  std::vector<std::string> cells = key;
  cells.insert(cells.end(), {problem::field_name(scenario_), std::to_string(q.query.index),
                             q.difficulty.hard() ? "1" : "0", planner, io::format_number(kappa), phase, status,
                             safety});
  for (double v : {length, cost, oracle, (cost - oracle) / oracle, unsafe, margin}) cells.push_back(io::format_number(v));
  return schema::kernel_regret_queries::schema().line(cells);
}

std::string RegretScorer::baseline_rows(const std::vector<std::string>& key) const {
  std::ostringstream out;
  for (const problem::RatedQuery& q : queries_) {
    const plan::Path straight{q.query.start.position(), q.query.goal.position()};
    out << query_row(key, q, "straight", 0, "planned", "solved", &straight);
    const plan::PlanResult p = problem::prior_plan(scenario_.truth, q.query.start, q.query.goal, config_.queries_alpha,
                                                   config_.dilation_m, config_.obstacle_threshold);
    out << query_row(key, q, "prior", 0, "planned", plan::to_string(p.status),
                     p.status == plan::PlanStatus::Solved ? &p.path : nullptr);
  }
  return out.str();
}

std::string RegretScorer::planned_query_rows(const std::vector<std::string>& key, const field::Field& complexity,
                                             double kappa) const {
  std::ostringstream out;
  const plan::CostField model_cost = plan::cost_field(complexity, config_.dilation_m, config_.obstacle_threshold);
  for (const problem::RatedQuery& q : queries_) {
    plan::PlanResult planned;
    std::string status;
    try {
      planned = plan::plan_astar(model_cost, q.query.start, q.query.goal, {config_.queries_alpha, 8});
      status = plan::to_string(planned.status);
    } catch (const core::InputError&) {
      status = "endpoint_blocked";  // the model puts the start or goal inside an obstacle
    }
    if (status != "solved") {
      out << query_row(key, q, "astar", kappa, "planned", status, nullptr);
      out << query_row(key, q, "astar", kappa, "executed", "not_run", nullptr);
      continue;
    }
    out << query_row(key, q, "astar", kappa, "planned", status, &planned.path);
    vessel::FollowOptions fo;
    fo.switch_distance_m = config_.switch_distance_m;
    const vessel::FollowResult e = vessel::follow_path(vessel_, planned.path, q.query.start.heading, fo);
    out << query_row(key, q, "astar", kappa, "executed", vessel::to_string(e.status), &e.executed);
  }
  return out.str();
}

std::string RegretScorer::query_rows(const std::vector<std::string>& key, const field::Field& predicted,
                                     const field::Field& sd, bool full_survey) const {
  if (queries_.empty()) return {};
  // kappa 0 first: the plan on the mean, the paper's.
  std::vector<double> kappas{config_.kappa};
  if (full_survey) kappas.insert(kappas.end(), config_.kappa_sensitivity.begin(), config_.kappa_sensitivity.end());
  std::string out;
  for (double k : plan::kappas_with_mean(kappas)) out += planned_query_rows(key, plan::upper_quantile(predicted, sd, k), k);
  return out;
}

std::string RegretScorer::rows(const std::vector<std::string>& key, const field::Field& predicted) const {
  const field::Field& truth = scenario_.truth;
  const field::Field model = plan::complexity_from_mean(predicted);
  const plan::CostField model_cost = plan::cost_field(model, config_.dilation_m, config_.obstacle_threshold);
  const plan::Pose start = scenario_.start, goal = scenario_.goal;
  const plan::PlannerSettings settings{turning_radius_, config_.rrt_iterations, seed_};
  std::ostringstream out;
  for (const Oracle& o : oracles_) {
    // planned: held to the planner's own objective and its oracle's; executed:
    // to the polyline form and the oracle's planned path in that form.
    const auto row = [&](const char* phase, const std::string& status, const plan::Path* path, bool planned) {
      std::string safety = o.solved ? "unsolved" : "no_oracle";
      double cost = kNaN, oracle = planned ? o.cost : o.polyline_cost, chi = kNaN, max_c = kNaN, unsafe = kNaN,
             margin = kNaN, undilated = kNaN;
      if (path) {
        const metrics::PathMetrics m = metrics::evaluate(*path, truth, o.alpha);
        undilated = m.cost, chi = m.accumulated_complexity, max_c = m.max_complexity;
        cost = planned ? plan::make_planner(o.planner)->search_cost(truth_cost_, *path, o.alpha, settings)
                       : plan::polyline_search_cost(truth_cost_, *path, o.alpha);
        const problem::TruthScore score = problem::score_on_truth(*path, truth, truth_cost_, cost);
        unsafe = score.unsafe_m, margin = score.margin_m, safety = score.safety;
      }
      // Without a finite oracle there is nothing to measure against (never a bonus).
      const double regret = std::isfinite(oracle) ? cost - oracle : kNaN, regret_u = undilated - o.undilated_cost;
      std::vector<std::string> cells = key;
      cells.insert(cells.end(), {io::format_number(o.alpha), o.planner, phase, status, safety});
      for (double v : {cost, oracle, regret, regret / oracle, unsafe, margin, chi, max_c, undilated, o.undilated_cost,
                       regret_u, regret_u / o.undilated_cost})
        cells.push_back(io::format_number(v));
      out << schema::kernel_regret::schema().line(cells);
    };
    if (!o.solved) {  // nothing to measure regret against
      row("planned", "no_oracle", nullptr, true);
      row("executed", "not_run", nullptr, false);
      continue;
    }
    plan::PlanResult planned;
    std::string status;
    try {
      planned = plan::plan_path(o.planner, model_cost, start, goal, o.alpha, settings);
      status = plan::to_string(planned.status);
    } catch (const core::InputError&) {
      // The model puts the start or goal inside an obstacle: no plan at this turn.
      status = "endpoint_blocked";
    }
    if (planned.status != plan::PlanStatus::Solved || status == "endpoint_blocked") {
      row("planned", status, nullptr, true);
      row("executed", "not_run", nullptr, false);
      continue;
    }
    row("planned", status, &planned.path, true);
    vessel::FollowOptions fo;
    fo.switch_distance_m = config_.switch_distance_m;
    const vessel::FollowResult executed = vessel::follow_path(vessel_, planned.path, start.heading, fo);
    row("executed", vessel::to_string(executed.status), &executed.executed, false);
  }
  return out.str();
}

}  // namespace safepath::study

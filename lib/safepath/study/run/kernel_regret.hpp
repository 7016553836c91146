#pragma once
// From model error to path safety: how much worse is the path planned on a
// kernel's GP field than the path a vessel with perfect knowledge would take?
// At survey checkpoints the kernel study hands its predicted field here; a
// planner plans on it (as the path study does: clamped to [0,1], dilated, the
// same obstacle threshold), the vessel follows the plan, and both are scored
// on the ground truth against the oracle: the same planner on the truth.
//
// Scorings (docs/design.md §4.8), all on the truth, safety first:
//   safety   = "unsafe" if the path crosses a truth cell above the obstacle
//              threshold (unsafe_m > 0, undilated truth); "margin" if it
//              crosses none but enters the dilated truth's obstacles, which the
//              oracle keeps out of; "safe" otherwise; "unsolved" without a
//              plan, "no_oracle" when the truth has no path.
//   cost     = the objective the planner minimised, on the dilated truth with
//              the same threshold: A*'s planned paths its grid cost
//              (plan::astar_path_cost), every other path the polyline form of
//              l + alpha * chi (path_objective.hpp); infinite for a path that
//              enters an obstacle of the dilated truth. oracle_cost is the
//              oracle's, regret = cost - oracle_cost, relative_regret =
//              regret / oracle_cost. A*'s oracle is optimal in its own cost, so
//              A*'s planned regret is >= 0; no path earns a bonus by crossing
//              an obstacle (its regret is infinite, its metres reported).
//   unsafe_m, margin_m = metres inside obstacles of the truth, of the dilated truth.
//   *_undilated = the earlier measure, l + alpha * chi on the undilated truth
//              (which a path through an obstacle can undercut), kept as a
//              labelled column only.
#include <cstdint>
#include <string>
#include <vector>

#include "safepath/core/settings.hpp"
#include "safepath/field/field.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/path_objective.hpp"
#include "safepath/plan/planner.hpp"
#include "safepath/plan/risk.hpp"
#include "safepath/plan/path.hpp"
#include "safepath/problem/queries.hpp"
#include "safepath/problem/truth_score.hpp"
#include "safepath/scenario/scenario.hpp"
#include "safepath/vessel/model.hpp"
#include "safepath/study/paper.hpp"

namespace safepath::study {

struct RegretConfig {
  std::vector<int> turns{6, 12, 18, 24, 36};  // checkpoints; the full survey is always one too
  bool turns_given = false;  // false: the defaults, and those past a short survey's end are dropped
  std::vector<double> alphas{paper::kAlphas.begin(), paper::kAlphas.end()};
  std::vector<std::string> planners{paper::kAStar};
  unsigned rrt_iterations = plan::kSamplingIterations;
  double vessel_length_m = 6.0;
  double switch_distance_m = 0.0;  // LOS acceptance distance (vessel/guidance.hpp)
  double dilation_m = plan::kDilationRadiusM;
  double obstacle_threshold = plan::kObstacleThreshold;
  // The study over each field's queries (kernel_regret_queries.csv): queries
  // 0 .. queries - 1 planned by A* at queries_alpha at every checkpoint,
  // beside the straight and prior baselines. 0 switches it off.
  int queries = 9;
  double queries_alpha = paper::kHeadlineAlpha;
  // Beside the plan on the mean, A* on the upper quantile mu + kappa * sigma
  // (plan/risk.hpp) of every query: at `kappa` at every checkpoint, and at
  // each of kappa_sensitivity after the full survey.
  double kappa = plan::kRiskKappa;
  std::vector<double> kappa_sensitivity{1.0, 3.0};
};

template <class V, class S>
core::if_settings<S, RegretConfig> describe(V& v, S& c) {
  v.setting("turns", c.turns, "checkpoints (the full survey is always one)");
  v.setting("turns_given", c.turns_given, "the checkpoints were asked for");
  v.setting("alphas", c.alphas, "weights of accumulated complexity");
  v.setting("planners", c.planners, "planners scored");
  v.setting("rrt_iterations", c.rrt_iterations, "sampling planners' iteration budget");
  v.setting("vessel_length_m", c.vessel_length_m, "hull length, m");
  v.setting("switch_distance_m", c.switch_distance_m, "LOS acceptance distance, m");
  v.setting("dilation_m", c.dilation_m, "dilation radius, m");
  v.setting("obstacle_threshold", c.obstacle_threshold, "complexity that is an obstacle");
  v.setting("queries", c.queries, "queries per field (0: off)");
  v.setting("queries_alpha", c.queries_alpha, "α of the queries' plans");
  v.setting("kappa", c.kappa, "risk-aware plans' quantile factor");
  v.setting("kappa_sensitivity", c.kappa_sensitivity, "further κ after the full survey");
}

// The checkpoints of a survey with last_turn turns: `turns` (each in
// [1, last_turn], strictly increasing) and last_turn. Throws core::InputError
// naming `flag` otherwise.
std::vector<int> regret_checkpoints(const std::vector<int>& turns, int last_turn,
                                    const std::string& flag = "--regret-turns");
// The checkpoints of `config` for a survey of last_turn turns (see turns_given).
std::vector<int> regret_checkpoints(const RegretConfig& config, int last_turn);

class RegretScorer {
 public:
  // Plans the oracle paths on the truth, for every planner and alpha (RRT*
  // draws from `seed`).
  RegretScorer(const scenario::Scenario& scenario, const RegretConfig& config, std::uint64_t seed);

  // Statuses: the planner's ("solved", "no_path", "budget_exhausted"),
  // "endpoint_blocked" (the model puts the start or goal in an obstacle) or
  // "no_oracle" (the truth has no path: regret undefined); executed rows give
  // the vessel's, or "not_run".
  // kernel_regret.csv rows (study/schema/kernel_regret.hpp) for the field
  // `predicted` (same grid as the truth), each starting with the cells of
  // `key` (scenario, kernel, seed, turn, rmse): per planner and alpha a
  // planned and an executed row.
  std::string rows(const std::vector<std::string>& key, const field::Field& predicted) const;

  // kernel_regret_queries.csv rows (study/schema/kernel_regret.hpp) for the
  // GP's mean `predicted` and latent sd `sd` (both on the truth's grid),
  // each starting with `key` (scenario, kernel, seed, turn): per query A*'s
  // plan on the mean and the vessel's run, the same on the upper quantile
  // at config.kappa, and after the full survey (`full_survey`) at each of
  // config.kappa_sensitivity; empty without queries.
  std::string query_rows(const std::vector<std::string>& key, const field::Field& predicted, const field::Field& sd,
                         bool full_survey) const;
  // The straight and prior baselines' rows of every query, after `key`.
  std::string baseline_rows(const std::vector<std::string>& key) const;
  // Whether it scores any query (config.queries > 0 and the field has some).
  bool has_queries() const { return !queries_.empty(); }

 private:
  struct Oracle {
    std::string planner;
    double alpha;
    bool solved;
    double cost;            // the planner's objective on the dilated truth (planned path)
    double polyline_cost;   // the polyline form on the dilated truth (what executed paths are held to)
    double undilated_cost;  // l + alpha * chi on the undilated truth
  };
  const scenario::Scenario& scenario_;
  RegretConfig config_;
  std::uint64_t seed_;
  vessel::VesselModel vessel_;
  double turning_radius_;
  plan::CostField truth_cost_;  // the truth dilated, as the oracle plans on it and A* scores on it
  std::vector<Oracle> oracles_;
  std::vector<problem::RatedQuery> queries_;  // the first config.queries of the field's

  // One kernel_regret_queries.csv row of `path` (null: no plan) for query `q`.
  std::string query_row(const std::vector<std::string>& key, const problem::RatedQuery& q, const std::string& planner,
                        double kappa, const char* phase, const std::string& status, const plan::Path* path) const;
  // Every query's A* plan on `complexity` and its run, as rows at `kappa`.
  std::string planned_query_rows(const std::vector<std::string>& key, const field::Field& complexity,
                                 double kappa) const;
};

}  // namespace safepath::study

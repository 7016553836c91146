#pragma once
// The scorer of plans on the truth the bindings give plan() users: the
// survey study's rule (study/run/survey_study.cpp, its `scored`), oracle and
// regret included, so a path is held to the truth as the study holds it.
#include <cmath>
#include <string>

#include "safepath/core/error.hpp"
#include "safepath/core/math.hpp"
#include "safepath/field/field.hpp"
#include "safepath/plan/astar.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/planner.hpp"
#include "safepath/problem/truth_score.hpp"

namespace safepath::python {

// A plan or track held to the truth, as the survey study scores its plans
// (grid form) or as the queries and executed tracks are held (polyline form).
struct Score {
  std::string safety = "unsolved";  // safe, margin, unsafe, unsolved (no path), no_oracle
  double cost = kNaN, oracle_cost = kNaN, relative_regret = kNaN, unsafe_m = kNaN, margin_m = kNaN;
  bool good() const { return problem::is_good(safety, relative_regret); }
};

// The truth, its dilated cost field and the oracle (A* on it), computed once
// for every path scored against them.
class TruthScorer {
 public:
  TruthScorer(field::Field truth, const field::Pose& start, const field::Pose& goal, double alpha,
              double dilation, double threshold)
      : truth_(std::move(truth)), cost_(truth_, dilation, threshold), astar_{alpha, 8} {
    plan::check_alpha(alpha, "alpha");
    try {
      const plan::PlanResult r = plan::plan_astar(cost_, start, goal, astar_);
      if (r.status == plan::PlanStatus::Solved) {
        oracle_path_ = r.path;
        oracle_ = plan::astar_path_cost(cost_, r.path, astar_);
        oracle_polyline_ = plan::polyline_search_cost(cost_, r.path, alpha);
      }
    } catch (const core::InputError&) {
      // the truth blocks the start or goal: no oracle, no regret (the survey study's rule)
    }
  }
  // The survey study's scoring of a plan: A*'s grid cost on the dilated truth.
  Score score(const plan::Path* path) const {
    Score s;
    if (path) {
      s.cost = plan::astar_path_cost(cost_, *path, astar_);
      const problem::TruthScore t = problem::score_on_truth(*path, truth_, cost_, s.cost);
      s.safety = t.safety, s.unsafe_m = t.unsafe_m, s.margin_m = t.margin_m;
    }
    finish(s, oracle_);
    return s;
  }
  // The polyline form (plan::polyline_search_cost), against the oracle's path in that form.
  Score score_polyline(const plan::Path& path) const {
    Score s;
    const problem::PolylineScore p = problem::score_polyline(path, truth_, cost_, astar_.alpha);
    s.safety = p.truth.safety, s.unsafe_m = p.truth.unsafe_m, s.margin_m = p.truth.margin_m, s.cost = p.cost;
    finish(s, oracle_polyline_);
    return s;
  }
  double oracle_cost() const { return oracle_; }
  const plan::Path& oracle_path() const { return oracle_path_; }
  const plan::CostField& truth_cost() const { return cost_; }

 private:
  static void finish(Score& s, double oracle) {
    if (!std::isfinite(oracle)) s.safety = "no_oracle";
    s.oracle_cost = oracle;
    s.relative_regret = std::isfinite(oracle) ? (s.cost - oracle) / oracle : kNaN;
  }
  field::Field truth_;
  plan::CostField cost_;
  plan::AStarOptions astar_;
  plan::Path oracle_path_;
  double oracle_ = kNaN, oracle_polyline_ = kNaN;
};

}  // namespace safepath::python

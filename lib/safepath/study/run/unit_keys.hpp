#pragma once
// The settings keys of the studies' unit stores (core/unit_store.hpp): a unit
// saved under another key is recomputed, never mixed in. A key is the unit
// kind and its results version, then every setting of the study's options and
// of the code's own defaults that decide a unit's numbers, each read from its
// struct's describe() list (core/settings.hpp), so a field cannot be left out.
//
// The results versions are bumped whenever code moves a unit's numbers; the
// golden tests (tests/study/golden_units_test.cpp) pin each kind's output on a
// tiny field to its version, so such a change fails until the version moves.
#include <string>

#include "safepath/core/settings.hpp"
#include "safepath/gp/fit/hyper_fit.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/gp/fit/refit_memo.hpp"
#include "safepath/gp/fit/survey_model.hpp"
#include "safepath/online/online_run.hpp"
#include "safepath/plan/planner.hpp"
#include "safepath/problem/queries.hpp"
#include "safepath/study/run/kernel_study.hpp"
#include "safepath/study/run/path_study.hpp"
#include "safepath/study/run/survey_study.hpp"
#include "safepath/vessel/simulator.hpp"

namespace safepath::study {

// Results versions, one per unit kind (the history is in unit_keys.cpp).
inline constexpr int kKernelUnitsVersion = 4;  // kernel_rmse rows, with their regret rows
inline constexpr int kPathUnitsVersion = 9;
inline constexpr int kSurveyUnitsVersion = 5;

// The defaults of the structs a study builds with only some fields of its own
// (a plan's PlannerSettings takes the hull's radius and the budget; a follow's
// FollowOptions the acceptance distance): the rest decide numbers too.
struct CodeDefaults {
  plan::PlannerSettings planner;
  vessel::FollowOptions follow;
  problem::QueryRules queries;
  gp::FitOptions fit;
  gp::SurveyModelOptions gp_model;  // the GP of a survey (the kernel and path studies')
  online::OnlineOptions online;     // the survey study's run of a strategy
  double obstacle_threshold = plan::kObstacleThreshold;
  std::string fit_numerics = gp::kFitNumerics;  // the exact GP's arithmetic (gp/fit/refit_memo.hpp)
};

template <class V, class S>
core::if_settings<S, CodeDefaults> describe(V& v, S& c) {
  v.group("planner", c.planner);
  v.group("follow", c.follow);
  v.group("queries", c.queries);
  v.group("fit", c.fit);
  v.group("gp_model", c.gp_model);
  v.group("online", c.online);
  v.setting("obstacle_threshold", c.obstacle_threshold, "complexity that is an obstacle");
  v.setting("fit_numerics", c.fit_numerics, "the exact GP's arithmetic");
}

std::string kernel_units_key(const KernelStudyConfig& config, const CodeDefaults& code = {});
// turning_radius_m: the Dubins radius measured for the study's hull.
std::string path_units_key(const PathStudyConfig& config, double turning_radius_m, const CodeDefaults& code = {});
std::string survey_units_key(const SurveyStudyConfig& config, const CodeDefaults& code = {});

// "kernel_rmse 4\npaths 9\nsurvey_study 4\n": what `manifest --results-versions`
// prints for `reproduce --check`'s stale-unit report.
std::string results_versions();

}  // namespace safepath::study

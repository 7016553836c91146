// Each study CSV's schema (study/schema/): its enum and its names agree, so a
// column the code addresses by enum is the column of that name in the file.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "safepath/study/schema/kernel_regret.hpp"
#include "safepath/study/schema/kernel_rmse.hpp"
#include "safepath/study/schema/paths.hpp"
#include "safepath/study/schema/survey_study.hpp"

namespace safepath::study {
namespace {

using Spelled = std::vector<std::pair<std::size_t, std::string>>;

// Every enumerator beside the name it must have, in the enum's order.
void expect_columns(const io::CsvSchema& schema, const Spelled& spelled) {
  ASSERT_EQ(schema.width(), spelled.size()) << schema.file();
  for (std::size_t i = 0; i < spelled.size(); ++i) {
    EXPECT_EQ(spelled[i].first, i) << schema.file() << ": " << spelled[i].second;
    EXPECT_EQ(schema.column(spelled[i].first), spelled[i].second) << schema.file();
  }
}

TEST(StudySchema, KernelStudyEnumsMatchTheirNames) {
  namespace r = schema::kernel_rmse;
  expect_columns(r::schema(), {{r::scenario, "scenario"}, {r::kernel, "kernel"}, {r::seed, "seed"}, {r::turn, "turn"},
                               {r::n_obs, "n_obs"}, {r::refit, "refit"}, {r::rmse, "rmse"}, {r::nlml, "nlml"},
                               {r::hyperparameters, "hyperparameters"}});
  namespace t = schema::kernel_rmse_timing;
  expect_columns(t::schema(), {{t::scenario, "scenario"}, {t::kernel, "kernel"}, {t::seed, "seed"}, {t::turn, "turn"},
                               {t::fit_s, "fit_s"}, {t::predict_s, "predict_s"}, {t::fit_evaluations, "fit_evaluations"}});
  namespace g = schema::kernel_regret;
  expect_columns(g::schema(),
                 {{g::scenario, "scenario"}, {g::kernel, "kernel"}, {g::seed, "seed"}, {g::turn, "turn"},
                  {g::rmse, "rmse"}, {g::alpha, "alpha"}, {g::planner, "planner"}, {g::phase, "phase"},
                  {g::status, "status"}, {g::safety, "safety"}, {g::cost, "cost"}, {g::oracle_cost, "oracle_cost"},
                  {g::regret, "regret"}, {g::relative_regret, "relative_regret"}, {g::unsafe_m, "unsafe_m"},
                  {g::margin_m, "margin_m"}, {g::complexity_truth, "complexity_truth"},
                  {g::max_c_truth, "max_c_truth"}, {g::cost_undilated, "cost_undilated"},
                  {g::oracle_cost_undilated, "oracle_cost_undilated"}, {g::regret_undilated, "regret_undilated"},
                  {g::relative_regret_undilated, "relative_regret_undilated"}});
  namespace q = schema::kernel_regret_queries;
  expect_columns(q::schema(), {{q::scenario, "scenario"}, {q::kernel, "kernel"}, {q::seed, "seed"}, {q::turn, "turn"},
                               {q::field, "field"}, {q::query, "query"}, {q::hard, "hard"}, {q::planner, "planner"},
                               {q::kappa, "kappa"}, {q::phase, "phase"}, {q::status, "status"}, {q::safety, "safety"},
                               {q::length_m, "length_m"}, {q::cost, "cost"}, {q::oracle_cost, "oracle_cost"},
                               {q::relative_regret, "relative_regret"}, {q::unsafe_m, "unsafe_m"},
                               {q::margin_m, "margin_m"}});
}

TEST(StudySchema, PathStudyEnumsMatchTheirNames) {
  namespace p = schema::paths;
  expect_columns(p::schema(), {{p::scenario, "scenario"}, {p::planner, "planner"}, {p::alpha, "alpha"},
                               {p::seed, "seed"}, {p::phase, "phase"}, {p::length_m, "length_m"},
                               {p::complexity_gp, "complexity_gp"}, {p::complexity_truth, "complexity_truth"},
                               {p::cost, "cost"}, {p::mean_c, "mean_c"}, {p::max_c, "max_c"}, {p::status, "status"}});
  namespace q = schema::paths_queries;
  expect_columns(q::schema(), {{q::scenario, "scenario"}, {q::field, "field"}, {q::seed, "seed"}, {q::query, "query"},
                               {q::hard, "hard"}, {q::planner, "planner"}, {q::phase, "phase"}, {q::status, "status"},
                               {q::safety, "safety"}, {q::length_m, "length_m"}, {q::cost, "cost"},
                               {q::oracle_cost, "oracle_cost"}, {q::relative_regret, "relative_regret"},
                               {q::unsafe_m, "unsafe_m"}, {q::margin_m, "margin_m"}});
  namespace s = schema::paths_sensitivity;
  expect_columns(s::schema(),
                 {{s::scenario, "scenario"}, {s::planner, "planner"}, {s::alpha, "alpha"}, {s::seed, "seed"},
                  {s::vessel_length_m, "vessel_length_m"}, {s::switch_distance_m, "switch_distance_m"},
                  {s::dilation_m, "dilation_m"}, {s::turning_radius_m, "turning_radius_m"}, {s::phase, "phase"},
                  {s::length_m, "length_m"}, {s::complexity_gp, "complexity_gp"},
                  {s::complexity_truth, "complexity_truth"}, {s::cost, "cost"}, {s::mean_c, "mean_c"},
                  {s::max_c, "max_c"}, {s::status, "status"}});
  namespace t = schema::paths_timing;
  expect_columns(t::schema(), {{t::scenario, "scenario"}, {t::planner, "planner"}, {t::alpha, "alpha"},
                               {t::seed, "seed"}, {t::plan_s, "plan_s"}, {t::follow_s, "follow_s"}});
  namespace n = schema::planners;
  expect_columns(n::schema(), {{n::planner, "planner"}, {n::title, "title"}});
}

TEST(StudySchema, SurveyStudyEnumsMatchTheirNames) {
  namespace s = schema::survey_study;
  expect_columns(s::schema(),
                 {{s::scenario, "scenario"}, {s::field, "field"}, {s::seed, "seed"}, {s::kernel, "kernel"},
                  {s::strategy, "strategy"}, {s::legs, "legs"}, {s::distance_m, "distance_m"},
                  {s::transit_m, "transit_m"}, {s::fraction_of_lawnmower, "fraction_of_lawnmower"}, {s::rmse, "rmse"},
                  {s::planned, "planned"}, {s::crossing_probability, "crossing_probability"},
                  {s::path_crossing_probability, "path_crossing_probability"},
                  {s::relative_spread, "relative_spread"}, {s::rule_met, "rule_met"}, {s::safety, "safety"},
                  {s::cost, "cost"}, {s::oracle_cost, "oracle_cost"}, {s::relative_regret, "relative_regret"},
                  {s::unsafe_m, "unsafe_m"}, {s::margin_m, "margin_m"}, {s::corridor_sensed, "corridor_sensed"}});
  namespace k = schema::survey_tracks;
  expect_columns(k::schema(), {{k::scenario, "scenario"}, {k::field, "field"}, {k::seed, "seed"}, {k::kernel, "kernel"},
                               {k::strategy, "strategy"}, {k::leg, "leg"}, {k::from_x, "from_x"}, {k::from_y, "from_y"},
                               {k::to_x, "to_x"}, {k::to_y, "to_y"}, {k::end, "end"}});
  namespace p = schema::survey_plans;
  expect_columns(p::schema(), {{p::scenario, "scenario"}, {p::field, "field"}, {p::seed, "seed"}, {p::kernel, "kernel"},
                               {p::strategy, "strategy"}, {p::plan, "plan"}, {p::legs, "legs"}, {p::vertex, "vertex"},
                               {p::x, "x"}, {p::y, "y"}});
  namespace r = schema::survey_risk;
  expect_columns(r::schema(), {{r::scenario, "scenario"}, {r::field, "field"}, {r::seed, "seed"}, {r::kernel, "kernel"},
                               {r::strategy, "strategy"}, {r::plan, "plan"}, {r::legs, "legs"},
                               {r::distance_m, "distance_m"}, {r::kappa, "kappa"}, {r::planned, "planned"},
                               {r::safety, "safety"}, {r::cost, "cost"}, {r::oracle_cost, "oracle_cost"},
                               {r::relative_regret, "relative_regret"}, {r::unsafe_m, "unsafe_m"},
                               {r::margin_m, "margin_m"}});
  namespace t = schema::survey_study_timing;
  expect_columns(t::schema(), {{t::scenario, "scenario"}, {t::field, "field"}, {t::seed, "seed"}, {t::kernel, "kernel"},
                               {t::strategy, "strategy"}, {t::legs, "legs"}, {t::step_s, "step_s"}});
}

}  // namespace
}  // namespace safepath::study

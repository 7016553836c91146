#pragma once
// The path study (paper §III, docs/design.md §4.4–4.6): after the full survey, the GP
// prediction of each scenario (additive Matérn by default) becomes the cost
// field; every planner (A*, RRT*, Informed RRT*) plans for every α; the vessel simulator follows every
// planned path; planned and executed paths are scored on the GP field and on
// the ground truth. Resumable and parallel like the kernel study.
#include <cstdint>
#include <string>
#include <vector>

#include "safepath/core/settings.hpp"
#include "safepath/core/sweep.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/path_objective.hpp"
#include "safepath/plan/planner.hpp"
#include "safepath/scenario/family.hpp"
#include "safepath/scenario/scenario.hpp"
#include "safepath/survey/lawnmower.hpp"
#include "safepath/study/paper.hpp"
#include "safepath/study/run/study_options.hpp"

namespace safepath::study {

struct PathStudyConfig {
  std::vector<std::string> scenarios = paper::names(paper::kScenarios);
  std::string scenario_dir = scenario::default_scenario_dir();  // where the ids a-h resolve
  std::string kernel = paper::kAdditiveKernel;  // the paper's choice for planning
  std::vector<double> alphas{paper::kAlphas.begin(), paper::kAlphas.end()};
  std::vector<std::string> planners{paper::kAStar, paper::kRrtStar, "informed_rrtstar"};  // any registered names (plan/planner.hpp)
  std::vector<std::uint64_t> seeds{1};  // survey noise, GP refit halves and RRT* sampling
  // Realisations: study seed k runs on realisation k of each family
  // (scenario/family.hpp); Fixed: every seed on the committed grid.
  scenario::FieldMode fields = scenario::FieldMode::Realisations;
  survey::SurveyConfig survey;
  unsigned rrt_iterations = plan::kSamplingIterations;
  double vessel_length_m = 6.0;
  double switch_distance_m = 0.0;  // LOS acceptance distance R (vessel/guidance.hpp)
  double dilation_m = plan::kDilationRadiusM;  // disc the GP field is dilated by before planning (0 = raw field)
  // The sensitivity of the executed-vs-planned comparison (docs/design.md §4.5):
  // at sensitivity_alpha, every hull length x acceptance distance, plus one
  // run per sensitivity_dilations entry at the main hull and R. Empty lengths
  // and dilations switch it off.
  double sensitivity_alpha = paper::kHeadlineAlpha;
  std::vector<double> sensitivity_vessel_lengths{6, 12, 24};
  std::vector<double> sensitivity_switch_distances{0, 5, 10};
  std::vector<double> sensitivity_dilations{0};
  // The study over each field's queries (problem/queries.hpp): queries
  // 0 .. queries - 1 at queries_alpha, every planner and the vessel, beside
  // the straight and prior baselines (paths_queries.csv). 0 switches it off.
  int queries = 5;
  double queries_alpha = paper::kHeadlineAlpha;
  std::string out_dir = "reports/data";
  int jobs = 1;
  int gp_threads = 0;  // OpenBLAS threads per unit (0 = cores / jobs); see KernelStudyConfig
  core::Sweep sweep;     // every unit, one shard, or a merge of saved units (core/sweep.hpp)
};

template <class V, class S>
core::if_settings<S, PathStudyConfig> describe(V& v, S& c) {
  describe_study_common(v, c);
  v.unit("kernel", c.kernel, "kernel of the predicted field");
  v.unit("alphas", c.alphas, "weights of accumulated complexity");
  v.unit("planners", c.planners, "planners");
  v.group("survey", c.survey);
  v.setting("rrt_iterations", c.rrt_iterations, "sampling planners' iteration budget");
  v.setting("vessel_length_m", c.vessel_length_m, "hull length, m");
  v.setting("switch_distance_m", c.switch_distance_m, "LOS acceptance distance, m");
  v.setting("dilation_m", c.dilation_m, "dilation radius, m");
  v.setting("sensitivity_alpha", c.sensitivity_alpha, "α of the sensitivity runs");
  v.setting("sensitivity_vessel_lengths", c.sensitivity_vessel_lengths, "hull lengths, m");
  v.setting("sensitivity_switch_distances", c.sensitivity_switch_distances, "LOS acceptance distances, m");
  v.setting("sensitivity_dilations", c.sensitivity_dilations, "dilation radii, m");
  v.setting("queries", c.queries, "queries per field (0: off)");
  v.setting("queries_alpha", c.queries_alpha, "α of the queries' plans");
}

// Writes into out_dir: paths.csv (docs/design.md §4.6 columns, one row per planned and
// per executed path), paths_timing.csv (plan_s, follow_s), paths_no_capture.csv
// (paths.csv's executed rows again without the goal-capture manoeuvre), paths_sensitivity.csv
// (the same columns after the seed plus vessel_length_m, switch_distance_m,
// dilation_m, turning_radius_m: one planned and one executed row per
// sensitivity setting), paths_queries.csv (study/schema/paths.hpp: the
// queries' plans and baselines scored on the truth), paths/ (polylines:
// <scenario>_<planner>_a<alpha>_seed<seed>_{planned,executed}.csv), fields/
// (<scenario>_<kernel>_seed<seed>_final.asc, the planners' input) and units/.
// Returns the number of units computed (not resumed). A shard (config.sweep)
// runs the GP fields of its units (scenario x seed) and every plan on them,
// and writes no CSV; a merge computes nothing and needs every unit saved.
int run_path_study(const PathStudyConfig& config);

// The units (one GP field each: scenario x seed) in the study's fixed order.
std::vector<std::string> path_study_units(const PathStudyConfig& config);

}  // namespace safepath::study

// The path study driver (paper §III, Figs. 4–8 and the appendix): GP field
// after the full survey → every planner (A*, RRT*, Informed RRT*) for every α → the vessel follows every
// planned path → paths.csv with planned and executed metrics, plus polylines.
#include <CLI/CLI.hpp>
#include <iostream>

#include "safepath/scenario/family.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/app/cli.hpp"
#include "safepath/core/progress.hpp"
#include "safepath/core/text.hpp"
#include "safepath/plan/planner.hpp"
#include "safepath/study/report/sensitivity_tables.hpp"
#include "safepath/study/run/path_study.hpp"
#include "safepath/study/analysis/path_sensitivity.hpp"
#include "safepath/study/report/path_tables.hpp"
#include "safepath/study/report/query_tables.hpp"

using namespace safepath;

int main(int argc, char** argv) {
  study::PathStudyConfig cfg;
  cfg.jobs = 2;
  bool quick = false;
  std::string tables = "reports/tables";
  CLI::App app{"Safe paths on the GP-predicted field: every planner for each alpha, followed by the vessel simulator."};
  app.add_option("--scenarios", cfg.scenarios, "Scenarios: ids a-h or paths to .asc/.json files, comma-separated")
      ->delimiter(',')->capture_default_str();
  cfg.scenario_dir = SAFEPATH_TREE_SCENARIO_DIR;
  app.add_option("--scenario-dir", cfg.scenario_dir, "Folder where the ids a-h resolve")->capture_default_str();
  app.add_option("--kernel", cfg.kernel, "GP kernel of the predicted field: a name or an expression (README, Add a kernel)")->capture_default_str();
  app.add_option("--alphas", cfg.alphas, "Weights of accumulated complexity (>= 0), comma-separated")
      ->delimiter(',')->capture_default_str();
  app.add_option("--planners", cfg.planners, "Planners, comma-separated; registered: " + core::join(plan::planner_names(), ", "))
      ->delimiter(',')->capture_default_str();
  app.add_option("--seeds", cfg.seeds, "Seeds (survey noise, GP refit halves, sampling planners' draws), comma-separated or ranges such as 1-5")
      ->delimiter(',')->capture_default_str();
  std::string fields_text = scenario::to_string(cfg.fields);
  app.add_option("--fields", fields_text,
                 "realisations: study seed k runs on realisation k of each family a-h (a new field per seed); "
                 "fixed: every seed on the committed grid (the seeds change only the noise)")
      ->check(app::one_of({"realisations", "fixed"}, "field modes"))->capture_default_str();
  app.add_option("--iterations", cfg.rrt_iterations, "Iteration budget of the sampling planners (RRT*, Informed RRT*)")->check(app::iterations())->capture_default_str();
  app.add_option("--bin", cfg.survey.bin_size_m, "Bin size of the GP observations, m")->check(app::spacing())->capture_default_str();
  app.add_option("--vessel-length", cfg.vessel_length_m, "Hull length the vessel model is Froude-scaled to, m")
      ->check(app::hull_length())->capture_default_str();
  app.add_option("--switch-distance", cfg.switch_distance_m,
                 "LOS acceptance distance R, m: a segment is left once the along-track distance left is <= R "
                 "(0 = when the progress passes its end)")
      ->check(app::metres())->capture_default_str();
  app.add_option("--dilation", cfg.dilation_m, "Radius the GP field is dilated by before planning, m (0 = plan on the raw field)")
      ->check(app::metres())->capture_default_str();
  app.add_option("--sensitivity-alpha", cfg.sensitivity_alpha, "Alpha of the sensitivity runs")
      ->check(app::non_negative())->capture_default_str();
  app.add_option("--sensitivity-lengths", cfg.sensitivity_vessel_lengths,
                 "Hull lengths of the sensitivity runs, m, comma-separated (each x every --sensitivity-switches)")
      ->delimiter(',')->capture_default_str()->check(app::hull_length());
  app.add_option("--sensitivity-switches", cfg.sensitivity_switch_distances,
                 "LOS acceptance distances of the sensitivity runs, m, comma-separated")
      ->delimiter(',')->capture_default_str()->check(app::metres());
  app.add_option("--sensitivity-dilations", cfg.sensitivity_dilations,
                 "Dilation radii of the sensitivity runs (main hull and R), m, comma-separated")
      ->delimiter(',')->capture_default_str()->check(app::metres());
  bool no_sensitivity = false;
  app.add_flag("--no-sensitivity", no_sensitivity, "Skip the sensitivity runs (no paths_sensitivity.csv)");
  app.add_option("--queries", cfg.queries,
                 "Queries 0..N-1 of each field (its <grid>.queries.csv, else drawn) planned at --queries-alpha by "
                 "every planner and followed, beside the straight and prior baselines (paths_queries.csv); 0 = off")
      ->check(app::whole_in(0, 16))->capture_default_str();
  app.add_option("--queries-alpha", cfg.queries_alpha, "Alpha of the queries' plans")
      ->check(app::non_negative())->capture_default_str();
  app.add_option("--out", cfg.out_dir, "Folder for paths.csv, paths/, fields/ and the resume state units/")->capture_default_str();
  app.add_option("--tables", tables, "Folder for paths.md, paths_summary.csv and path_claims.{md,csv}")->capture_default_str();
  app.add_option("--jobs", cfg.jobs, "Units of work run in parallel")->check(app::jobs())->capture_default_str();
  app.add_option("--gp-threads", cfg.gp_threads,
                 "OpenBLAS threads per unit (0 = cores / --jobs); outputs are byte-identical at equal counts")
      ->check(app::jobs(0))->capture_default_str();
  app.add_flag("--quick", quick, "Reduced preset for a first look (10 m bins, 1500 sampling-planner iterations)");
  app::SweepFlags sweep;
  sweep.add_to(app);
  bool tables_only = false;
  app.add_flag("--tables-only", tables_only,
               "Compute nothing: write the tables (and their summaries) anew from the paths.csv and "
               "paths_sensitivity.csv already in --out");
  SAFEPATH_CLI_PARSE(app, argc, argv);

  return app::guarded_main("path_study", [&] {
    cfg.fields = scenario::field_mode_named(fields_text);
    cfg.kernel = gp::kernel_info(cfg.kernel, "--kernel").name;  // the file-safe spelling: it names output files
    if (quick) {
      if (app.count("--bin") == 0) cfg.survey.bin_size_m = 10.0;
      if (app.count("--iterations") == 0) cfg.rrt_iterations = 1500;
    }
    if (no_sensitivity) cfg.sensitivity_vessel_lengths.clear(), cfg.sensitivity_dilations.clear();
    cfg.sweep = sweep.sweep();
    const auto write_tables = [&] {
      study::write_path_tables(cfg.out_dir + "/paths.csv", cfg.out_dir, tables, cfg.fields);
      if (!no_sensitivity)
        study::write_sensitivity_tables(cfg.out_dir + "/paths_sensitivity.csv", cfg.out_dir, tables);
      if (cfg.queries > 0) study::write_query_tables(cfg.out_dir + "/paths_queries.csv", tables, cfg.queries_alpha);
    };
    return app::run_study("path_study", sweep, cfg.sweep, cfg.out_dir, tables_only,
                          {[&] { return study::path_study_units(cfg); }, [&] { return study::run_path_study(cfg); },
                           write_tables, cfg.out_dir + "/paths.csv"});
  });
}

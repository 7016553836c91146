// The online survey study driver (docs/design.md §4.11, beyond the paper): per
// field, kernel and survey strategy, an online survey flown leg by leg, its
// stopping rule and its A* plan scored on the truth -> survey_study.csv,
// survey_tracks.csv, and the tables and curves of survey_summary.hpp.
#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>

#include "safepath/app/cli.hpp"
#include "safepath/core/progress.hpp"
#include "safepath/core/text.hpp"
#include "safepath/online/strategy.hpp"
#include "safepath/scenario/family.hpp"
#include "safepath/study/report/survey_tables.hpp"
#include "safepath/study/run/survey_study.hpp"
#include "safepath/study/analysis/survey_summary.hpp"

using namespace safepath;

int main(int argc, char** argv) {
  study::SurveyStudyConfig cfg;
  cfg.jobs = 2;
  bool quick = false, tables_only = false;
  std::string tables = "reports/tables";
  std::string strategy_help;
  for (const auto& n : online::strategy_names())
    strategy_help += "; " + n + ": " + online::strategy_info(n).description;
  CLI::App app{"Online surveys that stop when the safe path is known, against the full lawnmower (beyond the paper)."};
  app.add_option("--scenarios", cfg.scenarios, "Scenarios: ids a-h, real fields by name, or paths to .asc/.json files, comma-separated")
      ->delimiter(',')->capture_default_str();
  cfg.scenario_dir = SAFEPATH_TREE_SCENARIO_DIR;
  app.add_option("--scenario-dir", cfg.scenario_dir, "Folder where the ids a-h resolve")->capture_default_str();
  app.add_option("--kernels", cfg.kernels, "GP kernels, comma-separated: names or expressions (README, Add a kernel)")
      ->delimiter(',')->capture_default_str();
  app.add_option("--strategies", cfg.strategies, "Survey strategies, comma-separated" + strategy_help)
      ->delimiter(',')->capture_default_str()->check(app::one_of(online::strategy_names(), "survey strategies"));
  app.add_option("--seeds", cfg.seeds,
                 "Seeds (sensor noise, refit halves, posterior draws; with --fields realisations also the family "
                 "realisation), comma-separated or ranges such as 1-5; a fixed field runs at the first seed only")
      ->delimiter(',')->capture_default_str();
  std::string fields_text = scenario::to_string(cfg.fields);
  app.add_option("--fields", fields_text,
                 "realisations: seed k runs on realisation k of each family a-h; fixed: the committed grids")
      ->check(app::one_of({"realisations", "fixed"}, "field modes"))->capture_default_str();
  app.add_option("--epsilon", cfg.rule.epsilon,
                 "Stopping rule: the plan's posterior probability of crossing an obstacle must be below this")
      ->check(app::above_at_most(0, 1))->capture_default_str();
  app.add_option("--delta", cfg.rule.delta,
                 "Stopping rule: the plan's relative cost spread (sd / mean over posterior draws) must be below this")
      ->check(app::positive())->capture_default_str();
  app.add_option("--sensed", cfg.rule.sensed,
                 "Stopping rule: at least this share of the plan's corridor (within the dilation) must have been "
                 "sensed (0: not asked, the rule before this clause)")
      ->check(app::number_in(0, 1))->capture_default_str();
  app.add_option("--kappas", cfg.kappas,
                 "Risk-aware plans at the stop and the end (survey_risk.csv): A* on mu + kappa*sigma for each kappa, "
                 "beside the plan on the mean (default first: the one-sided 95 % quantile; at most 8)")
      ->delimiter(',')->check(app::non_negative())->capture_default_str();
  app.add_option("--budget-fraction", cfg.budget_fraction,
                 "Strategies other than the lawnmower fly to this share of the full lawnmower's survey distance "
                 "(their traces go past the stop, so other rules can be read off them)")
      ->check(app::above_at_most(0, 1))->capture_default_str();
  app.add_option("--draws", cfg.draws, "Joint posterior draws along the plan per leg")
      ->check(app::whole_in(2, app::kMaxDraws))->capture_default_str();
  app.add_option("--bin", cfg.survey.bin_size_m, "Bin size of the GP observations, m")->check(app::spacing())->capture_default_str();
  app.add_option("--out", cfg.out_dir, "Folder for survey_study.csv, survey_tracks.csv and the resume state units/")
      ->capture_default_str();
  app.add_option("--tables", tables, "Folder for survey_study.md and its CSVs")->capture_default_str();
  app.add_option("--jobs", cfg.jobs, "Units of work run in parallel")->check(app::jobs())->capture_default_str();
  app.add_option("--gp-threads", cfg.gp_threads,
                 "OpenBLAS threads per unit (0 = cores / --jobs); outputs are byte-identical at equal counts")
      ->check(app::jobs(0))->capture_default_str();
  app.add_flag("--quick", quick, "Reduced preset for a first look (10 m bins, 64 draws, traces to a quarter of the lawnmower)");
  app.add_flag("--tables-only", tables_only, "Compute nothing: write the tables anew from the survey_study.csv in --out");
  app::SweepFlags sweep;
  sweep.add_to(app);
  SAFEPATH_CLI_PARSE(app, argc, argv);

  return app::guarded_main("survey_study", [&] {
    cfg.fields = scenario::field_mode_named(fields_text);
    if (quick) {
      if (app.count("--bin") == 0) cfg.survey.bin_size_m = 10.0;
      if (app.count("--draws") == 0) cfg.draws = 64;
      if (app.count("--budget-fraction") == 0) cfg.budget_fraction = 0.25;
    }
    cfg.sweep = sweep.sweep();
    const study::SurveySummaryOptions summary{cfg.rule};
    return app::run_study("survey_study", sweep, cfg.sweep, cfg.out_dir, tables_only,
                          {[&] { return study::survey_study_units(cfg); }, [&] { return study::run_survey_study(cfg); },
                           [&] { study::write_survey_tables(cfg.out_dir, tables, summary); },
                           cfg.out_dir + "/survey_study.csv, " + tables + "/survey_study.md"});
  });
}

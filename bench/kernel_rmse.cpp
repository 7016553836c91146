// The kernel study driver (paper Fig. 2, Fig. 3 and the appendix RMSE curves):
// RMSE vs survey turn for every scenario × kernel × seed, the predicted fields
// after 36 turns, the ranking table and the paper's kernel claims.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "safepath/scenario/family.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/app/cli.hpp"
#include "safepath/core/progress.hpp"
#include "safepath/study/analysis/kernel_ranking.hpp"
#include "safepath/study/report/kernel_tables.hpp"
#include "safepath/study/report/regret_tables.hpp"
#include "safepath/study/run/kernel_study.hpp"
#include "safepath/study/analysis/regret_summary.hpp"
#include "safepath/study/report/query_tables.hpp"

using namespace safepath;

int main(int argc, char** argv) {
  study::KernelStudyConfig cfg;
  cfg.jobs = 2;
  std::string tables = "reports/tables";
  bool quick = false, list_kernels = false;
  std::string known;
  for (const auto& k : gp::kernel_names()) known += (known.empty() ? "" : ", ") + k;
  // Split by the registry, not by CLI11: commas inside an expression's
  // parentheses do not separate kernels.
  const auto joined = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& k : v) s += (s.empty() ? "" : ",") + k;
    return s;
  };
  std::string kernels_text = joined(cfg.kernels), snapshot_text = joined(cfg.snapshot_kernels);

  CLI::App app{"RMSE of GP models of seabed complexity vs lawnmower survey turn, per kernel (docs/design.md §4.2-4.3)."};
  app.add_option("--scenarios", cfg.scenarios, "Scenarios: ids a-h or paths to .asc/.json files, comma-separated")
      ->delimiter(',')->capture_default_str();
  cfg.scenario_dir = SAFEPATH_TREE_SCENARIO_DIR;
  app.add_option("--scenario-dir", cfg.scenario_dir, "Folder where the ids a-h resolve")->capture_default_str();
  app.add_option("--kernels", kernels_text,
                 "Kernels, comma-separated: known names (" + known +
                     ") or expressions of them, e.g. sum(scale(matern3),scale(matern5)),prod(scale(se),matern1) "
                     "(README, Add a kernel); quote the list in a shell")
      ->capture_default_str();
  app.add_option("--seeds", cfg.seeds, "Seeds (sensor noise and the random halves of refits), comma-separated or ranges such as 1-5")
      ->delimiter(',')->capture_default_str();
  std::string fields_text = scenario::to_string(cfg.fields);
  app.add_option("--fields", fields_text,
                 "realisations: study seed k runs on realisation k of each family a-h (a new field per seed); "
                 "fixed: every seed on the committed grid (the seeds change only the noise)")
      ->check(app::one_of({"realisations", "fixed"}, "field modes"))->capture_default_str();
  app.add_option("--turns", cfg.turns, "Survey turns to run (0 = the whole survey)")->check(app::whole_at_least(0))->capture_default_str();
  app.add_option("--eval-every", cfg.eval_every, "Record RMSE every N turns (turn 1 and the last always)")
      ->check(app::whole_at_least(1))->capture_default_str();
  app.add_option("--bin", cfg.survey.bin_size_m, "Bin size of the GP observations, m")->check(app::spacing())->capture_default_str();
  bool raw_samples = false;
  app.add_flag("--raw-samples", raw_samples, "Every sonar sample, unbinned (instead of --bin); needs --inference vecchia");
  app::InferenceFlags inference;
  inference.add_to(app);
  // Sensitivity variants of the paper's method (docs/design.md §4.3, nn); the
  // defaults are the paper's. Checked after parsing (study::parse_*), so a bad
  // value is one line naming the flag, the value and what was expected.
  std::string input_frame = "raw", refit_box = "3";
  app.add_option("--input-frame", input_frame,
                 "GP input coordinates: raw (the field's metres, the paper's) or centred (centred on the field, "
                 "its longer side mapped to [-1, 1]; lengths start at 10 m in that unit)")
      ->capture_default_str();
  app.add_option("--refit-box", refit_box,
                 "Each refit keeps every hyperparameter in [old/f, f*old]: f > 1 (3 = the paper's +-200 %) or none")
      ->capture_default_str();
  std::string prediction = "kernel";
  app.add_option("--prediction", prediction,
                 "Grid prediction: kernel (each kernel's own: the local GP on 10 neighbours for nn, kernels.def) or "
                 "exact (the exact GP for every kernel)")
      ->capture_default_str();
  app.add_option("--max-estimation-points", cfg.max_estimation_points,
                 "Each re-estimation on at most N points of its random half (0 = the whole half, the paper's); "
                 "every point is still conditioned on")
      ->check(app::whole_at_least(0))->capture_default_str();
  app.add_option("--lane-spacing", cfg.survey.lane_spacing_m, "Distance between survey legs, m")->check(app::spacing())->capture_default_str();
  app.add_option("--snapshot-turn", cfg.snapshot_turn, "Save the predicted field after this turn")->check(app::whole_at_least(1))->capture_default_str();
  app.add_option("--snapshot-kernels", snapshot_text, "Kernels whose predicted fields are saved, as --kernels")
      ->capture_default_str();
  app.add_option("--out", cfg.out_dir, "Folder for kernel_rmse.csv, fields/ and the resume state units/")->capture_default_str();
  app.add_option("--tables", tables, "Folder for kernel_ranking.{md,csv} and kernel_claims.{md,csv}")->capture_default_str();
  app.add_option("--jobs", cfg.jobs, "Units of work run in parallel")->check(app::jobs())->capture_default_str();
  app.add_option("--gp-threads", cfg.gp_threads,
                 "OpenBLAS threads per unit (0 = cores / --jobs); outputs are byte-identical at equal counts")
      ->check(app::jobs(0))->capture_default_str();
  std::vector<int> regret_turns;
  bool no_regret = false;
  app.add_option("--regret-turns", regret_turns,
                 "Survey turns at which the regret study plans on the GP field, strictly increasing (the last turn is "
                 "always one; default 6,12,18,24,36)")
      ->delimiter(',');
  app.add_option("--regret-alphas", cfg.regret.alphas, "Alphas of the regret study, comma-separated")
      ->delimiter(',')->capture_default_str();
  app.add_option("--regret-planners", cfg.regret.planners, "Planners of the regret study: astar, rrtstar (slower)")
      ->delimiter(',')->capture_default_str();
  app.add_option("--regret-queries", cfg.regret.queries,
                 "Queries 0..N-1 of each field planned by A* at --regret-queries-alpha at every checkpoint, beside "
                 "the straight and prior baselines (kernel_regret_queries.csv); 0 = off")
      ->check(app::whole_in(0, 16))->capture_default_str();
  app.add_option("--regret-queries-alpha", cfg.regret.queries_alpha, "Alpha of the queries' plans")
      ->check(app::non_negative())->capture_default_str();
  app.add_option("--regret-kappa", cfg.regret.kappa,
                 "The queries' risk-aware plans beside the plan on the mean: A* on mu + kappa*sigma at every "
                 "checkpoint (default: the one-sided 95 % quantile)")
      ->check(app::non_negative())->capture_default_str();
  app.add_option("--regret-kappa-sensitivity", cfg.regret.kappa_sensitivity,
                 "Further kappas of the risk-aware plans, after the full survey only (at most 8)")
      ->delimiter(',')->check(app::non_negative())->capture_default_str();
  app.add_option("--regret-iterations", cfg.regret.rrt_iterations, "RRT* iteration budget of the regret study")
      ->check(app::iterations())->capture_default_str();
  app.add_flag("--no-regret", no_regret, "Skip the regret study (no kernel_regret.csv)");
  bool tables_only = false;
  app.add_flag("--tables-only", tables_only,
               "Compute nothing: write the tables (and their summaries) anew from the kernel_rmse.csv and "
               "kernel_regret.csv already in --out");
  app.add_flag("--quick", quick, "Reduced preset for a first look (10 m bins, RMSE every 4th turn)");
  app.add_flag("--verbose", cfg.verbose, "A progress line per recorded turn, not only per unit");
  app::SweepFlags sweep;
  sweep.add_to(app);
  app.add_flag("--list-kernels", list_kernels,
               "Print the registered kernels (or with --kernels, those) as CSV: name (the spelling in CSVs and file "
               "names), label, local_k, stationary, structure, hyperparameters; then exit");
  SAFEPATH_CLI_PARSE(app, argc, argv);

  return app::guarded_main("kernel_rmse", [&] {
    cfg.fields = scenario::field_mode_named(fields_text);
    cfg.kernels = app::kernel_list(kernels_text, "--kernels");
    cfg.snapshot_kernels = app::kernel_list(snapshot_text, "--snapshot-kernels", true);
    if (list_kernels) {
      std::cout << gp::kernels_csv(app.count("--kernels") ? gp::parse_kernel_list(kernels_text, "--kernels")
                                                          : gp::registered_kernels());
      return 0;
    }
    if (quick) {
      if (app.count("--bin") == 0) cfg.survey.bin_size_m = 10.0;
      if (app.count("--eval-every") == 0) cfg.eval_every = 4;
      if (app.count("--regret-iterations") == 0) cfg.regret.rrt_iterations = 1500;
    }
    cfg.input_frame = study::parse_input_frame(input_frame, "--input-frame");
    cfg.refit_box = study::parse_refit_box(refit_box, "--refit-box");
    if (prediction != "kernel" && prediction != "exact")
      throw core::InputError("--prediction", "'" + prediction + "'", "kernel or exact");
    cfg.exact_prediction = prediction == "exact";
    const gp::InferenceOptions how = inference.options();
    cfg.inference = how.method;
    cfg.vecchia = how.vecchia;
    if (raw_samples) {
      if (app.count("--bin")) throw core::InputError("--raw-samples", "with --bin", "one of the two");
      if (how.method != gp::InferenceMethod::Vecchia)
        throw core::InputError("--raw-samples", "--inference", "vecchia (an exact GP on every sample is O(n^3) in "
                                                             "hundreds of thousands of samples)");
      cfg.survey.bin_size_m = 0.0;
    }
    cfg.snapshot_turn_given = app.count("--snapshot-turn") > 0;
    cfg.regret_enabled = !no_regret;
    if (!regret_turns.empty()) cfg.regret.turns = regret_turns, cfg.regret.turns_given = true;
    cfg.sweep = sweep.sweep();
    const auto write_tables = [&] {
      study::write_kernel_tables(cfg.out_dir + "/kernel_rmse.csv", tables, cfg.fields);
      if (cfg.regret_enabled)
        study::write_regret_tables(cfg.out_dir + "/kernel_regret.csv", cfg.out_dir, tables, cfg.fields);
      if (cfg.regret_enabled && cfg.regret.queries > 0)
        study::write_regret_query_tables(cfg.out_dir + "/kernel_regret_queries.csv", tables, cfg.regret.queries_alpha);
    };
    return app::run_study("kernel_rmse", sweep, cfg.sweep, cfg.out_dir, tables_only,
                          {[&] { return study::kernel_study_units(cfg); }, [&] { return study::run_kernel_study(cfg); },
                           write_tables, cfg.out_dir + "/kernel_rmse.csv, " + tables + "/kernel_ranking.md"});
  });
}

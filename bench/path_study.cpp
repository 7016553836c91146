// The path study driver (paper §III, Figs. 4–8 and the appendix): GP field
// after the full survey → A* and RRT* for every α → the vessel follows every
// planned path → paths.csv with planned and executed metrics, plus polylines.
#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>

#include "gp/registry.hpp"
#include "io/cli.hpp"
#include "io/progress.hpp"
#include "study/path_study.hpp"
#include "study/path_summary.hpp"

using namespace safepath;

int main(int argc, char** argv) {
  study::PathStudyConfig cfg;
  cfg.jobs = 2;
  bool quick = false;
  std::string tables = "reports/tables";
  CLI::App app{"Safe paths on the GP-predicted field: A* and RRT* for each alpha, followed by the vessel simulator."};
  app.add_option("--scenarios", cfg.scenarios, "Scenarios: ids a-f or paths to .asc/.json files, comma-separated")
      ->delimiter(',')->capture_default_str();
  app.add_option("--kernel", cfg.kernel, "GP kernel of the predicted field")->capture_default_str()->check(io::one_of(gp::kernel_names(), "kernels"));
  app.add_option("--alphas", cfg.alphas, "Weights of accumulated complexity (>= 0), comma-separated")
      ->delimiter(',')->capture_default_str();
  app.add_option("--planners", cfg.planners, "Planners: astar, rrtstar")->delimiter(',')->capture_default_str();
  app.add_option("--seeds", cfg.seeds, "Seeds (survey noise, GP refit halves, RRT* sampling), comma-separated")
      ->delimiter(',')->capture_default_str();
  app.add_option("--iterations", cfg.rrt_iterations, "RRT* iteration budget")->check(io::whole_at_least(1))->capture_default_str();
  app.add_option("--bin", cfg.survey.bin_size_m, "Bin size of the GP observations, m")->check(io::positive())->capture_default_str();
  app.add_option("--vessel-length", cfg.vessel_length_m, "Hull length the vessel model is Froude-scaled to, m")
      ->check(io::positive())->capture_default_str();
  app.add_option("--out", cfg.out_dir, "Folder for paths.csv, paths/, fields/ and the resume state units/")->capture_default_str();
  app.add_option("--tables", tables, "Folder for paths.md, paths_summary.csv and path_claims.{md,csv}")->capture_default_str();
  app.add_option("--jobs", cfg.jobs, "Units of work run in parallel")->check(io::whole_at_least(1))->capture_default_str();
  app.add_flag("--quick", quick, "Reduced preset for a first look (10 m bins, 1500 RRT* iterations)");
  SAFEPATH_CLI_PARSE(app, argc, argv);

  return io::guarded_main("path_study", [&] {
    if (quick) {
      if (app.count("--bin") == 0) cfg.survey.bin_size_m = 10.0;
      if (app.count("--iterations") == 0) cfg.rrt_iterations = 1500;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const int computed = study::run_path_study(cfg);
    study::write_path_tables(cfg.out_dir + "/paths.csv", cfg.out_dir, tables);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cerr << "path_study: " << computed << " units computed in " << io::format_duration(s) << "; " << cfg.out_dir
              << "/paths.csv\n";
    return 0;
  });
}

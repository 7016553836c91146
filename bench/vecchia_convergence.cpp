// vecchia_convergence: the Vecchia GP against the exact one as the number of
// neighbours m grows, on the complete binned survey of one scenario
// (study/run/vecchia_convergence.hpp). Writes <out>/vecchia_convergence.csv and
// <tables>/vecchia_convergence.md.
#include <CLI/CLI.hpp>
#include <iostream>

#include "safepath/gp/parallel.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/app/cli.hpp"
#include "safepath/core/text.hpp"
#include "safepath/scenario/scenario.hpp"
#include "safepath/study/run/vecchia_convergence.hpp"

using namespace safepath;

int main(int argc, char** argv) {
  study::ConvergenceConfig cfg;
  std::string scenario_id = "b", scenario_dir = SAFEPATH_TREE_SCENARIO_DIR, out = "reports/data", tables = "reports/tables",
              kernels_text = core::join(cfg.kernels, ","), ordering = "maxmin";
  int threads = 0;
  CLI::App app{"Vecchia against the exact GP for m neighbours, per kernel, on a complete binned survey: NLML, RMSE of the "
               "predicted grid and the time of one NLML + gradient (hyperparameters estimated once, by the exact GP)."};
  app.add_option("--scenario", scenario_id, "Scenario: an id a-h or a path to a .asc/.json file")->capture_default_str();
  app.add_option("--scenario-dir", scenario_dir, "Folder where the ids a-h resolve")->capture_default_str();
  app.add_option("--kernels", kernels_text, "Kernels, comma-separated (expressions too; quote them)")->capture_default_str();
  app.add_option("--neighbours", cfg.neighbours, "The values of m, comma-separated")
      ->delimiter(',')
      ->capture_default_str()
      ->check(app::whole_in(1, app::kMaxNeighbours));
  app.add_option("--ordering", ordering, "maxmin or random")->capture_default_str()->check(app::one_of({"maxmin", "random"}, "orderings"));
  app.add_option("--bin", cfg.survey.bin_size_m, "Bin size of the observations, m")->capture_default_str()->check(app::spacing());
  app.add_option("--seed", cfg.seed, "Sensor noise, the random half and a random ordering")->capture_default_str();
  app.add_option("--threads", threads, "Threads for the GP (0 = all cores)")->capture_default_str()->check(app::jobs(0));
  app.add_option("--out", out, "Folder for vecchia_convergence.csv")->capture_default_str();
  app.add_option("--tables", tables, "Folder for vecchia_convergence.md")->capture_default_str();
  SAFEPATH_CLI_PARSE(app, argc, argv);

  return app::guarded_main("vecchia_convergence", [&] {
    cfg.kernels = app::kernel_list(kernels_text, "--kernels");
    cfg.ordering = gp::parse_ordering(ordering, "--ordering");
    gp::set_threads(threads);
    const app::OutputLock lock(out, "vecchia_convergence");
    const scenario::Scenario s = scenario::load_study_field(scenario_id, cfg.seed, scenario_dir);  // seed k: realisation k
    const auto rows = study::vecchia_convergence(s.truth, cfg);
    study::write_convergence(rows, out + "/vecchia_convergence.csv", tables + "/vecchia_convergence.md");
    std::cerr << "vecchia_convergence: " << rows.size() << " rows; " << out << "/vecchia_convergence.csv, " << tables
              << "/vecchia_convergence.md\n";
    return 0;
  });
}

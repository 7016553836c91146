// Runs the lawnmower survey (docs/design.md §4.2) over a scenario and writes the binned
// GP observations, a per-turn summary and the coverage mask.
#include <CLI/CLI.hpp>
#include <iostream>

#include "safepath/field/esri_ascii.hpp"
#include "safepath/app/cli.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/scenario/scenario.hpp"
#include "safepath/survey/lawnmower.hpp"

using namespace safepath;

int main(int argc, char** argv) {
  CLI::App app{"Simulate an AUV lawnmower survey with side-scan sonar over a scenario."};
  std::string spec = "b";
  std::string scenario_dir = SAFEPATH_TREE_SCENARIO_DIR;
  std::string out = "reports/survey";
  int turns = 0;
  survey::SurveyConfig cfg;
  app.add_option("--scenarios", spec, "Scenario: id a-h, or a path to a .asc or scenario .json")->capture_default_str();
  app.add_option("--scenario-dir", scenario_dir, "Folder where the ids a-h resolve")->capture_default_str();
  app.add_option("--turns", turns, "Legs to run (0 = the whole survey)")->capture_default_str()->check(app::whole_at_least(0));
  app.add_option("--seeds", cfg.seed, "Seed of the sensor noise")->capture_default_str();
  app.add_option("--lane-spacing", cfg.lane_spacing_m, "Distance between legs, m")->capture_default_str()->check(app::spacing());
  app.add_option("--bin", cfg.bin_size_m, "Bin size for the GP observations, m")->capture_default_str()->check(app::spacing());
  app.add_option("--min-range", cfg.min_range_m, "Sonar near range (occlusion), m")->capture_default_str()->check(app::metres());
  app.add_option("--max-range", cfg.max_range_m, "Sonar maximum range, m")->capture_default_str()->check(app::metres(false));
  app.add_option("--out", out, "Output folder")->capture_default_str();
  SAFEPATH_CLI_PARSE(app, argc, argv);

  return app::guarded_main("survey", [&] {
    const app::OutputLock lock(out, "survey");
    const scenario::Scenario s = scenario::load_study_field(spec, cfg.seed, scenario_dir);  // seed k: realisation k
    survey::LawnmowerSurvey sv(s.truth, cfg);
    const int last = survey::last_turn(turns, sv.num_legs(), s.id);
    io::CsvWriter summary(out + "/survey_" + s.id + "_turns.csv",
                          {"scenario", "seed", "turn", "leg_x_m", "n_samples", "n_obs", "covered_fraction"});
    while (sv.turns_done() < last) {
      sv.advance();
      const auto& cov = sv.coverage().values();
      double covered = 0;
      for (double v : cov) covered += v;
      summary.row(s.id, static_cast<unsigned long long>(cfg.seed), sv.turns_done(), sv.leg_x(sv.turns_done() - 1),
                  static_cast<unsigned long>(sv.samples().size()), static_cast<long>(sv.observations().size()),
                  covered / static_cast<double>(cov.size()));
    }
    const survey::Observations obs = sv.observations();
    io::CsvWriter table(out + "/survey_" + s.id + "_observations.csv", {"x_m", "y_m", "value", "n_samples"});
    for (Eigen::Index i = 0; i < obs.size(); ++i) table.row(obs.X(i, 0), obs.X(i, 1), obs.y(i), obs.count[i]);
    summary.commit();
    table.commit();
    field::write_asc(out + "/survey_" + s.id + "_coverage.asc", sv.coverage());
    std::cerr << "survey " << s.id << ": " << last << " of " << sv.num_legs() << " legs, " << sv.samples().size()
              << " sonar samples, " << obs.size() << " binned observations -> " << out << "\n";
    return 0;
  });
}

// Claim K3 under the sensitivity variants of nn (docs/design.md §4.3, nn):
// the main kernel study's kernel_rmse.csv and, per variant, an nn-only run's,
// into tables/nn_sensitivity.{md,csv}.
#include <CLI/CLI.hpp>
#include <iostream>

#include "safepath/app/cli.hpp"
#include "safepath/study/run/nn_sensitivity.hpp"

using namespace safepath;

int main(int argc, char** argv) {
  std::string main_csv, tables = "reports/tables";
  std::vector<std::string> variant_specs;
  CLI::App app{"Claim K3 with nn's rows from sensitivity variants (docs/design.md §4.3, nn)."};
  app.add_option("--main", main_csv, "The main kernel study's kernel_rmse.csv (every kernel)")->required();
  app.add_option("--variant", variant_specs,
                 "name=path of an nn-only kernel_rmse.csv run with the main run's scenarios, seeds and turns; "
                 "repeatable")
      ->required();
  std::string fields_text = "realisations";
  app.add_option("--tables", tables, "Folder for nn_sensitivity.{md,csv} and nn_fields_readings.{md,csv}")
      ->capture_default_str();
  app.add_option("--fields", fields_text, "How the runs took their fields (as their --fields): K3 over fields reads them so")
      ->check(app::one_of({"realisations", "fixed"}, "field modes"))
      ->capture_default_str();
  SAFEPATH_CLI_PARSE(app, argc, argv);
  return app::guarded_main("nn_sensitivity", [&] {
    std::vector<study::NnVariant> variants;
    for (const auto& spec : variant_specs) {
      const auto eq = spec.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
        throw core::InputError("--variant", "'" + spec + "'", "name=path to a kernel_rmse.csv");
      variants.push_back({spec.substr(0, eq), spec.substr(eq + 1)});
    }
    study::write_nn_sensitivity(main_csv, variants, tables, scenario::field_mode_named(fields_text));
    std::cerr << "nn_sensitivity: " << tables << "/nn_sensitivity.md\n";
    return 0;
  });
}

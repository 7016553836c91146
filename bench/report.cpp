// Assembles REPORT.md from what the pipeline wrote into a reports folder.
#include <CLI/CLI.hpp>
#include <iostream>

#include "safepath/app/cli.hpp"
#include "safepath/study/report/report.hpp"

int main(int argc, char** argv) {
  std::string dir = "reports";
  CLI::App app{"Write REPORT.md (figures, tables, claims, provenance) for a reports folder."};
  app.add_option("--out", dir, "Reports folder (holds figures/, tables/, data/, manifest.json)")->capture_default_str();
  SAFEPATH_CLI_PARSE(app, argc, argv);
  return safepath::app::guarded_main("report", [&] {
    safepath::study::write_report(dir);
    std::cerr << "report: " << dir << "/REPORT.md\n";
    return 0;
  });
}

// The path study's runs as OMPL benchmark logs (study/report/ompl_benchmark_log.hpp)
// from an existing data folder, without rerunning the study: DATA/paths.csv
// and DATA/paths_timing.csv -> DATA/ompl/<scenario>_alpha<alpha>.log, the same
// bytes path_study writes. `make arena` runs it before ompl_benchmark_statistics.
#include <CLI/CLI.hpp>
#include <iostream>

#include "safepath/app/cli.hpp"
#include "safepath/study/report/ompl_benchmark_log.hpp"

using namespace safepath;

int main(int argc, char** argv) {
  std::string data = "reports/data", out;
  CLI::App app{"Writes the path study's runs (paths.csv, paths_timing.csv) as ompl::tools::Benchmark log files."};
  app.add_option("--data", data, "Folder holding the path study's paths.csv and paths_timing.csv")->capture_default_str();
  app.add_option("--out", out, "Folder for the .log files (default DATA/ompl)");
  SAFEPATH_CLI_PARSE(app, argc, argv);

  return app::guarded_main("ompl_log", [&] {
    if (out.empty()) out = data + "/ompl";
    const app::OutputLock lock(out, "ompl_log");
    const auto logs = study::write_ompl_benchmark_logs(data + "/paths.csv", data + "/paths_timing.csv", out);
    std::cerr << "ompl_log: " << logs.size() << " experiment logs in " << out << "\n";
    return 0;
  });
}

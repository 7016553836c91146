// Writes the provenance manifest of a reproduction run (docs/design.md §4.6): the build
// and machine facts from the library, plus what the pipeline passes in:
// settings, seeds and the wall time of each stage.
#include <CLI/CLI.hpp>
#include <iostream>

#include "safepath/io/atomic_file.hpp"
#include "safepath/io/cli.hpp"
#include "safepath/io/error.hpp"
#include "safepath/io/manifest.hpp"

using namespace safepath;

namespace {

// "key=value" → (key, value); value kept as a number when it is one.
std::pair<std::string, nlohmann::json> key_value(const std::string& flag, const std::string& kv) {
  const auto eq = kv.find('=');
  if (eq == std::string::npos || eq == 0) throw io::InputError(flag, "'" + kv + "'", "key=value");
  const std::string key = kv.substr(0, eq), value = kv.substr(eq + 1);
  char* end = nullptr;
  const double num = std::strtod(value.c_str(), &end);
  if (!value.empty() && end == value.c_str() + value.size()) return {key, num};
  return {key, value};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Write manifest.json: git commit, build, libraries, machine, and the run's settings and stage times."};
  std::string out = "reports/manifest.json";
  std::vector<std::string> settings, stages;
  std::string seeds;
  double wall = 0;
  std::string source = SAFEPATH_SOURCE_DIR;
  app.add_option("--out", out, "Manifest path")->capture_default_str();
  app.add_option("--source", source, "The checkout whose git commit the manifest names")->capture_default_str();
  app.add_option("--setting", settings, "A setting of the run, key=value (repeatable)");
  app.add_option("--stage", stages, "Wall time of a stage in seconds, name=seconds (repeatable, in order)");
  app.add_option("--seeds", seeds, "Seeds used by the run");
  app.add_option("--wall", wall, "Total wall time, s");
  SAFEPATH_CLI_PARSE(app, argc, argv);
  return io::guarded_main("manifest", [&] {
    nlohmann::json m = io::environment_manifest(source);
    m["settings"] = nlohmann::json::object();
    for (const auto& s : settings) {
      auto [k, v] = key_value("--setting", s);
      m["settings"][k] = v;
    }
    m["stages"] = nlohmann::json::array();
    for (const auto& s : stages) {
      auto [k, v] = key_value("--stage", s);
      m["stages"].push_back({{"stage", k}, {"wall_s", v}});
    }
    m["seeds"] = seeds;
    m["wall_s"] = wall;
    io::write_file_atomically(out, m.dump(2) + "\n");
    return 0;
  });
}

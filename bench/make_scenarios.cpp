// Generates the six synthetic scenarios a–f (docs/design.md §4.1) as .asc grids plus
// scenario .json files. With --check, compares against the files on disk and
// fails if any byte differs (the committed scenarios must be reproducible).
#include <CLI/CLI.hpp>
#include <iostream>

#include "safepath/field/esri_ascii.hpp"
#include "safepath/io/atomic_file.hpp"
#include "safepath/io/cli.hpp"
#include "safepath/scenario/generator.hpp"
#include "safepath/scenario/scenario.hpp"

using namespace safepath;

int main(int argc, char** argv) {
  CLI::App app{"Generate the built-in synthetic seabed-complexity scenarios a-f."};
  std::string out = SAFEPATH_TREE_SCENARIO_DIR;
  std::string ids = "abcdef";
  int size = 256;
  bool check = false;
  app.add_option("--out", out, "Folder for <id>.asc and <id>.json")->capture_default_str();
  app.add_option("--scenarios", ids, "Scenario ids to generate, e.g. 'ac'")->capture_default_str();
  app.add_option("--size", size, "Grid cells per side (1 m cells)")->capture_default_str()->check(io::whole_in(8, 4096));
  app.add_flag("--check", check, "Do not write; exit 1 if the files in --out differ from a fresh generation");
  SAFEPATH_CLI_PARSE(app, argc, argv);

  return io::guarded_main("make_scenarios", [&] {
    int differing = 0;
    for (char id : ids) {
      const auto& info = scenario::builtin_scenario(id);
      scenario::Scenario s;
      s.id = std::string(1, id);
      s.name = info.name;
      s.truth = scenario::generate_scenario(id, size, size, 1.0);
      scenario::set_default_start_goal(s);
      const std::string asc = field::format_asc(s.truth);
      const std::string json = scenario::scenario_json(s, s.id + ".asc").dump(2) + "\n";
      const std::string base = out + "/" + s.id;
      if (check) {
        for (const auto& [path, text] : {std::pair{base + ".asc", asc}, std::pair{base + ".json", json}}) {
          std::string disk;
          try {
            disk = io::read_file(path);
          } catch (const std::exception&) {
          }
          if (disk != text) {
            std::cerr << "make_scenarios: " << path << " differs from a fresh generation\n";
            ++differing;
          }
        }
      } else {
        io::write_file_atomically(base + ".asc", asc);
        io::write_file_atomically(base + ".json", json);
        std::cerr << "scenario " << id << " (" << info.name << "): " << base << ".asc\n";
      }
    }
    if (check && differing == 0) std::cerr << "make_scenarios: all scenarios reproduce byte for byte\n";
    return differing == 0 ? 0 : 1;
  });
}

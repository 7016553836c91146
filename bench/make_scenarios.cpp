// Generates the six synthetic scenario families a–f (docs/design.md §4.1):
// realisation 1 as the committed .asc grids plus scenario .json files, any
// other realisation as <id>_r<k>.asc. With --check, writes nothing and fails
// if a regeneration differs: realisation 1 from the files on disk, the others
// from the hashes a run's manifest recorded (--manifest) or, without one,
// from a second generation (the same bytes twice).
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "safepath/field/esri_ascii.hpp"
#include "safepath/io/atomic_file.hpp"
#include "safepath/io/cli.hpp"
#include "safepath/io/error.hpp"
#include "safepath/scenario/generator.hpp"
#include "safepath/scenario/scenario.hpp"

using namespace safepath;

namespace {

// "1-5", "1,3,7" or a mix ("1-3,9"): realisations, each at least 1.
std::vector<std::uint64_t> parse_realisations(const std::string& text) {
  std::vector<std::uint64_t> out;
  const io::InputError bad("--realisations", "'" + text + "'", "realisations >= 1 as a list such as 1-5 or 1,3,7");
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string item = text.substr(at, comma - at);
    const std::size_t dash = item.find('-');
    auto number = [&](const std::string& s) {
      if (s.empty() || s.size() > 18 || s.find_first_not_of("0123456789") != std::string::npos) throw bad;
      const std::uint64_t v = std::stoull(s);
      if (v < 1) throw bad;
      return v;
    };
    const std::uint64_t lo = number(dash == std::string::npos ? item : item.substr(0, dash));
    const std::uint64_t hi = dash == std::string::npos ? lo : number(item.substr(dash + 1));
    if (hi < lo || hi - lo > 100000) throw bad;
    for (std::uint64_t r = lo; r <= hi; ++r) out.push_back(r);
    at = comma + 1;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Generate the synthetic seabed-complexity scenario families a-f (realisation 1: the committed grids)."};
  std::string out = SAFEPATH_TREE_SCENARIO_DIR;
  std::string ids = "abcdef";
  std::string realisations_text = "1";
  std::string manifest_path;
  int size = 256;
  bool check = false;
  app.add_option("--out", out, "Folder for <id>.asc and <id>.json (realisation 1) and <id>_r<k>.asc")->capture_default_str();
  app.add_option("--scenarios", ids, "Scenario family ids to generate, e.g. 'ac'")->capture_default_str();
  app.add_option("--realisations", realisations_text,
                 "Realisations, e.g. 1-5 or 1,3 (study seed k runs on realisation k)")->capture_default_str();
  app.add_option("--size", size, "Grid cells per side (1 m cells)")->capture_default_str()->check(io::whole_in(8, 4096));
  app.add_flag("--check", check, "Do not write; exit 1 if a fresh generation differs (see --manifest)");
  app.add_option("--manifest", manifest_path,
                 "With --check: a run's manifest.json, whose realisation hashes realisations >= 2 must match");
  SAFEPATH_CLI_PARSE(app, argc, argv);

  return io::guarded_main("make_scenarios", [&] {
    const std::vector<std::uint64_t> realisations = parse_realisations(realisations_text);
    nlohmann::json manifest;
    if (!manifest_path.empty()) {
      if (!check) throw io::InputError("--manifest", manifest_path, "--check beside it (a manifest is only compared with)");
      try {
        manifest = nlohmann::json::parse(io::read_file(manifest_path));
      } catch (const nlohmann::json::exception& e) {
        throw io::InputError(manifest_path, "JSON", std::string("valid JSON (") + e.what() + ")");
      }
    }
    int differing = 0, compared = 0;
    auto differs = [&](const std::string& what) {
      std::cerr << "make_scenarios: " << what << " differs from a fresh generation\n";
      ++differing;
    };
    for (char id : ids) {
      const auto& info = scenario::builtin_scenario(id);
      for (std::uint64_t r : realisations) {
        const field::Field truth = scenario::generate_realisation(id, r, size, size, 1.0);
        const std::string asc = field::format_asc(truth);
        if (r == 1) {
          scenario::Scenario s;
          s.id = std::string(1, id);
          s.name = info.name;
          s.truth = truth;
          scenario::set_default_start_goal(s);
          const std::string json = scenario::scenario_json(s, s.id + ".asc").dump(2) + "\n";
          const std::string base = out + "/" + s.id;
          for (const auto& [path, text] : {std::pair{base + ".asc", asc}, std::pair{base + ".json", json}}) {
            if (!check) {
              io::write_file_atomically(path, text);
              continue;
            }
            std::string disk;
            try {
              disk = io::read_file(path);
            } catch (const std::exception&) {
            }
            ++compared;
            if (disk != text) differs(path);
          }
          if (!check) std::cerr << "scenario " << id << " (" << info.name << "): " << base << ".asc\n";
          continue;
        }
        const std::string label = std::string(1, id) + " realisation " + std::to_string(r);
        const std::string path = out + "/" + std::string(1, id) + "_r" + std::to_string(r) + ".asc";
        if (!check) {
          io::write_file_atomically(path, asc);
          std::cerr << "scenario " << id << " (" << info.name << "), realisation " << r << ": " << path << "\n";
          continue;
        }
        ++compared;
        if (!manifest_path.empty()) {
          const auto& hashes = manifest.value("scenarios", nlohmann::json::object())
                                   .value(std::string(1, id), nlohmann::json::object())
                                   .value("realisation_hashes", nlohmann::json::object());
          const std::string key = std::to_string(r);
          if (!hashes.contains(key) || !hashes[key].is_string())
            throw io::InputError(manifest_path, "scenarios." + std::string(1, id) + ".realisation_hashes." + key,
                                 "the hash of realisation " + key + " (a run whose seeds include " + key + ")");
          if (hashes[key].get<std::string>() != truth.content_hash()) differs(label + " (hash in " + manifest_path + ")");
        } else if (field::format_asc(scenario::generate_realisation(id, r, size, size, 1.0)) != asc) {
          differs(label + " (generated twice)");
        }
      }
    }
    if (check && differing == 0)
      std::cerr << "make_scenarios: all " << compared << " scenario files and realisations reproduce byte for byte\n";
    return differing == 0 ? 0 : 1;
  });
}

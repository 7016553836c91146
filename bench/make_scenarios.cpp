// Generates the synthetic scenario families a–h (docs/design.md §4.1):
// realisation 1 as the committed .asc grids plus scenario .json files, any
// other realisation as <id>_r<k>.asc. With --check, writes nothing and fails
// if a regeneration differs: realisation 1 from the files on disk, the others
// from the hashes a run's manifest recorded (--manifest) or, without one,
// from a second generation (the same bytes twice).
// Each committed field gets its start-goal queries beside its grid
// (<id>.queries.csv, problem/queries.hpp), checked the same way.
// With --real, regenerates the real fields instead (scenarios/real/*.json, each
// with its recipe in "source") from the Debian packages that ship their data;
// --check checks those too. A package that is not installed is skipped, not
// an error: the committed .asc files serve without it.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "safepath/field/esri_ascii.hpp"
#include "safepath/field/resolution.hpp"
#include "safepath/core/atomic_file.hpp"
#include "safepath/app/cli.hpp"
#include "safepath/core/error.hpp"
#include "safepath/core/text.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/problem/queries.hpp"
#include "safepath/survey/survey_config.hpp"
#include "safepath/scenario/generator.hpp"
#include "safepath/scenario/real_field.hpp"
#include "safepath/scenario/scenario.hpp"

using namespace safepath;

namespace {

// The recipes: the listed .json files, else every <out>/real/*.json that has
// a "source" (one without is a user's field, its .asc made elsewhere).
std::vector<std::string> real_recipes(const std::string& out, const std::string& listed) {
  std::vector<std::string> jsons;
  if (!listed.empty()) {
    std::size_t at = 0;
    while (at <= listed.size()) {
      const std::size_t comma = std::min(listed.find(',', at), listed.size());
      jsons.push_back(listed.substr(at, comma - at));
      if (jsons.back().empty()) throw core::InputError("--real-sources", "'" + listed + "'", "a .json file per item, none empty");
      at = comma + 1;
    }
    app::check_distinct("--real-sources", jsons, [](const std::string& j) { return j; });
    return jsons;
  }
  const std::filesystem::path dir = std::filesystem::path(out) / "real";
  if (std::filesystem::is_directory(dir))
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".json" &&
          scenario::has_real_source(nlohmann::json::parse(core::read_file(e.path().string()), nullptr, false)))
        jsons.push_back(e.path().string());
  std::sort(jsons.begin(), jsons.end());
  return jsons;
}

// What a planner meets in the field (docs/design.md §4.1, Real fields): the
// share of cells above the planners' obstacle threshold, before and after
// their dilation, and the share of variance the survey's bins cannot hold.
std::string real_field_summary(const scenario::Scenario& s) {
  const field::Field& f = s.truth;
  const double bin_m = survey::SurveyConfig{}.bin_size_m;
  const field::Field dilated = plan::dilate_disc(f, plan::kDilationRadiusM);
  auto share = [](const field::Field& g) {
    return std::count_if(g.values().begin(), g.values().end(), [](double v) { return v > plan::kObstacleThreshold; }) /
           static_cast<double>(g.size());
  };
  return "obstacles (c > " + io::format_number(plan::kObstacleThreshold) + ") " + core::fixed(100 * share(f), 1) +
         " %, dilated by " + io::format_number(plan::kDilationRadiusM) + " m " +
         core::fixed(100 * share(dilated), 1) + " %; variance inside " + io::format_number(bin_m) + " m bins " +
         core::fixed(100 * field::sub_bin_variance_share(f, bin_m), 1) + " %; start " +
         core::fixed(dilated.sample(s.start.x, s.start.y), 3) + ", goal " + core::fixed(dilated.sample(s.goal.x, s.goal.y), 3) +
         " (dilated)";
}

// Writes `text` to `path`, or with `check` compares it with the file there;
// returns 1 if it differs (said on stderr), else 0.
int write_or_compare(const std::string& path, const std::string& text, bool check) {
  if (!check) {
    core::write_file_atomically(path, text);
    return 0;
  }
  std::string disk;
  try {
    disk = core::read_file(path);
  } catch (const std::exception&) {
  }
  if (disk == text) return 0;
  std::cerr << "make_scenarios: " << path << " differs from a fresh generation\n";
  return 1;
}

// A field's queries file as a fresh draw makes it (the file itself is not read).
std::string queries_text(const scenario::Scenario& s) { return problem::queries_csv(problem::draw_queries(s)); }

// Regenerates every recipe's field; with `check`, compares it with the
// committed .asc instead of writing. Returns how many differ.
int make_real_fields(const std::vector<std::string>& jsons, bool check) {
  int differing = 0;
  for (const std::string& json : jsons) {
    const scenario::RealSource source = scenario::read_real_source(json);
    const scenario::RealField made = scenario::make_real_field(source);
    if (made.absent) {
      std::cerr << "make_scenarios: " << source.id << ": " << made.missing << " not installed (package "
                << source.package << "): skipped\n";
      continue;
    }
    const std::string asc = field::format_asc(made.field);
    // The queries rest on the committed grid, not on the package: checked and written either way.
    if (check) {
      std::string disk;
      try {
        disk = core::read_file(source.grid_path);
      } catch (const std::exception&) {
      }
      if (disk != asc) {
        std::cerr << "make_scenarios: " << source.grid_path << " differs from a regeneration from " << source.package
                  << " (committed from version " << (source.package_version.empty() ? "?" : source.package_version)
                  << ")\n";
        ++differing;
      }
    } else {
      core::write_file_atomically(source.grid_path, asc);
      const auto& k = source.crop;
      std::cerr << "real field " << source.id << " (" << source.name << "): " << source.grid_path << ": crop "
                << k.rows << " x " << k.cols << " cells of " << core::fixed(made.native_dy_m, 1) << " x "
                << core::fixed(made.native_dx_m, 1) << " m, one cell " << core::fixed(made.field.height() / k.rows, 2)
                << " x " << core::fixed(made.field.width() / k.cols, 2) << " m here; "
                << real_field_summary(scenario::load_scenario(json)) << "\n";
    }
  }
  return differing;
}

// The real fields' queries, from their committed grids (a package need not be
// installed); a recipe whose grid is absent was skipped above, and so is its queries file.
int make_real_queries(const std::vector<std::string>& jsons, bool check) {
  int differing = 0;
  for (const std::string& json : jsons) {
    if (!std::filesystem::exists(scenario::read_real_source(json).grid_path)) continue;
    const scenario::Scenario s = scenario::load_scenario(json);
    differing += write_or_compare(problem::queries_path(s), queries_text(s), check);
  }
  return differing;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Generate the synthetic seabed-complexity scenario families a-h (realisation 1: the committed grids)."};
  std::string out = SAFEPATH_TREE_SCENARIO_DIR;
  std::string ids = "abcdefgh";
  std::vector<std::uint64_t> realisations{1};
  std::string manifest_path;
  int size = 256;
  bool check = false;
  app.add_option("--out", out, "Folder for <id>.asc, <id>.json and <id>.queries.csv (realisation 1) and <id>_r<k>.asc")->capture_default_str();
  app.add_option("--scenarios", ids, "Scenario family ids to generate, e.g. 'ac', each once")->capture_default_str();
  app.add_option("--realisations", realisations,
                 "Realisations, e.g. 1-5 or 1,3 (study seed k runs on realisation k), each once")
      ->delimiter(',')->check(app::whole_at_least(1))->capture_default_str();
  app.add_option("--size", size, "Grid cells per side (1 m cells)")->capture_default_str()->check(app::whole_in(8, 4096));
  app.add_flag("--check", check, "Do not write; exit 1 if a fresh generation differs (see --manifest)");
  app.add_option("--manifest", manifest_path,
                 "With --check: a run's manifest.json, whose realisation hashes realisations >= 2 must match");
  bool real = false;
  std::string real_sources;
  app.add_flag("--real", real,
               "Regenerate the real fields (<out>/real/*.json) from their packages' data instead of a-h; "
               "with --check, check only them");
  app.add_option("--real-sources", real_sources,
                 "Comma-separated scenario .json files whose \"source\" to regenerate (default: every <out>/real/*.json)");
  SAFEPATH_CLI_PARSE(app, argc, argv);
  if (real)
    return app::guarded_main("make_scenarios", [&] {
      const std::vector<std::string> jsons = real_recipes(out, real_sources);
      const int differing = make_real_fields(jsons, check) + make_real_queries(jsons, check);
      if (check && differing == 0) std::cerr << "make_scenarios: the real fields reproduce byte for byte\n";
      return differing == 0 ? 0 : 1;
    });

  return app::guarded_main("make_scenarios", [&] {
    app::check_distinct("--scenarios", std::vector<char>(ids.begin(), ids.end()), [](char id) { return std::string(1, id); });
    if (ids.empty()) throw core::InputError("--scenarios", "''", "at least one family id a-h");
    for (char id : ids) (void)scenario::builtin_scenario(id);  // every id known before any file is written
    nlohmann::json manifest;
    if (!manifest_path.empty()) {
      if (!check) throw core::InputError("--manifest", manifest_path, "--check beside it (a manifest is only compared with)");
      try {
        manifest = nlohmann::json::parse(core::read_file(manifest_path));
      } catch (const nlohmann::json::exception& e) {
        throw core::InputError(manifest_path, "JSON", std::string("valid JSON (") + e.what() + ")");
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
          s.grid_path = base + ".asc";
          for (const auto& [path, text] : {std::pair{base + ".asc", asc}, std::pair{base + ".json", json},
                                           std::pair{problem::queries_path(s), queries_text(s)}}) {
            if (check) ++compared;
            if (write_or_compare(path, text, check) != 0) ++differing;
          }
          if (!check) std::cerr << "scenario " << id << " (" << info.name << "): " << base << ".asc\n";
          continue;
        }
        const std::string label = std::string(1, id) + " realisation " + std::to_string(r);
        const std::string path = out + "/" + std::string(1, id) + "_r" + std::to_string(r) + ".asc";
        if (!check) {
          core::write_file_atomically(path, asc);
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
            throw core::InputError(manifest_path, "scenarios." + std::string(1, id) + ".realisation_hashes." + key,
                                 "the hash of realisation " + key + " (a run whose seeds include " + key + ")");
          if (hashes[key].get<std::string>() != truth.content_hash()) differs(label + " (hash in " + manifest_path + ")");
        } else if (field::format_asc(scenario::generate_realisation(id, r, size, size, 1.0)) != asc) {
          differs(label + " (generated twice)");
        }
      }
    }
    if (check) {
      const std::vector<std::string> jsons = real_recipes(out, real_sources);
      differing += make_real_fields(jsons, true) + make_real_queries(jsons, true);
    }
    if (check && differing == 0)
      std::cerr << "make_scenarios: all " << compared << " scenario files and realisations reproduce byte for byte\n";
    return differing == 0 ? 0 : 1;
  });
}

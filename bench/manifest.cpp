// Writes the provenance manifest of a reproduction run (docs/design.md §4.6): the build
// and machine facts from the library, plus what the pipeline passes in:
// settings, seeds and the wall time of each stage; the defaults of every
// option struct that decides a number, each scenario's truth-grid hash, and
// the units of each study (computed in this run or reused, and at which
// commit).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <algorithm>

#include "safepath/gp/fit/refit_memo.hpp"
#include "safepath/gp/vecchia/vecchia.hpp"
#include "safepath/core/atomic_file.hpp"
#include "safepath/app/cli.hpp"
#include "safepath/core/error.hpp"
#include "safepath/app/manifest.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/planner.hpp"
#include "safepath/scenario/family.hpp"
#include "safepath/scenario/scenario.hpp"
#include "safepath/study/run/kernel_study.hpp"
#include "safepath/problem/queries.hpp"
#include "safepath/study/run/path_study.hpp"
#include "safepath/study/run/survey_study.hpp"
#include "safepath/study/run/unit_keys.hpp"
#include "safepath/survey/lawnmower.hpp"
#include "safepath/vessel/model.hpp"
#include "safepath/vessel/simulator.hpp"
#include "safepath/vessel/turning_circle.hpp"

using namespace safepath;

namespace {

// "key=value" → (key, value); value kept as a number when it is one.
std::pair<std::string, nlohmann::json> key_value(const std::string& flag, const std::string& kv) {
  const auto eq = kv.find('=');
  if (eq == std::string::npos || eq == 0) throw core::InputError(flag, "'" + kv + "'", "key=value");
  const std::string key = kv.substr(0, eq), value = kv.substr(eq + 1);
  char* end = nullptr;
  const double num = std::strtod(value.c_str(), &end);
  if (!value.empty() && end == value.c_str() + value.size()) return {key, num};
  return {key, value};
}

// The defaults of the option structs whose values decide the studies'
// numbers, each from its describe() list (core/settings.hpp), the one list
// the unit keys read too; CodeDefaults holds the structs a study fills only
// in part (a plan's PlannerSettings takes the hull's radius and the budget).
// Flags and the --quick presets change some of these per run: a study's
// settings key ("units"[].settings) is what its units were computed with.
nlohmann::json code_settings() {
  nlohmann::json j;
  j["study::KernelStudyConfig"] = app::settings_json(study::KernelStudyConfig{});
  j["study::PathStudyConfig"] = app::settings_json(study::PathStudyConfig{});
  j["study::SurveyStudyConfig"] = app::settings_json(study::SurveyStudyConfig{});
  j["study::CodeDefaults"] = app::settings_json(study::CodeDefaults{});
  j["results_versions"] = {{"kernel_rmse", study::kKernelUnitsVersion},
                           {"paths", study::kPathUnitsVersion},
                           {"survey_study", study::kSurveyUnitsVersion}};
  const vessel::VesselModel hull = vessel::default_vessel(study::PathStudyConfig{}.vessel_length_m);
  j["vessel::default_vessel(PathStudyConfig::vessel_length_m)"] = {
      {"length_m", hull.length_m},
      {"cruise_speed_mps", hull.cruise_speed_mps},
      {"rudder_max_rad", hull.rudder_max_rad},
      {"rudder_rate_rad_s", hull.rudder_rate_rad_s},
      {"thrust_max_N", hull.thrust_max_N},
      {"dubins_radius_margin", vessel::kDubinsRadiusMargin}};
  j["problem::kRegretGoal"] = problem::kRegretGoal;
  return j;
}

// Each scenario's truth grid by its content hash (the hash that ends the
// studies' unit names), with its size; for a family, also the hash of the
// realisation each of the run's seeds ran on (scenario/family.hpp).
nlohmann::json scenario_hashes(const std::vector<std::string>& ids, const std::string& dir,
                               const std::vector<std::uint64_t>& seeds, scenario::FieldMode mode) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& id : ids) {
    const scenario::Scenario s = scenario::load_scenario(id, dir);
    j[id] = {{"grid", std::filesystem::path(s.grid_path).filename().string()},
             {"truth_hash", s.truth.content_hash()},
             {"cols", s.truth.cols()},
             {"rows", s.truth.rows()},
             {"cell_m", s.truth.cell_size()}};
    if (!scenario::is_family(s.id) || mode == scenario::FieldMode::Fixed) continue;
    nlohmann::json realisations = nlohmann::json::object();
    for (auto seed : seeds)
      realisations[std::to_string(seed)] = scenario::realisation_of(s, scenario::realisation_for_seed(s.id, seed)).truth.content_hash();
    j[id]["realisation_hashes"] = realisations;
  }
  return j;
}

// The stages and units of `previous_path` that the run `m` did not redo
// (manifest --carry): stages in the previous order, then this run's; units
// of the stores this run has no folder of. Each carried entry names the
// commit of the run that measured it ("carried_from"), kept through later
// partial reruns.
void carry_from(nlohmann::json& m, const std::string& previous_path) {
  nlohmann::json previous;
  try {
    previous = nlohmann::json::parse(core::read_file(previous_path));
  } catch (const nlohmann::json::exception& e) {
    throw core::InputError(previous_path, "JSON", std::string("a manifest.json (") + e.what() + ")");
  }
  if (!previous.contains("stages") || !previous.contains("units"))
    throw core::InputError(previous_path, "stages, units", "a manifest.json with both");
  const std::string commit = previous.contains("git") ? previous["git"].value("commit", "unknown") : "unknown";
  const auto carried = [&](nlohmann::json entry) {
    if (!entry.contains("carried_from")) entry["carried_from"] = commit;
    return entry;
  };
  nlohmann::json stages = nlohmann::json::array();
  double wall = m["wall_s"].get<double>();
  const auto ran = [&](const std::string& stage) {
    for (const auto& s : m["stages"])
      if (s["stage"] == stage) return true;
    return false;
  };
  for (const auto& s : previous["stages"]) {
    if (ran(s["stage"].get<std::string>())) continue;
    wall += s["wall_s"].get<double>();
    stages.push_back(carried(s));
  }
  for (const auto& s : m["stages"]) stages.push_back(s);
  m["stages"] = stages;
  m["wall_s"] = wall;
  std::set<std::string> dirs;
  for (const auto& u : m["units"]) dirs.insert(u["dir"].get<std::string>());
  for (const auto& u : previous["units"])
    if (!dirs.count(u["dir"].get<std::string>())) m["units"].push_back(carried(u));
  std::sort(m["units"].begin(), m["units"].end(),
            [](const nlohmann::json& a, const nlohmann::json& b) { return a["dir"] < b["dir"]; });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Write manifest.json: git commit, build, libraries, machine, and the run's settings and stage times."};
  std::string out = "reports/manifest.json";
  std::vector<std::string> settings, stages;
  std::vector<std::uint64_t> seeds;
  double wall = 0;
  std::string source = SAFEPATH_SOURCE_DIR;
  std::string scenario_dir = SAFEPATH_TREE_SCENARIO_DIR;
  std::vector<std::string> scenarios = study::KernelStudyConfig{}.scenarios;
  long long since = -1;
  app.add_option("--out", out, "Manifest path")->capture_default_str();
  app.add_option("--source", source, "The checkout whose git commit the manifest names")->capture_default_str();
  app.add_option("--setting", settings, "A setting of the run, key=value (repeatable)");
  app.add_option("--stage", stages, "Wall time of a stage in seconds, name=seconds (repeatable, in order)");
  app.add_option("--seeds", seeds, "Seeds used by the run, comma-separated (ranges such as 1-5 too), each once")
      ->delimiter(',');
  app.add_option("--wall", wall, "Total wall time, s");
  app.add_option("--since", since,
                 "The run's start, Unix seconds: units saved since were computed in this run, the others reused")
      ->check(app::whole_at_least(0));
  app.add_option("--scenario-dir", scenario_dir, "Folder of the scenarios whose truth grids are hashed")->capture_default_str();
  std::string fields_text = "realisations";
  app.add_option("--fields", fields_text, "How the run's seeds chose the families' fields (kernel_rmse --fields)")
      ->check(app::one_of({"realisations", "fixed"}, "field modes"))->capture_default_str();
  app.add_option("--scenarios", scenarios, "Scenario ids whose truth grids are hashed, comma-separated")
      ->delimiter(',')->capture_default_str();
  std::string carry;
  app.add_option("--carry", carry,
                 "A run that redid some stages only (scripts/reproduce --only): this folder's previous manifest, whose "
                 "stages not given with --stage and whose units of the studies not rerun here (their units folders "
                 "absent) are kept, each naming the commit of the run that measured it (carried_from)");
  SAFEPATH_CLI_PARSE(app, argc, argv);
  return app::guarded_main("manifest", [&] {
    nlohmann::json m = app::environment_manifest(source);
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
    std::string seeds_text;  // as the report prints them: "1,2,3,4,5"
    for (std::uint64_t s : seeds) seeds_text += (seeds_text.empty() ? "" : ",") + std::to_string(s);
    m["seeds"] = seeds_text;
    m["wall_s"] = wall;
    m["code_settings"] = code_settings();
    m["scenarios"] = scenario_hashes(scenarios, scenario_dir, seeds, scenario::field_mode_named(fields_text));
    const std::string reports = std::filesystem::path(out).parent_path().string();
    m["units"] = app::units_manifest(reports.empty() ? "." : reports,
                                    since >= 0 ? std::optional<long long>(since) : std::nullopt);
    if (!carry.empty()) carry_from(m, carry);
    core::write_file_atomically(out, m.dump(2) + "\n");
    return 0;
  });
}

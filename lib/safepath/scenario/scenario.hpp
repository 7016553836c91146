#pragma once
// A scenario: the ground-truth complexity field plus the planning problem on
// it (start and goal poses) and any per-scenario settings. Named on command
// lines by id ('a'..'f'), by a path to a scenario .json, or by a bare .asc.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "safepath/field/field.hpp"
#include "safepath/field/pose.hpp"

namespace safepath::scenario {

using field::Pose;

struct Scenario {
  std::string id;          // 'a'..'f' (a family), or the file's stem for user scenarios
  std::uint64_t realisation = 1;  // which of a family's realisations `truth` is (1: the committed grid)
  std::string name;        // human-readable title
  std::string grid_path;   // the .asc it was loaded from
  field::Field truth;      // ground-truth complexity in [0,1]
  Pose start;
  Pose goal;
  nlohmann::json settings = nlohmann::json::object();  // optional overrides (e.g. survey)
};

// Default start/goal: field::default_endpoints of the truth.
void set_default_start_goal(Scenario& s, double inset = 10.0);

// Where the ids a–f resolve when no folder is given: $SAFEPATH_SCENARIO_DIR if
// set, else the installed copy (<prefix>/share/safepath/scenarios). The drivers
// built in the source tree pass its scenarios/ folder instead (--scenario-dir).
std::string default_scenario_dir();

// Resolves "a".."f", "path/to/file.json" or "path/to/grid.asc", or a bare name
// ("volcano"): <scenario_dir>/real/volcano.json, else real/volcano.asc. Relative grid
// paths inside a .json are relative to the .json. Errors name the file and field.
Scenario load_scenario(const std::string& spec, const std::string& scenario_dir = default_scenario_dir());

// The field study seed `seed` runs on (scenario/family.hpp): for a family
// (id a–f, however it was named) its realisation `seed`, generated at the size
// of the committed grid, with the .json's start, goal and settings; any other
// scenario as loaded. Realisation 1 is the committed grid itself.
Scenario load_study_field(const std::string& spec, std::uint64_t seed,
                          const std::string& scenario_dir = default_scenario_dir());

// `base` (realisation 1 of a family) with its truth replaced by realisation `realisation`.
Scenario realisation_of(const Scenario& base, std::uint64_t realisation);

// A scenario .json's text, as if read from `spec` (errors name `spec`; the
// grid it names is read from disk, relative to `spec`'s folder).
Scenario parse_scenario_json(const std::string& text, const std::string& spec);

// The JSON text of a scenario file (grid named relative to the json's folder).
nlohmann::json scenario_json(const Scenario& s, const std::string& grid_file_name);

}  // namespace safepath::scenario

#include "safepath/scenario/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "safepath/field/angles.hpp"
#include "safepath/field/esri_ascii.hpp"
#include "safepath/core/atomic_file.hpp"
#include "safepath/core/error.hpp"
#include "safepath/scenario/family.hpp"
#include "safepath/scenario/generator.hpp"

namespace safepath::scenario {

namespace fs = std::filesystem;
using core::InputError;

namespace {


bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// obj[key] as a finite number; `label` is how the error names the field.
double number_at(const nlohmann::json& obj, const std::string& file, const std::string& key,
                 const std::string& label) {
  if (!obj.contains(key) || !obj[key].is_number() || !std::isfinite(obj[key].get<double>()))
    throw InputError(file, label, "a number");
  return obj[key].get<double>();
}

Pose read_pose(const nlohmann::json& j, const std::string& file, const std::string& key,
               const field::Field& grid) {
  if (!j.is_object()) throw InputError(file, key, "an object {\"x\": m, \"y\": m, \"heading_deg\": deg}");
  Pose p;
  p.x = number_at(j, file, "x", key + ".x");
  p.y = number_at(j, file, "y", key + ".y");
  p.heading = j.contains("heading_deg") ? radians(number_at(j, file, "heading_deg", key + ".heading_deg")) : 0.0;
  if (!std::isfinite(p.heading)) throw InputError(file, key + ".heading_deg", "a finite angle in degrees");
  if (!grid.contains(p.x, p.y))
    throw InputError(file, key, "a position inside the field [" + std::to_string(grid.x0()) + ", " +
                                    std::to_string(grid.x0() + grid.width()) + "] × [" + std::to_string(grid.y0()) +
                                    ", " + std::to_string(grid.y0() + grid.height()) + "] m");
  return p;
}

}  // namespace

void set_default_start_goal(Scenario& s, double inset) {
  const field::Endpoints e = field::default_endpoints(s.truth, inset);
  s.start = e.start, s.goal = e.goal;
}

std::string default_scenario_dir() {
  const char* env = std::getenv("SAFEPATH_SCENARIO_DIR");
  return env != nullptr && *env != '\0' ? std::string(env) : std::string(SAFEPATH_INSTALLED_SCENARIO_DIR);
}

Scenario load_scenario(const std::string& spec, const std::string& scenario_dir) {
  if (is_family(spec))
    return load_scenario(scenario_dir + "/" + spec + ".json", scenario_dir);
  if (spec.empty()) throw InputError("--scenarios", "scenario", "an id a-h or a path to a .asc or .json file");
  // A bare name ("volcano") is a real field under <dir>/real/: its .json, else its .asc.
  if (spec.find('/') == std::string::npos && spec.find('.') == std::string::npos) {
    for (const std::string ext : {".json", ".asc"})
      if (fs::exists(scenario_dir + "/real/" + spec + ext))
        return load_scenario(scenario_dir + "/real/" + spec + ext, scenario_dir);
    throw InputError(spec, "scenario", "an id a-h, the name of a field in " + scenario_dir +
                                           "/real/ (its .json or .asc), or a path ending in .asc or .json");
  }
  Scenario s;
  if (ends_with(spec, ".asc")) {
    s.grid_path = spec;
    s.truth = field::read_asc(spec);
    s.id = fs::path(spec).stem().string();
    s.name = s.id;
    set_default_start_goal(s);
    return s;
  }
  if (!ends_with(spec, ".json"))
    throw InputError(spec, "scenario", "an id a-h or a path ending in .asc or .json");
  return parse_scenario_json(core::read_file(spec), spec);
}

Scenario realisation_of(const Scenario& base, std::uint64_t realisation) {
  if (!is_family(base.id))
    throw InputError(base.grid_path, "scenario " + base.id, "a family id a-h to take realisation " + std::to_string(realisation) + " of");
  Scenario s = base;
  if (realisation == 1) return s;
  s.truth = generate_realisation(base.id[0], realisation, base.truth.cols(), base.truth.rows(), base.truth.cell_size());
  s.realisation = realisation;
  s.grid_path = base.grid_path + "#" + std::to_string(realisation);
  return s;
}

Scenario load_study_field(const std::string& spec, std::uint64_t seed, const std::string& scenario_dir) {
  Scenario s = load_scenario(spec, scenario_dir);
  return is_family(s.id) ? realisation_of(s, realisation_for_seed(s.id, seed)) : s;
}

Scenario parse_scenario_json(const std::string& text, const std::string& spec) {
  Scenario s;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for 1e400
    throw InputError(spec, "JSON", std::string("valid JSON (") + e.what() + ")");
  }
  if (!j.is_object()) throw InputError(spec, "top level", "a JSON object");
  if (!j.contains("grid") || !j["grid"].is_string()) throw InputError(spec, "grid", "a string naming a .asc file");
  fs::path grid = j["grid"].get<std::string>();
  if (grid.is_relative()) grid = fs::path(spec).parent_path() / grid;
  s.grid_path = grid.lexically_normal().string();
  try {
    s.truth = field::read_asc(s.grid_path);
  } catch (const InputError& e) {  // name the scenario file too, not only its grid
    throw InputError(spec, "grid", e.what());
  }
  s.id = j.contains("id") && j["id"].is_string() ? j["id"].get<std::string>() : fs::path(spec).stem().string();
  s.name = j.contains("name") && j["name"].is_string() ? j["name"].get<std::string>() : s.id;
  set_default_start_goal(s);
  if (j.contains("start")) s.start = read_pose(j["start"], spec, "start", s.truth);
  if (j.contains("goal")) s.goal = read_pose(j["goal"], spec, "goal", s.truth);
  if (j.contains("settings")) {
    if (!j["settings"].is_object()) throw InputError(spec, "settings", "a JSON object");
    s.settings = j["settings"];
  }
  return s;
}

nlohmann::json scenario_json(const Scenario& s, const std::string& grid_file_name) {
  auto pose = [](const Pose& p) {
    return nlohmann::json{{"x", p.x}, {"y", p.y}, {"heading_deg", std::round(degrees(p.heading) * 1e6) / 1e6}};
  };
  return {{"id", s.id}, {"name", s.name}, {"grid", grid_file_name},
          {"start", pose(s.start)}, {"goal", pose(s.goal)}, {"settings", s.settings}};
}

}  // namespace safepath::scenario

#include "safepath/scenario/real_source.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "safepath/core/atomic_file.hpp"
#include "safepath/core/error.hpp"

namespace safepath::scenario {
namespace {

namespace fs = std::filesystem;
using core::InputError;
using nlohmann::json;

// Field accessors that name the field in their errors as "source.<path>".
class Fields {
 public:
  Fields(const json& obj, std::string where, std::string prefix)
      : obj_(obj), where_(std::move(where)), prefix_(std::move(prefix)) {}
  std::string label(const std::string& key) const { return prefix_ + "." + key; }
  bool has(const std::string& key) const { return obj_.contains(key); }
  const json& get(const std::string& key, const std::string& expected) const {
    if (!obj_.contains(key)) throw InputError(where_, label(key), expected);
    return obj_.at(key);
  }
  std::string text(const std::string& key) const {
    const json& v = get(key, "a string");
    if (!v.is_string() || v.get<std::string>().empty()) throw InputError(where_, label(key), "a non-empty string");
    return v.get<std::string>();
  }
  std::string choice(const std::string& key, const std::vector<std::string>& options) const {
    std::string expected;
    for (std::size_t k = 0; k < options.size(); ++k)
      expected += (k == 0 ? "" : k + 1 == options.size() ? " or " : ", ") + ("'" + options[k] + "'");
    const json& v = get(key, expected);
    if (!v.is_string() || std::find(options.begin(), options.end(), v.get<std::string>()) == options.end())
      throw InputError(where_, label(key), expected + ", found " + v.dump());
    return v.get<std::string>();
  }
  bool flag(const std::string& key) const {
    if (!has(key)) return false;
    const json& v = obj_.at(key);
    if (!v.is_boolean()) throw InputError(where_, label(key), "true or false, found " + v.dump());
    return v.get<bool>();
  }
  std::vector<std::string> texts(const std::string& key) const {
    const json& v = get(key, "an array of strings");
    if (!v.is_array() || v.empty()) throw InputError(where_, label(key), "a non-empty array of strings, found " + v.dump());
    std::vector<std::string> out;
    for (const json& e : v) {
      if (!e.is_string() || e.get<std::string>().empty())
        throw InputError(where_, label(key), "a non-empty array of strings, found " + v.dump());
      out.push_back(e.get<std::string>());
    }
    return out;
  }
  int whole(const std::string& key, int lowest) const {
    const std::string expected = "a whole number >= " + std::to_string(lowest);
    const json& v = get(key, expected);
    if (!v.is_number_integer() || v.get<long long>() < lowest || v.get<long long>() > 1000000000)
      throw InputError(where_, label(key), expected + ", found " + v.dump());
    return v.get<int>();
  }
  Fields object(const std::string& key, const std::string& expected) const {
    const json& v = get(key, expected);
    if (!v.is_object()) throw InputError(where_, label(key), expected);
    return Fields(v, where_, label(key));
  }
  const json& raw() const { return obj_; }
  const std::string& where() const { return where_; }

 private:
  const json& obj_;
  std::string where_;
  std::string prefix_;
};

double positive(const json& v, const std::string& where, const std::string& field, const std::string& unit = "metres") {
  if (!v.is_number() || !(v.get<double>() > 0) || !std::isfinite(v.get<double>()))
    throw InputError(where, field, "a number of " + unit + " > 0, found " + v.dump());
  return v.get<double>();
}

double latitude(const json& v, const std::string& where, const std::string& field) {
  if (!v.is_number() || !(std::abs(v.get<double>()) <= 91))
    throw InputError(where, field, "a latitude in degrees within ±91, found " + v.dump());
  return v.get<double>();
}

CellSize read_cell(const Fields& source) {
  const std::string shapes =
      "{\"metres\": [dx, dy]} or {\"degrees\": {\"lon_centres\": .., \"lat_centres\": ..}} or "
      "{\"degrees\": {\"lon_step\": .., \"lat_step\": .., \"lat_edges\": [.., ..]}} (array names, or numbers)";
  const Fields cell = source.object("cell", shapes);
  CellSize out;
  if (cell.has("metres")) {
    const json& m = cell.raw().at("metres");
    if (!m.is_array() || m.size() != 2) throw InputError(source.where(), cell.label("metres"), "[dx, dy] in metres");
    out.kind = CellSize::Kind::metres;
    out.dx_m = positive(m[0], source.where(), cell.label("metres") + "[0]");
    out.dy_m = positive(m[1], source.where(), cell.label("metres") + "[1]");
    return out;
  }
  if (!cell.has("degrees")) throw InputError(source.where(), source.label("cell"), shapes);
  const Fields deg = cell.object("degrees", shapes);
  if (deg.has("lon_centres") || deg.has("lat_centres")) {
    out.kind = CellSize::Kind::degree_centres;
    out.lon_centres = deg.text("lon_centres");
    out.lat_centres = deg.text("lat_centres");
    return out;
  }
  if (deg.has("lon_step") && deg.raw().at("lon_step").is_number()) {
    out.kind = CellSize::Kind::degree_values;
    out.lon_step_deg = positive(deg.raw().at("lon_step"), source.where(), deg.label("lon_step"), "degrees");
    out.lat_step_deg = positive(deg.get("lat_step", "a number of degrees > 0"), source.where(), deg.label("lat_step"), "degrees");
    const json& edges = deg.get("lat_edges", "[south, north] in degrees");
    if (!edges.is_array() || edges.size() != 2)
      throw InputError(source.where(), deg.label("lat_edges"), "two latitudes [south, north] in degrees (either order)");
    const double a = latitude(edges[0], source.where(), deg.label("lat_edges") + "[0]");
    const double b = latitude(edges[1], source.where(), deg.label("lat_edges") + "[1]");
    out.lat_south_deg = std::min(a, b);
    out.lat_north_deg = std::max(a, b);
    return out;
  }
  out.kind = CellSize::Kind::degree_steps;
  out.lon_step = deg.text("lon_step");
  out.lat_step = deg.text("lat_step");
  const json& edges = deg.get("lat_edges", "[south, north] array names");
  if (!edges.is_array() || edges.size() != 2 || !edges[0].is_string() || !edges[1].is_string())
    throw InputError(source.where(), deg.label("lat_edges"), "two array names [south, north] (either order)");
  out.lat_edge_a = edges[0].get<std::string>();
  out.lat_edge_b = edges[1].get<std::string>();
  return out;
}

}  // namespace

bool has_real_source(const json& scenario) { return scenario.is_object() && scenario.contains("source"); }

RealSource parse_real_source(const std::string& text, const std::string& json_path) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw InputError(json_path, "JSON", std::string("valid JSON (") + e.what() + ")");
  }
  if (!j.is_object()) throw InputError(json_path, "top level", "a JSON object");
  RealSource s;
  s.json_path = json_path;
  if (!j.contains("grid") || !j["grid"].is_string()) throw InputError(json_path, "grid", "a string naming the .asc it makes");
  fs::path grid = j["grid"].get<std::string>();
  if (grid.is_relative()) grid = fs::path(json_path).parent_path() / grid;
  s.grid_path = grid.lexically_normal().string();
  s.id = j.contains("id") && j["id"].is_string() ? j["id"].get<std::string>() : fs::path(json_path).stem().string();
  s.name = j.contains("name") && j["name"].is_string() ? j["name"].get<std::string>() : s.id;
  if (!j.contains("source") || !j["source"].is_object())
    throw InputError(json_path, "source", "an object saying where the real field comes from (scenarios/real/README.md)");
  const Fields src(j["source"], json_path, "source");

  const std::string kind = src.choice("kind", {"npz", "r_dataset", "raster_file"});
  s.kind = kind == "npz" ? RealSource::Kind::npz : kind == "r_dataset" ? RealSource::Kind::r_dataset : RealSource::Kind::raster_file;
  s.package = src.text("package");
  if (src.has("package_version")) s.package_version = src.text("package_version");
  if (s.kind != RealSource::Kind::r_dataset) {
    fs::path file = src.text("file");
    if (file.is_relative()) file = fs::path(json_path).parent_path() / file;
    s.file = file.lexically_normal().string();
  }
  if (s.kind == RealSource::Kind::npz) s.array = src.text("array");
  if (s.kind == RealSource::Kind::raster_file) s.r_package = src.has("r_package") ? src.text("r_package") : "terra";
  if (s.kind == RealSource::Kind::r_dataset) {
    if (src.has("r_package")) s.r_package = src.text("r_package");
    s.dataset = src.text("dataset");
    if (src.has("data_file")) s.data_file = src.text("data_file");
    if (src.has("member")) s.member = src.texts("member");
    s.transpose = src.flag("transpose");
  }
  s.first_row_north = src.choice("first_row", {"south", "north"}) == "north";
  s.first_col_east = src.choice("first_col", {"west", "east"}) == "east";
  s.cell = read_cell(src);
  const bool arrays = s.cell.kind == CellSize::Kind::degree_centres || s.cell.kind == CellSize::Kind::degree_steps;
  if (s.kind != RealSource::Kind::npz && arrays)
    throw InputError(json_path, "source.cell",
                     "{\"metres\": [dx, dy]} or degrees as numbers for data read through R (there are no .npz arrays to name)");

  const Fields crop = src.object("crop", "{\"row\": r, \"col\": c, \"rows\": m, \"cols\": n} in the array's cells");
  s.crop = {crop.whole("row", 0), crop.whole("col", 0), crop.whole("rows", 2), crop.whole("cols", 2)};
  if (src.has("vrm_window")) {
    const json& w = j["source"]["vrm_window"];
    if (!w.is_number_integer() || w.get<long long>() < 3 || w.get<long long>() > 99 || w.get<long long>() % 2 == 0)
      throw InputError(json_path, "source.vrm_window", "an odd number of cells in [3, 99], found " + w.dump());
    s.vrm_window = w.get<int>();
  }
  const Fields norm = src.object("normalisation", "{\"rule\": \"quantile\", \"q\": q}");
  const json& rule = norm.get("rule", "\"quantile\"");
  if (rule != "quantile") throw InputError(json_path, "source.normalisation.rule", "\"quantile\", found " + rule.dump());
  const json& q = norm.get("q", "a quantile in (0, 1]");
  if (!q.is_number() || !(q.get<double>() > 0 && q.get<double>() <= 1))
    throw InputError(json_path, "source.normalisation.q", "a quantile in (0, 1], found " + q.dump());
  s.quantile = q.get<double>();
  return s;
}

RealSource read_real_source(const std::string& json_path) {
  return parse_real_source(core::read_file(json_path), json_path);
}

}  // namespace safepath::scenario

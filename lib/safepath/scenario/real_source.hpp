#pragma once
// The recipe of a real field (docs/design.md §4.1, Real fields): the "source"
// object of its scenario .json under scenarios/real/, naming the Debian
// package that ships the elevation data, the raster inside it, the crop, how
// its cells become metres, the VRM window and the normalisation. The recipe
// is read here and checked field by field; lib/safepath/scenario/real_field.hpp makes
// the complexity field from it.
//
//   "source": {
//     "kind": "npz" | "r_dataset" | "raster_file",
//     "package": "python-matplotlib-data", "package_version": "3.6.3-1",
//     "file": "/usr/share/.../topobathy.npz", "array": "topo",       (npz)
//     "r_package": "datasets", "dataset": "volcano",                  (r_dataset)
//        optional: "data_file": "bei" (the data() name, when it differs),
//                  "member": ["elev", "v"] (list elements to descend into),
//                  "transpose": true (a grid stored as z[x, y])
//     "file": "/usr/share/.../elev.tif", "r_package": "terra",       (raster_file: band 1, read by terra)
//     "first_row": "south" | "north", "first_col": "west" | "east",
//     "cell": {"metres": [dx, dy]}
//           | {"degrees": {"lon_centres": "longitude", "lat_centres": "latitude"}}      (npz arrays)
//           | {"degrees": {"lon_step": "dx", "lat_step": "dy", "lat_edges": ["ymin", "ymax"]}}  (npz arrays)
//           | {"degrees": {"lon_step": 0.0833, "lat_step": 0.0833, "lat_edges": [-90.04, 90.04]}}  (numbers),
//     "crop": {"row": r, "col": c, "rows": m, "cols": n},   (the array's own indices)
//     "vrm_window": 3,
//     "normalisation": {"rule": "quantile", "q": 0.95},
//     ...provenance (licence, origin, regenerate): free text, not read
//   }
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace safepath::scenario {

// How a raster's cells become metres.
struct CellSize {
  enum class Kind { metres, degree_centres, degree_steps, degree_values };
  Kind kind = Kind::metres;
  double dx_m = 0.0, dy_m = 0.0;    // metres
  std::string lon_centres, lat_centres;  // degree_centres: 1-D arrays of cell-centre degrees
  std::string lon_step, lat_step;        // degree_steps: scalar arrays, degrees per cell
  std::string lat_edge_a, lat_edge_b;    // degree_steps: scalar arrays, the raster's south and north edges (either order)
  // degree_values: the same as numbers the recipe states (from the data
  // set's own coordinates; a raster read through R has no arrays to name).
  double lon_step_deg = 0, lat_step_deg = 0, lat_south_deg = 0, lat_north_deg = 0;
};

// A window of the raster in the array's own (row, column) indices.
struct Crop {
  int row = 0, col = 0, rows = 0, cols = 0;
};

struct RealSource {
  std::string json_path;  // the scenario .json the recipe came from (errors name it)
  std::string id, name;
  std::string grid_path;  // the .asc it regenerates (the json's "grid", relative to the json)
  enum class Kind { npz, r_dataset, raster_file };
  Kind kind = Kind::npz;
  std::string package;          // the Debian package that ships the data
  std::string package_version;  // the version the committed .asc was made from
  std::string file;             // npz, raster_file: the file (a relative path is relative to the json)
  std::string array;            // npz: the array's name
  std::string r_package = "datasets";  // r_dataset: the data set's package; raster_file: the reader ("terra")
  std::string dataset;          // r_dataset: the data set's name
  std::string data_file;        // r_dataset: the data() name it loads from, when not `dataset`
  std::vector<std::string> member;  // r_dataset: list elements to descend into
  bool transpose = false;       // r_dataset: the matrix is z[x, y]; its transpose is the raster
  bool first_row_north = false;  // array row 0 is the northernmost row
  bool first_col_east = false;   // array column 0 is the easternmost column
  CellSize cell;
  Crop crop;
  int vrm_window = 3;
  double quantile = 0.95;  // c = min(1, VRM / Q), Q the q-quantile of VRM over the domain
};

// True if the scenario .json has a "source" object (a real field's recipe).
bool has_real_source(const nlohmann::json& scenario);

// The recipe in a scenario .json's text; every missing or malformed field is
// an core::InputError naming `json_path` and the field ("source.crop.rows").
RealSource parse_real_source(const std::string& text, const std::string& json_path);
RealSource read_real_source(const std::string& json_path);

}  // namespace safepath::scenario

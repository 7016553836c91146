#include "safepath/scenario/real_field.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <tuple>
#include <utility>

#include "safepath/field/ruggedness.hpp"
#include "safepath/core/atomic_file.hpp"
#include "safepath/core/error.hpp"
#include "safepath/core/math.hpp"
#include "safepath/io/npz.hpp"
#include "safepath/io/r_dataset.hpp"

namespace safepath::scenario {
namespace {

namespace fs = std::filesystem;
using core::InputError;

// A window of the raster as the package stores it: v[i * cols + j] is array
// row row0 + i, column col0 + j, of a raster of full_rows × full_cols. Only
// the crop and a margin around it are read (margin()): a global raster costs
// what its crop costs.
struct Raster {
  int full_rows = 0, full_cols = 0;
  int row0 = 0, col0 = 0, rows = 0, cols = 0;
  std::vector<double> v;
  std::string label;  // "<file> array 'topo'" or "R data set datasets::volcano"
};

// Cells beyond the crop that its field depends on: bilinear reads one cell
// past the crop, that cell's VRM reads half a window of normals, and each
// normal Horn's 3 × 3 gradient one more. Within the margin the VRM is what
// the whole raster would give, to the bit.
int margin(const RealSource& s) { return 1 + s.vrm_window / 2 + 1; }

std::string shape_text(const std::vector<std::size_t>& shape) {
  std::string s = "(";
  for (std::size_t k = 0; k < shape.size(); ++k) s += (k ? ", " : "") + std::to_string(shape[k]);
  return s + (shape.size() == 1 ? ",)" : ")");
}

Raster raster_from_npz(const std::string& bytes, const RealSource& s) {
  const io::NpyArray a = io::parse_npz_array(bytes, s.file, s.array);
  if (a.shape.size() != 2 || a.shape[0] < 1 || a.shape[1] < 1 || a.shape[0] > 100000 || a.shape[1] > 100000)
    throw InputError(s.file, "array '" + s.array + "'", "a 2-D array (rows × columns), found shape " + shape_text(a.shape));
  Raster r;
  r.full_rows = static_cast<int>(a.shape[0]);
  r.full_cols = static_cast<int>(a.shape[1]);
  const int m = margin(s);
  r.row0 = std::max(0, s.crop.row - m);
  r.col0 = std::max(0, s.crop.col - m);
  r.rows = std::max(0, std::min(r.full_rows, s.crop.row + s.crop.rows + m) - r.row0);
  r.cols = std::max(0, std::min(r.full_cols, s.crop.col + s.crop.cols + m) - r.col0);
  r.label = s.file + " array '" + s.array + "'";
  r.v.reserve(static_cast<std::size_t>(r.rows) * r.cols);
  for (int i = 0; i < r.rows; ++i)
    for (int j = 0; j < r.cols; ++j)
      r.v.push_back(a.values[static_cast<std::size_t>(r.row0 + i) * r.full_cols + (r.col0 + j)]);
  return r;
}

// The window through R, or nothing (with what is missing) when R or the R
// package is not installed.
std::optional<Raster> raster_from_r(const RealSource& s, std::string& missing) {
  const int m = margin(s);
  io::RMatrixQuery q;
  q.r_package = s.r_package;
  if (s.kind == RealSource::Kind::raster_file) {
    q.raster_file = s.file;
  } else {
    q.dataset = s.dataset;
    q.data_file = s.data_file;
    q.member = s.member;
    q.transpose = s.transpose;
  }
  q.row = s.crop.row - m;
  q.col = s.crop.col - m;
  q.rows = s.crop.rows + 2 * m;
  q.cols = s.crop.cols + 2 * m;
  const io::RRead read = io::read_r_matrix(q, s.json_path);
  if (!read.matrix) {
    missing = read.missing;
    return std::nullopt;
  }
  const io::RMatrix& w = *read.matrix;
  Raster r{w.full_rows, w.full_cols, w.row, w.col, w.rows, w.cols, std::vector<double>(w.values.size()), q.label()};
  for (int i = 0; i < w.rows; ++i)
    for (int j = 0; j < w.cols; ++j) r.v[static_cast<std::size_t>(i) * w.cols + j] = w.at(i, j);
  return r;
}

// One number from a scalar array of the same .npz (dx, ymin, ...).
double scalar(const std::string& bytes, const RealSource& s, const std::string& name) {
  const io::NpyArray a = io::parse_npz_array(bytes, s.file, name);
  if (a.size() != 1 || !std::isfinite(a.values[0]))
    throw InputError(s.file, "array '" + name + "'", "one finite number, found shape " + shape_text(a.shape));
  return a.values[0];
}

// A 1-D coordinate array of `n` finite values.
std::vector<double> axis(const std::string& bytes, const RealSource& s, const std::string& name, int n,
                         const std::string& along) {
  const io::NpyArray a = io::parse_npz_array(bytes, s.file, name);
  if (a.shape.size() != 1 || a.size() != static_cast<std::size_t>(n))
    throw InputError(s.file, "array '" + name + "'",
                     "one coordinate per raster " + along + " (" + std::to_string(n) + "), found shape " + shape_text(a.shape));
  for (double v : a.values)
    if (!std::isfinite(v)) throw InputError(s.file, "array '" + name + "'", "finite coordinates");
  return a.values;
}

// Cell sizes in metres (dx east-west, dy north-south) at the crop. Geographic
// rasters are converted at the crop's mid-latitude: a grid of cells has one
// dx and one dy, and across the largest crop (topobathy's 1.3° of latitude)
// the true dx stays within 1.4 % of the mid-latitude one.
std::pair<double, double> cell_metres(const std::string& bytes, const RealSource& s, const Raster& r, int south_row) {
  const CellSize& c = s.cell;
  if (c.kind == CellSize::Kind::metres) return {c.dx_m, c.dy_m};
  double dlon = 0, dlat = 0, mid_lat = 0;
  const std::string label = "source.cell.degrees";
  if (c.kind == CellSize::Kind::degree_centres) {
    const auto lon = axis(bytes, s, c.lon_centres, r.full_cols, "column");
    const auto lat = axis(bytes, s, c.lat_centres, r.full_rows, "row");
    // The coordinates must agree with the orientation the recipe states,
    // else the field would be mirrored without anyone noticing.
    if ((lat.back() > lat.front()) == s.first_row_north)
      throw InputError(s.json_path, "source.first_row",
                       std::string("'") + (s.first_row_north ? "south" : "north") + "': array '" + c.lat_centres +
                           "' runs from " + std::to_string(lat.front()) + " to " + std::to_string(lat.back()));
    if ((lon.back() > lon.front()) == s.first_col_east)
      throw InputError(s.json_path, "source.first_col",
                       std::string("'") + (s.first_col_east ? "west" : "east") + "': array '" + c.lon_centres +
                           "' runs from " + std::to_string(lon.front()) + " to " + std::to_string(lon.back()));
    const int r0 = s.crop.row, r1 = s.crop.row + s.crop.rows - 1;
    const int c0 = s.crop.col, c1 = s.crop.col + s.crop.cols - 1;
    // The mean spacing over the crop: topobathy's latitudes are spaced
    // evenly in Mercator y, so their step shrinks by 4 % from 48° to 50° N.
    dlon = std::abs(lon[c1] - lon[c0]) / (c1 - c0);
    dlat = std::abs(lat[r1] - lat[r0]) / (r1 - r0);
    mid_lat = 0.5 * (lat[r0] + lat[r1]);
  } else {
    double south = 0, north = 0;
    if (c.kind == CellSize::Kind::degree_values) {
      dlon = c.lon_step_deg, dlat = c.lat_step_deg, south = c.lat_south_deg, north = c.lat_north_deg;
    } else {
      dlon = scalar(bytes, s, c.lon_step);
      dlat = scalar(bytes, s, c.lat_step);
      if (!(dlon > 0) || !(dlat > 0)) throw InputError(s.json_path, label, "steps > 0 degrees");
      const double a = scalar(bytes, s, c.lat_edge_a), b = scalar(bytes, s, c.lat_edge_b);
      south = std::min(a, b), north = std::max(a, b);
    }
    // The edges must span the raster's rows, else the latitude of the crop,
    // and so its cells' width in metres, would be wrong.
    if (std::abs((north - south) - r.full_rows * dlat) > 0.5 * dlat)
      throw InputError(s.json_path, label + ".lat_edges",
                       "edges " + std::to_string(r.full_rows) + " rows × " + std::to_string(dlat) + "° apart, found " +
                           std::to_string(north - south) + " degrees");
    mid_lat = south + (south_row + 0.5 * s.crop.rows) * dlat;
  }
  if (!(std::abs(mid_lat) < 89)) throw InputError(s.json_path, label, "a latitude within ±89°");
  const MetresPerDegree m = metres_per_degree(mid_lat);
  return {dlon * m.lon, dlat * m.lat};
}

// Bilinear between cell centres at fractional (column u, row v); beyond the
// outermost centres the edge value is held.
double bilinear(const std::vector<double>& g, int cols, int rows, double u, double v) {
  u = std::clamp(u, 0.0, cols - 1.0);
  v = std::clamp(v, 0.0, rows - 1.0);
  const int c0 = std::min(static_cast<int>(u), std::max(cols - 2, 0));
  const int r0 = std::min(static_cast<int>(v), std::max(rows - 2, 0));
  const int c1 = std::min(c0 + 1, cols - 1), r1 = std::min(r0 + 1, rows - 1);
  const double tu = u - c0, tv = v - r0;
  auto at = [&](int c, int r) { return g[static_cast<std::size_t>(r) * cols + c]; };
  const double south = (1 - tu) * at(c0, r0) + tu * at(c1, r0);
  const double north = (1 - tu) * at(c0, r1) + tu * at(c1, r1);
  return (1 - tv) * south + tv * north;
}

}  // namespace

MetresPerDegree metres_per_degree(double lat_deg) {
  const double a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f);
  const double phi = lat_deg * kPi / 180;
  const double w2 = 1 - e2 * std::sin(phi) * std::sin(phi);
  const double w = std::sqrt(w2);
  return {kPi / 180 * a * std::cos(phi) / w, kPi / 180 * a * (1 - e2) / (w2 * w)};
}

RealField make_real_field(const RealSource& s) {
  RealField out;
  Raster raster;
  std::string bytes;
  if (s.kind != RealSource::Kind::r_dataset && !fs::exists(s.file)) return {true, s.file, {}};
  if (s.kind == RealSource::Kind::npz) {
    bytes = core::read_file(s.file);
    raster = raster_from_npz(bytes, s);
  } else {
    std::string missing;
    auto r = raster_from_r(s, missing);
    if (!r) return {true, missing, {}};
    raster = std::move(*r);
  }
  const Crop& k = s.crop;
  if (k.row + k.rows > raster.full_rows || k.col + k.cols > raster.full_cols)
    throw InputError(s.json_path, "source.crop",
                     "rows " + std::to_string(k.row) + ".." + std::to_string(k.row + k.rows - 1) + " and columns " +
                         std::to_string(k.col) + ".." + std::to_string(k.col + k.cols - 1) + " inside the " +
                         std::to_string(raster.full_rows) + " × " + std::to_string(raster.full_cols) + " raster of " +
                         raster.label);
  for (std::size_t n = 0; n < raster.v.size(); ++n)
    if (!std::isfinite(raster.v[n]))
      throw InputError(raster.label,
                       "row " + std::to_string(raster.row0 + n / raster.cols) + " column " +
                           std::to_string(raster.col0 + n % raster.cols),
                       "a finite elevation (the VRM needs every cell of the crop and " + std::to_string(margin(s)) +
                           " cells around it)");

  // Turn the window so row 0 is south and column 0 west, as in Field.
  field::ElevationGrid g;
  g.rows = raster.rows;
  g.cols = raster.cols;
  g.z.resize(raster.v.size());
  for (int i = 0; i < raster.rows; ++i)
    for (int j = 0; j < raster.cols; ++j) {
      const int r = s.first_row_north ? raster.rows - 1 - i : i;
      const int c = s.first_col_east ? raster.cols - 1 - j : j;
      g.z[static_cast<std::size_t>(r) * g.cols + c] = raster.v[static_cast<std::size_t>(i) * raster.cols + j];
    }
  // The crop's southern row and western column, in the whole raster and in the window.
  const int south_row = s.first_row_north ? raster.full_rows - k.row - k.rows : k.row;
  const int window_south = s.first_row_north ? raster.full_rows - raster.row0 - raster.rows : raster.row0;
  const int window_west = s.first_col_east ? raster.full_cols - raster.col0 - raster.cols : raster.col0;
  const int west_col = (s.first_col_east ? raster.full_cols - k.col - k.cols : k.col) - window_west;
  std::tie(g.dx, g.dy) = cell_metres(bytes, s, raster, south_row);

  // VRM on the native window, so the crop's edge cells see their real
  // neighbours; the raster's own edges follow ruggedness.hpp's rule.
  const std::vector<double> vrm = field::vector_ruggedness(g, s.vrm_window);
  const int crop_south = south_row - window_south;

  field::Field f(kRealFieldCells, kRealFieldCells, kRealFieldCellM);
  const double per_m_x = k.cols / f.width(), per_m_y = k.rows / f.height();  // native cells per metre
  for (int r = 0; r < f.rows(); ++r)
    for (int c = 0; c < f.cols(); ++c) {
      const field::Point p = f.cell_center(c, r);
      f.at(c, r) = bilinear(vrm, g.cols, g.rows, west_col + p.x * per_m_x - 0.5, crop_south + p.y * per_m_y - 0.5);
    }

  // c = min(1, VRM / Q): the roughest (1 − q) of the domain saturates at 1,
  // so a field has obstacles (c >= 0.9) by construction, and their share is
  // set by q rather than by the data's units.
  std::vector<double> sorted = f.values();
  const auto at = static_cast<std::size_t>(std::floor(s.quantile * (sorted.size() - 1)));
  std::nth_element(sorted.begin(), sorted.begin() + at, sorted.end());
  const double q = sorted[at];
  if (!(q > 0))
    throw InputError(s.json_path, "source.normalisation.q",
                     "a crop whose VRM " + std::to_string(s.quantile) + "-quantile is above 0 (the crop is flat)");
  for (double& v : f.values()) v = std::round(std::min(1.0, v / q) * 1e6) / 1e6;
  out.field = std::move(f);
  out.native_dx_m = g.dx;
  out.native_dy_m = g.dy;
  return out;
}

}  // namespace safepath::scenario

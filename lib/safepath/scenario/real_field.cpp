#include "safepath/scenario/real_field.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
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

// The raster as the package stores it: v[i * cols + j], array row i, column j.
struct Raster {
  int rows = 0, cols = 0;
  std::vector<double> v;
  std::string label;  // "<file> array 'topo'" or "R data set datasets::volcano"
};

std::string shape_text(const std::vector<std::size_t>& shape) {
  std::string s = "(";
  for (std::size_t k = 0; k < shape.size(); ++k) s += (k ? ", " : "") + std::to_string(shape[k]);
  return s + (shape.size() == 1 ? ",)" : ")");
}

Raster raster_from_npz(const std::string& bytes, const RealSource& s) {
  const io::NpyArray a = io::parse_npz_array(bytes, s.file, s.array);
  if (a.shape.size() != 2 || a.shape[0] < 1 || a.shape[1] < 1 || a.shape[0] > 100000 || a.shape[1] > 100000)
    throw InputError(s.file, "array '" + s.array + "'", "a 2-D array (rows × columns), found shape " + shape_text(a.shape));
  return {static_cast<int>(a.shape[0]), static_cast<int>(a.shape[1]), a.values, s.file + " array '" + s.array + "'"};
}

Raster raster_from_r(const io::RMatrix& m, const RealSource& s) {
  Raster r{m.rows, m.cols, std::vector<double>(m.values.size()), "R data set " + s.r_package + "::" + s.dataset};
  for (int i = 0; i < m.rows; ++i)
    for (int j = 0; j < m.cols; ++j) r.v[static_cast<std::size_t>(i) * m.cols + j] = m.at(i, j);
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
    const auto lon = axis(bytes, s, c.lon_centres, r.cols, "column");
    const auto lat = axis(bytes, s, c.lat_centres, r.rows, "row");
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
    dlon = scalar(bytes, s, c.lon_step);
    dlat = scalar(bytes, s, c.lat_step);
    if (!(dlon > 0) || !(dlat > 0)) throw InputError(s.json_path, label, "steps > 0 degrees");
    const double a = scalar(bytes, s, c.lat_edge_a), b = scalar(bytes, s, c.lat_edge_b);
    const double south = std::min(a, b), north = std::max(a, b);
    if (std::abs((north - south) - r.rows * dlat) > 0.5 * dlat)
      throw InputError(s.json_path, label + ".lat_edges",
                       "edges " + std::to_string(r.rows) + " rows × " + c.lat_step + " apart, found " +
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
  if (s.kind == RealSource::Kind::npz) {
    if (!fs::exists(s.file)) return {true, s.file, {}};
    bytes = core::read_file(s.file);
    raster = raster_from_npz(bytes, s);
  } else {
    const auto m = io::read_r_dataset(s.r_package, s.dataset, s.json_path);
    if (!m) return {true, "Rscript", {}};
    raster = raster_from_r(*m, s);
  }
  const Crop& k = s.crop;
  if (k.row + k.rows > raster.rows || k.col + k.cols > raster.cols)
    throw InputError(s.json_path, "source.crop",
                     "rows " + std::to_string(k.row) + ".." + std::to_string(k.row + k.rows - 1) + " and columns " +
                         std::to_string(k.col) + ".." + std::to_string(k.col + k.cols - 1) + " inside the " +
                         std::to_string(raster.rows) + " × " + std::to_string(raster.cols) + " raster of " + raster.label);
  for (std::size_t n = 0; n < raster.v.size(); ++n)
    if (!std::isfinite(raster.v[n]))
      throw InputError(raster.label, "row " + std::to_string(n / raster.cols) + " column " + std::to_string(n % raster.cols),
                       "a finite elevation (the VRM needs every cell)");

  // Turn the raster so row 0 is south and column 0 west, as in Field.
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
  const int south_row = s.first_row_north ? raster.rows - k.row - k.rows : k.row;
  const int west_col = s.first_col_east ? raster.cols - k.col - k.cols : k.col;
  std::tie(g.dx, g.dy) = cell_metres(bytes, s, raster, south_row);

  // VRM on the whole native raster, so the crop's edge cells see their real
  // neighbours; the raster's own edges follow ruggedness.hpp's rule.
  const std::vector<double> vrm = field::vector_ruggedness(g, s.vrm_window);

  field::Field f(kRealFieldCells, kRealFieldCells, kRealFieldCellM);
  const double per_m_x = k.cols / f.width(), per_m_y = k.rows / f.height();  // native cells per metre
  for (int r = 0; r < f.rows(); ++r)
    for (int c = 0; c < f.cols(); ++c) {
      const field::Point p = f.cell_center(c, r);
      f.at(c, r) = bilinear(vrm, g.cols, g.rows, west_col + p.x * per_m_x - 0.5, south_row + p.y * per_m_y - 0.5);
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

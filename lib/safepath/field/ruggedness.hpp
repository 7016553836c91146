#pragma once
// Terrain ruggedness of an elevation grid: the vector ruggedness measure (VRM)
// of Sappington, Longshore & Thompson (2007), "Quantifying landscape
// ruggedness for animal habitat analysis: a case study using bighorn sheep in
// the Mojave Desert", J. Wildlife Management 71(5):1419-1426, as the Benthic
// Terrain Modeler computes it for bathymetry (Walbridge, Slocum, Pobuda &
// Wright 2018, "Unified geomorphological analysis workflows with Benthic
// Terrain Modeler", Geosciences 8(3):94). docs/design.md §4.1 (Real fields).
//
// Each cell's slope β and aspect α (the 3 × 3 gradient of Horn 1981, "Hill
// shading and the reflectance map", Proc. IEEE 69(1):14-47, which ArcGIS's
// Slope and Aspect tools that BTM calls use) give its unit normal
//   (x, y, z) = (sin β · sin α, sin β · cos α, cos β);
// over an n × n window the normals' resultant R gives VRM = 1 − |R| / n²:
// 0 for a plane of any slope, towards 1 where normals point every way.
#include <cstddef>
#include <vector>

namespace safepath::field {

// Elevations on a regular grid whose cells need not be square (geographic
// grids are not, in metres). Row 0 is the southernmost row and column 0 the
// westernmost, as in Field.
struct ElevationGrid {
  int cols = 0;
  int rows = 0;
  double dx = 1.0;        // east-west cell size, metres
  double dy = 1.0;        // north-south cell size, metres
  std::vector<double> z;  // metres, row-major: z[row * cols + col]
  double at(int col, int row) const { return z[static_cast<std::size_t>(row) * cols + col]; }
};

struct UnitNormal {
  double x = 0.0;  // east
  double y = 0.0;  // north
  double z = 1.0;  // up
};

// Per cell, the unit normal from slope and aspect. Edges: where a neighbour
// row or column is missing, the difference is one-sided (the cell itself
// stands in for the missing side, over one cell instead of two), so a plane
// has its true slope up to the edge; a grid one cell wide is flat across it.
// Throws core::InputError for an empty grid, a ragged z, non-positive or
// non-finite cell sizes or non-finite elevations.
std::vector<UnitNormal> unit_normals(const ElevationGrid& grid);

// Per cell, VRM over the n × n window centred on it (n odd, >= 3). Edges: the
// window is cut to the cells inside the grid and the resultant is divided by
// their count m instead of n², so a plane still scores 0 at the edge.
std::vector<double> vector_ruggedness(const ElevationGrid& grid, int window = 3);

}  // namespace safepath::field

#pragma once
// safepath: internal (the lattice shortcuts' one detector; not installed)
// On which square lattice do points sit, and what are their integer
// coordinates there: the one question behind the lattice shortcuts of the
// exact GP (grid_prediction.hpp) and the Vecchia GP (offset_table.hpp).
// offset_covariance.hpp asks a wider one, few distinct coordinate values
// (bins of the 5 m lattice plus the narrower edge bins are on no one
// lattice), and shares only distinct_values().
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

namespace safepath::gp {

// The distinct values of v, ascending.
std::vector<double> distinct_values(const Eigen::VectorXd& v);
// index[i] = the position of v[i] in `values` (ascending, holding every v[i]).
std::vector<std::int32_t> positions_in(const std::vector<double>& values, const Eigen::VectorXd& v);

// A lattice to test points against: along x the coordinates
// x0 + (shift + i + f) * spacing, i integer, f one sub-step offset common to
// every point (likewise along y, with its own f).
struct Lattice {
  double spacing = 1.0;
  double x0 = 0.0, y0 = 0.0;
  double shift = 0.0;  // in steps: 0.5 for the cell centres of a grid with corner (x0, y0)
  // How far a point's offset may lie from the common one, in steps. The two
  // callers keep the tolerances they had before they shared this detector,
  // so that no input changes shortcut: 1e-6 for the coarsest lattice, 1e-9
  // for a grid's cell centres.
  double tolerance = 1e-9;
  // The common offset f: row 0's if true (bins sit at some sub-cell offset
  // from a grid's cell centres), else 0 (the lattice passes through its origin).
  bool offset_from_first_row = false;
};

struct LatticeCoordinates {
  double spacing = 0.0, x0 = 0.0, y0 = 0.0;  // the lattice's
  double fx = 0.0, fy = 0.0;                 // the common offsets, in steps, in [-0.5, 0.5]
  std::vector<std::int32_t> ix, iy;          // per row of X: x = x0 + (shift + ix + fx) * spacing
};

// The rows of X (n x 2) on `lattice`: each coordinate's step count
// u = (x - x0) / spacing - shift, less the nearest whole i (floor(u + 0.5)),
// must lie within `tolerance` of the common offset. Nothing if a row is not, X
// is empty, not n x 2 or not finite, or a row is more than 2^30 steps from
// the origin.
std::optional<LatticeCoordinates> lattice_coordinates(const Eigen::MatrixXd& X, const Lattice& lattice);

// The coarsest lattice the rows of X sit on, if any: spacing = the smallest
// gap between distinct coordinates (so a lattice whose points are never one
// step apart is missed: it only costs speed), origin the smallest x and y,
// offset 0, tolerance 1e-6. Nothing for scattered points, fewer than two rows
// or no two distinct values on either axis.
std::optional<LatticeCoordinates> coarsest_lattice(const Eigen::MatrixXd& X);

}  // namespace safepath::gp

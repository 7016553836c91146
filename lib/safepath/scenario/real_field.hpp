#pragma once
// A real field: the complexity field made from public elevation data that a
// Debian package ships (docs/design.md §4.1, Real fields). The recipe
// (lib/safepath/scenario/real_source.hpp) names the raster and its crop; the field is
//   1. the vector ruggedness measure (lib/safepath/field/ruggedness.hpp) on the native
//      raster, with its cells in metres (computed on the crop and the few
//      cells around it that its values depend on, which gives the whole
//      raster's values there);
//   2. resampled bilinearly from the crop onto the suite's 256 × 256 cells of
//      1 m (the crop's width onto the domain's width, its height onto its
//      height; beyond the raster's outermost cell centres the edge value is
//      held, as Field::sample does);
//   3. normalised as c = min(1, VRM / Q), Q the recipe's q-quantile of the
//      resampled VRM, and rounded to the .asc's six decimals, so the field in
//      memory equals the committed file.
#include <string>

#include "safepath/field/field.hpp"
#include "safepath/scenario/real_source.hpp"

namespace safepath::scenario {

struct RealField {
  // The package is not installed (its file, Rscript or the R package is
  // missing): not an error, the caller says so and goes on.
  bool absent = false;
  std::string missing;  // when absent: the file, "Rscript" or "R package <name>"
  field::Field field;   // when made: values in [0,1]
  double native_dx_m = 0, native_dy_m = 0;  // when made: the raster's cells in metres at the crop
};

// The domain real fields are mapped onto: the synthetic scenarios' grid.
constexpr int kRealFieldCells = 256;
constexpr double kRealFieldCellM = 1.0;

// Regenerates the field of `source` from the installed package data. Throws
// core::InputError (naming the recipe's .json, or the data file, and the field)
// for data that do not fit the recipe: not a 2-D array, a crop outside the
// raster, non-finite elevations in the crop or its margin, coordinate arrays
// that disagree with the stated orientation, a crop whose VRM quantile is 0.
RealField make_real_field(const RealSource& source);

// Metres per degree of longitude and of latitude at geodetic latitude `lat_deg`
// on the WGS 84 ellipsoid (a = 6378137 m, f = 1/298.257223563): the radius of
// the parallel and the meridian radius of curvature, times π/180.
struct MetresPerDegree {
  double lon;
  double lat;
};
MetresPerDegree metres_per_degree(double lat_deg);

}  // namespace safepath::scenario

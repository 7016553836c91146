#pragma once
// A window of a numeric matrix that R reads: one of R's data sets (e.g.
// datasets::volcano, or the pixel values of spatstat.data::bei.extra$elev), or
// a raster file that the terra package reads (GeoTIFF, netCDF). It is read by
// running `Rscript --vanilla` and parsing the plain text it prints: the one
// way to read R's own data files without R. Only the window is printed, so a
// global raster costs the text of its crop. docs/design.md §4.1 (Real fields).
#include <optional>
#include <string>
#include <vector>

namespace safepath::io {

// What to read. Every name is a plain R name (letters, digits, '.', '_') and
// the file a plain path (letters, digits, '/', '.', '_', '-', '+'): they go
// into a shell command line.
struct RMatrixQuery {
  std::string r_package;             // the package whose data set it is, or "terra" for a raster file
  std::string dataset;               // a data set of r_package (empty for a raster file)
  std::string data_file;             // the data() name the set loads from ("bei" for bei.extra); empty: dataset
  std::vector<std::string> member;   // list elements to descend into: {"elev", "v"} reads x$elev$v
  bool transpose = false;            // read t(x): for grids stored as z[x, y] (longitude first)
  std::string raster_file;           // read with terra::rast(), band 1, row 1 northernmost (as.matrix(wide = TRUE))
  // The window wanted, 0-based; R clips it to the matrix, so a window may
  // overhang the edges.
  int row = 0, col = 0, rows = 0, cols = 0;
  std::string label() const;         // "R data set datasets::volcano" or "<file> (read by terra)"
};

struct RMatrix {
  int full_rows = 0, full_cols = 0;  // the whole matrix
  int row = 0, col = 0;              // the window's first row and column in it, 0-based
  int rows = 0, cols = 0;            // the window (the query's, clipped)
  std::vector<double> values;        // the window, column-major, as R stores it: values[col * rows + row]
  double at(int r, int c) const { return values[static_cast<std::size_t>(c) * rows + r]; }
};

// What reading gave: the window, or why there is none because something is
// not installed (Rscript, or the R package): no error, the caller reports it.
struct RRead {
  std::optional<RMatrix> matrix;
  std::string missing;  // when there is no matrix: "Rscript" or "R package spatstat.data"
};

// True if `program` names an executable file on PATH (or is such a path).
bool program_on_path(const std::string& program);

// Throws core::InputError naming `where` for a name that is not plain, if R
// fails, or prints anything but a numeric matrix with finite values or NA (NA
// is read as NaN; the caller decides whether the window may hold one).
RRead read_r_matrix(const RMatrixQuery& query, const std::string& where, const std::string& rscript = "Rscript");

}  // namespace safepath::io

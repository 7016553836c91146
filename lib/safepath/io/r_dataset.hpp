#pragma once
// A numeric matrix from one of R's data sets (e.g. datasets::volcano), read by
// running `Rscript --vanilla` and parsing the plain text it prints: the one way
// to read R's own data files without R. docs/design.md §4.1 (Real fields).
#include <optional>
#include <string>
#include <vector>

namespace safepath::io {

struct RMatrix {
  int rows = 0;
  int cols = 0;
  std::vector<double> values;  // column-major, as R stores it: values[col * rows + row]
  double at(int row, int col) const { return values[static_cast<std::size_t>(col) * rows + row]; }
};

// True if `program` names an executable file on PATH (or is such a path).
bool program_on_path(const std::string& program);

// `dataset` of R package `r_package` as a matrix, or nothing when `rscript` is
// not on PATH (R is not installed: the caller reports that, it is no error).
// Both names must be plain R names (letters, digits, '.', '_'). Throws
// core::InputError naming `where` if R fails or prints anything but a numeric
// matrix.
std::optional<RMatrix> read_r_dataset(const std::string& r_package, const std::string& dataset,
                                      const std::string& where, const std::string& rscript = "Rscript");

}  // namespace safepath::io

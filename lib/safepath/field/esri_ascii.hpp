#pragma once
// ESRI ASCII grid (.asc): a six-line header (ncols, nrows, xllcorner|xllcenter,
// yllcorner|yllcenter, cellsize, optional NODATA_value) then nrows lines of
// ncols values, the northernmost row first. A leading UTF-8 byte-order mark
// (desktop GIS exports write one) is skipped.
#include <optional>
#include <string>

#include "safepath/field/field.hpp"

namespace safepath::field {

struct AscReadOptions {
  // Complexity fields must lie in [0,1]; turn off for other quantities.
  bool require_unit_range = true;
  // NODATA cells are an error unless a fill value is given.
  std::optional<double> nodata_fill;
};

// Throws core::InputError naming the file, the header key or row/column, and
// what was expected, for every malformed input.
Field read_asc(const std::string& path, const AscReadOptions& options = {});
Field parse_asc(const std::string& text, const std::string& source, const AscReadOptions& options = {});

// Byte-deterministic text; written atomically.
std::string format_asc(const Field& field);
void write_asc(const std::string& path, const Field& field);

}  // namespace safepath::field

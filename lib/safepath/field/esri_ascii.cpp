#include "safepath/field/esri_ascii.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string_view>

#include "safepath/core/atomic_file.hpp"
#include "safepath/core/text.hpp"
#include "safepath/core/error.hpp"

namespace safepath::field {

using core::InputError;

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool parse_number(const std::string& token, double& out) {
  if (token.empty()) return false;
  char* end = nullptr;
  out = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size();
}

}  // namespace

Field parse_asc(const std::string& text, const std::string& source, const AscReadOptions& options) {
  // A UTF-8 byte-order mark, which desktop GIS exports write, is no part of the grid.
  const std::string_view bom = "\xEF\xBB\xBF";
  std::istringstream in(text.compare(0, bom.size(), bom) == 0 ? text.substr(bom.size()) : text);
  std::map<std::string, double> header;
  const char* required[] = {"ncols", "nrows", "cellsize"};
  std::string token;
  // Header: "key value" pairs until the first numeric token.
  std::streampos data_start = in.tellg();
  while (in >> token) {
    double probe;
    if (parse_number(token, probe)) break;  // first data value
    const std::string key = lower(token);
    std::string value_text;
    if (!(in >> value_text)) throw InputError(source, "header '" + token + "'", "a value after the key");
    double value;
    if (!parse_number(value_text, value) || !std::isfinite(value))
      throw InputError(source, "header '" + token + "'", "a finite number, found '" + value_text + "'");
    static const char* known[] = {"ncols", "nrows", "xllcorner", "yllcorner", "xllcenter", "yllcenter",
                                  "cellsize", "nodata_value"};
    if (std::none_of(std::begin(known), std::end(known), [&](const char* k) { return key == k; }))
      throw InputError(source, "header '" + token + "'",
                       "one of ncols, nrows, xllcorner, yllcorner, xllcenter, yllcenter, cellsize, NODATA_value");
    header[key] = value;
    data_start = in.tellg();
  }
  for (const char* key : required)
    if (!header.count(key)) throw InputError(source, std::string("header '") + key + "'", "present in the header");
  const double ncols_d = header["ncols"], nrows_d = header["nrows"], cell = header["cellsize"];
  if (ncols_d < 1 || nrows_d < 1 || ncols_d != std::floor(ncols_d) || nrows_d != std::floor(nrows_d) ||
      ncols_d > 1e5 || nrows_d > 1e5)
    throw InputError(source, "header 'ncols'/'nrows'", "whole numbers between 1 and 100000");
  if (!(cell > 0) || !std::isfinite(cell)) throw InputError(source, "header 'cellsize'", "a positive number");
  // Every value takes at least two characters (digit and separator), so a
  // header promising more cells than the text can hold is a truncated file:
  // say so before allocating the grid it describes.
  if (ncols_d * nrows_d > static_cast<double>(text.size()) / 2 + 1)
    throw InputError(source, "data", std::to_string(static_cast<long long>(ncols_d * nrows_d)) +
                                         " values (ncols × nrows), but the file is too short to hold them (truncated file?)");
  const int cols = static_cast<int>(ncols_d), rows = static_cast<int>(nrows_d);
  double x0 = 0, y0 = 0;
  if (header.count("xllcorner")) x0 = header["xllcorner"];
  else if (header.count("xllcenter")) x0 = header["xllcenter"] - cell / 2;
  if (header.count("yllcorner")) y0 = header["yllcorner"];
  else if (header.count("yllcenter")) y0 = header["yllcenter"] - cell / 2;
  const bool has_nodata = header.count("nodata_value") > 0;
  const double nodata = has_nodata ? header["nodata_value"] : 0.0;

  Field field(cols, rows, cell, x0, y0);
  in.clear();
  in.seekg(data_start);
  long long count = 0;
  const long long expected = static_cast<long long>(cols) * rows;
  while (in >> token) {
    const int file_row = static_cast<int>(count / cols);  // 0 = north
    const int col = static_cast<int>(count % cols);
    const std::string where = "data row " + std::to_string(file_row + 1) + " column " + std::to_string(col + 1);
    if (count >= expected)
      throw InputError(source, "data", std::to_string(expected) + " values (ncols × nrows), found more");
    double v;
    if (!parse_number(token, v)) throw InputError(source, where, "a number, found '" + token + "'");
    if (has_nodata && v == nodata) {
      if (!options.nodata_fill) throw InputError(source, where, "a value (NODATA cells are not allowed)");
      v = *options.nodata_fill;
    }
    if (std::isnan(v)) throw InputError(source, where, "a number, found NaN");
    if (options.require_unit_range && (v < 0.0 || v > 1.0))
      throw InputError(source, where, "a value in [0,1], found " + token);
    if (!std::isfinite(v)) throw InputError(source, where, "a finite value, found " + token);
    field.at(col, rows - 1 - file_row) = v;
    ++count;
  }
  if (count < expected)
    throw InputError(source, "data", std::to_string(expected) + " values (ncols × nrows), found " +
                                         std::to_string(count) + " (truncated file?)");
  return field;
}

Field read_asc(const std::string& path, const AscReadOptions& options) {
  return parse_asc(core::read_file(path), path, options);
}

std::string format_asc(const Field& f) {
  std::ostringstream out;
  out << "ncols " << f.cols() << "\nnrows " << f.rows() << "\nxllcorner " << core::format_number(f.x0())
      << "\nyllcorner " << core::format_number(f.y0()) << "\ncellsize " << core::format_number(f.cell_size()) << "\n";
  char buf[32];
  for (int r = f.rows() - 1; r >= 0; --r) {
    for (int c = 0; c < f.cols(); ++c) {
      // Six decimals: finer than the sonar noise (1e-4), and stable to print.
      const double v = f.at(c, r) == 0.0 ? 0.0 : f.at(c, r);  // never print -0
      std::snprintf(buf, sizeof buf, "%.6f", v);
      out << (c ? " " : "") << buf;
    }
    out << '\n';
  }
  return out.str();
}

void write_asc(const std::string& path, const Field& field) { core::write_file_atomically(path, format_asc(field)); }

}  // namespace safepath::field

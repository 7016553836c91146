#pragma once
// Plain CSV: a header line (units in column names), one row per measurement.
// Reading is for numeric tables (training data, query points, path polylines)
// and for the suite's own outputs against their schema (CsvSchema, the
// columns of each study CSV declared once in study/schema/); every malformed
// entry is reported with file, line and column.
#include <string>
#include <utility>
#include <vector>

#include "safepath/core/atomic_file.hpp"
#include "safepath/core/text.hpp"

namespace safepath::io {

// A cell's number (core/text.hpp), spelled io::format_number by the writers.
using core::format_number;

struct NumericTable {
  std::vector<std::string> columns;       // empty when the file had no header
  std::vector<std::vector<double>> rows;  // every row has the same width
  std::string source;                     // file the table came from

  std::size_t width() const { return rows.empty() ? columns.size() : rows.front().size(); }
  // Index of a named column; throws InputError naming the file and the column.
  std::size_t column_index(const std::string& name) const;
  std::vector<double> column(const std::string& name) const;
};

enum class Header { Auto, Present, Absent };

// A CSV of text cells with a header line (the suite's own outputs: no quoting,
// no commas inside cells).
struct TextTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::string source;
  std::size_t column_index(const std::string& name) const;  // throws InputError naming the file
};
TextTable read_text_csv(const std::string& path);
// The same from text already in memory; `source` names it in errors.
TextTable parse_text_csv(const std::string& text, const std::string& source);

// The columns of one CSV, in order: declared once and shared by the code that
// writes the file and the code that reads it back. Each schema in
// study/schema/ comes with an enum of its columns, in the same order, so code
// addresses a column by a name the compiler checks.
class CsvSchema {
 public:
  // `file` names the CSV the schema describes ("paths.csv"), for errors.
  // Column names are distinct and non-empty (std::logic_error otherwise).
  CsvSchema(std::string file, std::vector<std::string> columns);

  const std::string& file() const { return file_; }
  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t width() const { return columns_.size(); }
  const std::string& column(std::size_t index) const;  // std::logic_error past the last
  // The header line, without its newline.
  std::string header() const;
  // One row from its cells in the schema's order, newline-terminated. A row
  // of another width is a bug of the writer: std::logic_error naming the file
  // and the first column without a cell (or the first cell beyond the last).
  std::string line(const std::vector<std::string>& cells) const;

 private:
  std::string file_;
  std::vector<std::string> columns_;
};

// A CSV read against a schema. Its header names each of the schema's columns
// once, in any order, and may have further ones (paths_sensitivity.csv, which
// adds the settings, reads as paths.csv). Cells are addressed by the schema's
// column index; a header without one of the schema's columns, or with one
// twice, is an InputError naming the file and the column.
class SchemaTable {
 public:
  SchemaTable(TextTable table, const CsvSchema& schema);

  std::size_t size() const { return table_.rows.size(); }
  const std::string& source() const { return table_.source; }
  // The cell of data row `row` (0 = the first after the header) in the
  // schema's column `column`.
  const std::string& text(std::size_t row, std::size_t column) const;
  // The same as a number (nan and inf included); InputError naming the file,
  // the line and the column otherwise.
  double number(std::size_t row, std::size_t column) const;
  // The file's line of a data row, for errors (the suite's CSVs have no blank lines).
  static std::size_t line(std::size_t row) { return row + 2; }

 private:
  TextTable table_;
  CsvSchema schema_;
  std::vector<std::size_t> at_;  // schema column -> the file's column
};
// The check SchemaTable makes, for a reader that walks a table's columns
// itself: where each of the schema's columns is in the table, by schema index.
std::vector<std::size_t> schema_columns(const TextTable& table, const CsvSchema& schema);
SchemaTable read_schema_csv(const std::string& path, const CsvSchema& schema);
SchemaTable parse_schema_csv(const std::string& text, const std::string& source, const CsvSchema& schema);

// Reads a table of numbers. With Header::Auto a first line that is not all
// numbers is the header. `expected_width` (0 = any) is checked on every row.
NumericTable read_numeric_csv(const std::string& path, Header header = Header::Auto,
                              std::size_t expected_width = 0);
NumericTable parse_numeric_csv(const std::string& text, const std::string& source, Header header = Header::Auto,
                               std::size_t expected_width = 0);

// Builds a CSV in memory and publishes it atomically on commit().
class CsvWriter {
 public:
  CsvWriter(std::string path, const std::vector<std::string>& header);
  CsvWriter(std::string path, const CsvSchema& schema) : CsvWriter(std::move(path), schema.columns()) {}

  template <class... Cells>
  void row(const Cells&... cells) {
    std::vector<std::string> text{to_cell(cells)...};
    write_row(text);
  }
  void write_row(const std::vector<std::string>& cells);
  void commit() { out_.commit(); }

  static std::string to_cell(double v) { return format_number(v); }
  static std::string to_cell(float v) { return format_number(v); }
  static std::string to_cell(int v) { return std::to_string(v); }
  static std::string to_cell(long v) { return std::to_string(v); }
  static std::string to_cell(long long v) { return std::to_string(v); }
  static std::string to_cell(unsigned v) { return std::to_string(v); }
  static std::string to_cell(unsigned long v) { return std::to_string(v); }
  static std::string to_cell(unsigned long long v) { return std::to_string(v); }
  static std::string to_cell(const std::string& v) { return v; }
  static std::string to_cell(const char* v) { return v; }

 private:
  core::AtomicWriter out_;
  std::size_t width_;
};

}  // namespace safepath::io

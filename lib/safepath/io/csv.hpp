#pragma once
// Plain CSV: a header line (units in column names), one row per measurement.
// Reading is for numeric tables (training data, query points, path polylines);
// every malformed entry is reported with file, line and column.
#include <string>
#include <vector>

#include "safepath/core/atomic_file.hpp"

namespace safepath::io {

// Shortest text that round-trips the double (deterministic across runs).
std::string format_number(double value);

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

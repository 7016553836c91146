#include "safepath/io/csv.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "safepath/core/error.hpp"

namespace safepath::io {

namespace {

std::vector<std::string> split_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream ss(line);
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// Cells joined by commas: a header, a schema row, a writer's row.
std::string join_cells(const std::vector<std::string>& cells) {
  std::string s;
  for (std::size_t i = 0; i < cells.size(); ++i) s += (i ? "," : "") + cells[i];
  return s;
}

bool parse_double(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

}  // namespace

std::size_t NumericTable::column_index(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  throw core::InputError(source, "column '" + name + "'", "a header naming that column");
}

std::vector<double> NumericTable::column(const std::string& name) const {
  const std::size_t c = column_index(name);
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& r : rows) out.push_back(r[c]);
  return out;
}

NumericTable read_numeric_csv(const std::string& path, Header header, std::size_t expected_width) {
  return parse_numeric_csv(core::read_file(path), path, header, expected_width);
}

NumericTable parse_numeric_csv(const std::string& text, const std::string& path, Header header,
                               std::size_t expected_width) {
  std::istringstream in(text);
  NumericTable table;
  table.source = path;
  std::string line;
  std::size_t line_no = 0;
  bool first = true;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    std::vector<std::string> cells = split_line(line);
    for (auto& c : cells) c = trim(c);
    if (first) {
      first = false;
      bool numeric = true;
      double unused;
      for (const auto& c : cells) numeric = numeric && parse_double(c, unused);
      const bool is_header = header == Header::Present || (header == Header::Auto && !numeric);
      if (is_header) {
        table.columns = cells;
        if (expected_width && cells.size() != expected_width)
          throw core::InputError(path, "header (line 1)",
                           std::to_string(expected_width) + " columns, found " + std::to_string(cells.size()));
        continue;
      }
    }
    const std::size_t width = table.rows.empty() ? (table.columns.empty() ? expected_width : table.columns.size())
                                                 : table.rows.front().size();
    if (width && cells.size() != width)
      throw core::InputError(path, "line " + std::to_string(line_no),
                       std::to_string(width) + " columns, found " + std::to_string(cells.size()));
    std::vector<double> row(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (!parse_double(cells[c], row[c]))
        throw core::InputError(path, "line " + std::to_string(line_no) + " column " + std::to_string(c + 1),
                         "a number, found '" + cells[c] + "'");
      if (!std::isfinite(row[c]))
        throw core::InputError(path, "line " + std::to_string(line_no) + " column " + std::to_string(c + 1),
                         "a finite number, found '" + cells[c] + "'");
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

std::size_t TextTable::column_index(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  throw core::InputError(source, "column '" + name + "'", "a header naming that column");
}

TextTable read_text_csv(const std::string& path) { return parse_text_csv(core::read_file(path), path); }

TextTable parse_text_csv(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  TextTable table;
  table.source = path;
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    std::vector<std::string> cells = split_line(line);
    for (auto& c : cells) c = trim(c);
    if (table.columns.empty()) {
      table.columns = std::move(cells);
      continue;
    }
    if (cells.size() != table.columns.size())
      throw core::InputError(path, "line " + std::to_string(line_no),
                       std::to_string(table.columns.size()) + " columns, found " + std::to_string(cells.size()));
    table.rows.push_back(std::move(cells));
  }
  if (table.columns.empty()) throw core::InputError(path, "header", "a header line");
  return table;
}

CsvSchema::CsvSchema(std::string file, std::vector<std::string> columns)
    : file_(std::move(file)), columns_(std::move(columns)) {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i].empty()) throw std::logic_error(file_ + ": schema column " + std::to_string(i + 1) + " has no name");
    for (std::size_t j = 0; j < i; ++j)
      if (columns_[j] == columns_[i]) throw std::logic_error(file_ + ": schema names column '" + columns_[i] + "' twice");
  }
}

const std::string& CsvSchema::column(std::size_t index) const {
  if (index >= columns_.size())
    throw std::logic_error(file_ + ": schema has " + std::to_string(columns_.size()) + " columns, asked for column " +
                           std::to_string(index + 1));
  return columns_[index];
}

std::string CsvSchema::header() const { return join_cells(columns_); }

std::string CsvSchema::line(const std::vector<std::string>& cells) const {
  if (cells.size() < columns_.size())
    throw std::logic_error(file_ + ": row of " + std::to_string(cells.size()) + " cells has none for column '" +
                           columns_[cells.size()] + "' (" + std::to_string(columns_.size()) + " columns)");
  if (cells.size() > columns_.size())
    throw std::logic_error(file_ + ": row of " + std::to_string(cells.size()) + " cells, the schema's last column is '" +
                           columns_.back() + "' (" + std::to_string(columns_.size()) + " columns)");
  return join_cells(cells) + '\n';
}

std::vector<std::size_t> schema_columns(const TextTable& table, const CsvSchema& schema) {
  std::vector<std::size_t> at;
  for (const auto& name : schema.columns()) {
    std::size_t found = table.columns.size();
    for (std::size_t i = 0; i < table.columns.size(); ++i) {
      if (table.columns[i] != name) continue;
      if (found != table.columns.size())
        throw core::InputError(table.source, "column '" + name + "'", "once in the header, found twice");
      found = i;
    }
    // The same words as TextTable::column_index, which the readers used before schemas.
    if (found == table.columns.size()) throw core::InputError(table.source, "column '" + name + "'", "a header naming that column");
    at.push_back(found);
  }
  return at;
}

SchemaTable::SchemaTable(TextTable table, const CsvSchema& schema)
    : table_(std::move(table)), schema_(schema), at_(schema_columns(table_, schema_)) {}

const std::string& SchemaTable::text(std::size_t row, std::size_t column) const {
  schema_.column(column);  // a column of another schema is a bug: say so, not a wrong cell
  return table_.rows.at(row)[at_[column]];
}

double SchemaTable::number(std::size_t row, std::size_t column) const {
  const std::string& cell = text(row, column);
  double v = 0;
  if (!parse_double(cell, v))
    throw core::InputError(source(), "line " + std::to_string(line(row)) + " column '" + schema_.column(column) + "'",
                     "a number, found '" + cell + "'");
  return v;
}

SchemaTable read_schema_csv(const std::string& path, const CsvSchema& schema) {
  return SchemaTable(read_text_csv(path), schema);
}

SchemaTable parse_schema_csv(const std::string& text, const std::string& source, const CsvSchema& schema) {
  return SchemaTable(parse_text_csv(text, source), schema);
}

CsvWriter::CsvWriter(std::string path, const std::vector<std::string>& header)
    : out_(std::move(path)), width_(header.size()) {
  write_row(header);
}

void CsvWriter::write_row(const std::vector<std::string>& cells) {
  if (cells.size() != width_)
    throw std::logic_error(out_.path() + ": CSV row has " + std::to_string(cells.size()) + " cells, header has " +
                           std::to_string(width_));
  out_.stream() << join_cells(cells) << '\n';
}

}  // namespace safepath::io

#include "safepath/study/report/markdown_table.hpp"

#include <stdexcept>
#include <utility>

namespace safepath::study {

namespace {

std::string line(const std::vector<std::string>& cells) {
  std::string out = "|";
  for (const auto& c : cells) out += " " + markdown_cell(c) + " |";
  return out + "\n";
}

}  // namespace

MarkdownTable::MarkdownTable(std::vector<std::string> header) : header_(std::move(header)) {}

void MarkdownTable::row(const std::vector<std::string>& cells) {
  if (cells.size() != header_.size()) throw std::logic_error("markdown table: a row of the header's width");
  lines_ += line(cells);
}

std::string MarkdownTable::str() const {
  std::string rule = "|";
  for (std::size_t i = 0; i < header_.size(); ++i) rule += "---|";
  return line(header_) + rule + "\n" + lines_;
}

std::string markdown_cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace safepath::study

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

MarkdownTable::MarkdownTable(std::vector<std::string> header, std::vector<Align> align)
    : header_(std::move(header)), align_(std::move(align)) {
  if (align_.empty()) align_.assign(header_.size(), Align::Default);
  if (align_.size() != header_.size()) throw std::logic_error("markdown table: one alignment per column");
}

void MarkdownTable::row(const std::vector<std::string>& cells) {
  if (cells.size() != header_.size()) throw std::logic_error("markdown table: a row of the header's width");
  lines_ += line(cells);
}

std::string MarkdownTable::str() const {
  std::string rule = "|";
  for (Align a : align_) rule += a == Align::Left ? ":---|" : a == Align::Right ? "---:|" : "---|";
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

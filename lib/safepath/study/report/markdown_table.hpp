#pragma once
// The one writer of the studies' markdown tables: a header line, the alignment
// line, then one line per row, each "| a | b |\n", so that the tables share one
// layout (an empty cell is "|  |"). vecchia_convergence.md alone keeps its own
// rows: its empty cells are "| |", and issue #30 kept every output byte for byte.
#include <string>
#include <vector>

namespace safepath::study {

class MarkdownTable {
 public:
  // The alignment line is "|---|" per column (the renderer's default) for
  // every table of the suite.
  explicit MarkdownTable(std::vector<std::string> header);
  // A row of the header's width; another width is the caller's bug (std::logic_error).
  void row(const std::vector<std::string>& cells);
  bool empty() const { return lines_.empty(); }
  // The header, the alignment line and the rows; each line ends in '\n'.
  std::string str() const;

 private:
  std::vector<std::string> header_;
  std::string lines_;
};

// A cell as markdown shows it: '|' escaped as "\|" so that it does not end the cell.
std::string markdown_cell(const std::string& text);

}  // namespace safepath::study

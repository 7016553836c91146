// Fuzzes the CSV readers (training data, query points, the suite's own
// tables): any text either parses or raises core::InputError. A parsed numeric
// table is rectangular and finite; a text table is rectangular.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"

namespace {

void check(const safepath::io::NumericTable& t) {
  for (const auto& row : t.rows) {
    if (row.size() != t.width()) std::abort();
    if (!t.columns.empty() && row.size() != t.columns.size()) std::abort();
    for (double v : row)
      if (!std::isfinite(v)) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace safepath;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    check(io::parse_numeric_csv(text, "fuzz.csv"));
  } catch (const core::InputError&) {
  }
  try {
    const io::NumericTable t = io::parse_numeric_csv(text, "fuzz.csv", io::Header::Present, 3);
    check(t);
    // A header, of the expected width, unless the text had no line at all
    // (then the caller's column lookup names the missing column).
    if (t.columns.empty() ? !t.rows.empty() : t.columns.size() != 3) std::abort();
    if (!t.columns.empty()) (void)t.column("x_m");
  } catch (const core::InputError&) {
  }
  try {
    const io::TextTable t = io::parse_text_csv(text, "fuzz.csv");
    for (const auto& row : t.rows)
      if (row.size() != t.columns.size()) std::abort();
    (void)t.column_index("scenario");
  } catch (const core::InputError&) {
  }
  return 0;
}

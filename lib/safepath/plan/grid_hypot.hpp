#pragma once
// safepath: internal (A*'s heuristic, behind astar.cpp; not installed)
// std::hypot(dc, dr) of whole-number offsets, bit for bit, without calling it
// on the suite's grids: A*'s heuristic takes one per push, up to a fifth of
// its time. The table holds std::hypot's own values; sqrt(dc * dc + dr * dr)
// would not do, as glibc's hypot is not correctly rounded (the two differ at
// (27, 17), among others), and f's last bit orders the open list, so expanded
// counts and paths could move.
#include <cmath>
#include <cstddef>
#include <vector>

namespace safepath::plan {

// Offsets with |dc| and |dr| below this come from the table (512 KiB): all of
// a 256 x 256 grid's.
constexpr int kGridHypotTable = 256;

// table[a * kGridHypotTable + b] == std::hypot(double(a), double(b)) for
// 0 <= a, b < kGridHypotTable; built on first use. hypot ignores the signs of
// its arguments (C Annex F; the test checks it), so |dc| and |dr| index it.
inline const double* grid_hypot_table() {
  static const std::vector<double> table = [] {
    std::vector<double> t(static_cast<std::size_t>(kGridHypotTable) * kGridHypotTable);
    for (int a = 0; a < kGridHypotTable; ++a)
      for (int b = 0; b < kGridHypotTable; ++b)
        t[static_cast<std::size_t>(a) * kGridHypotTable + b] = std::hypot(double(a), double(b));
    return t;
  }();
  return table.data();
}

}  // namespace safepath::plan

// A*'s hypot table (plan/grid_hypot.hpp) against std::hypot itself, bit for
// bit, over every signed offset it serves: A* reads it as |dc|, |dr|, so this
// also checks that hypot ignores the signs of its arguments on this libm.
#include "safepath/plan/grid_hypot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace safepath::plan {
namespace {

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

TEST(GridHypot, TableIsStdHypotForEverySignedOffset) {
  const double* table = grid_hypot_table();
  const int k = kGridHypotTable;
  long checked = 0, differ = 0;
  for (int dc = -(k - 1); dc < k; ++dc)
    for (int dr = -(k - 1); dr < k; ++dr) {
      const double want = std::hypot(double(dc), double(dr));
      const double got = table[static_cast<std::size_t>(std::abs(dc)) * k + static_cast<std::size_t>(std::abs(dr))];
      ++checked;
      if (bits(got) != bits(want) && differ++ < 5)
        ADD_FAILURE() << "(" << dc << ", " << dr << "): " << got << " vs " << want;
    }
  EXPECT_EQ(differ, 0);
  EXPECT_EQ(checked, long(2 * k - 1) * (2 * k - 1));
}

}  // namespace
}  // namespace safepath::plan

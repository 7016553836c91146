// app::whole_list, the realisation and seed lists (app/cli.hpp): items and
// ranges expand in order, and a range that ends at the largest whole number
// ends (the CLI fuzzer found `--realisations 18446744073709551615` looping
// forever when the loop counter wrapped past it).
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "safepath/app/cli.hpp"
#include "safepath/core/error.hpp"

namespace safepath::app {
namespace {

using List = std::vector<std::uint64_t>;
constexpr std::uint64_t kTop = std::numeric_limits<std::uint64_t>::max();

TEST(WholeList, ItemsAndRangesExpandInOrder) {
  EXPECT_EQ(whole_list("1-3,9", "--seeds", 1, false), (List{1, 2, 3, 9}));
  EXPECT_EQ(whole_list("7", "--seeds", 1, false), (List{7}));
  EXPECT_EQ(whole_list("", "--seeds", 1, true), List{});
}

TEST(WholeList, RangesAtTheLargestWholeNumberEnd) {
  EXPECT_EQ(whole_list(std::to_string(kTop), "--realisations", 1, false), (List{kTop}));
  EXPECT_EQ(whole_list(std::to_string(kTop - 2) + "-" + std::to_string(kTop), "--realisations", 1, false),
            (List{kTop - 2, kTop - 1, kTop}));
}

TEST(WholeList, RefusesBelowTheFloorBackwardsAndTwice) {
  EXPECT_THROW(whole_list("0", "--realisations", 1, false), core::InputError);
  EXPECT_THROW(whole_list("5-2", "--realisations", 1, false), core::InputError);
  EXPECT_THROW(whole_list("1-3,2", "--realisations", 1, false), core::InputError);
  EXPECT_THROW(whole_list("", "--realisations", 1, false), core::InputError);
  EXPECT_THROW(whole_list("1-100002", "--realisations", 1, false), core::InputError);
}

}  // namespace
}  // namespace safepath::app

// The stale-report check (--check-units, core/sweep.hpp; scripts/reproduce
// --check) says what differs between a unit's recorded settings key and the
// current one; the check itself, run through kernel_rmse, is in
// tests/cli/unit_check_cli_test.cpp.
#include <gtest/gtest.h>

#include "safepath/core/sweep.hpp"

namespace safepath {
namespace {

TEST(SettingsDifference, NamesChangedAddedAndDroppedWords) {
  EXPECT_EQ(core::settings_difference("paths v5 a=1 b=2", "paths v5 a=1 b=2"), "");
  EXPECT_EQ(core::settings_difference("paths v5 a=1 b=2 c=3", "paths v6 a=1 b=4 d=5"),
            "v5 -> v6, b=2 -> 4, c=3 only in the unit, d=5 only at HEAD");
  // A name used twice is compared use by use.
  EXPECT_EQ(core::settings_difference("x=1 x=2", "x=1 x=3"), "x=2 -> 3");
}

}  // namespace
}  // namespace safepath

// The committed real fields (scenarios/real/, docs/design.md §4.1): each
// regenerates from its package to the byte and is a safe-path problem.
#include "safepath/scenario/real_field.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <vector>

#include "safepath/scenario/scenario.hpp"
#include "support/temp_dir.hpp"

namespace safepath::scenario {
namespace {

namespace fs = std::filesystem;
using safepath::testing::slurp;

TEST(MakeScenariosTool, SkipsAnUninstalledPackageWithOneLine) {
  safepath::testing::TempDir dir;
  const std::string json = dir.write("gone.json", R"({"id": "gone", "grid": "gone.asc", "source": {"kind": "npz",
      "package": "some-package", "file": "/nonexistent/gone.npz", "array": "z", "first_row": "south", "first_col": "west",
      "cell": {"metres": [1, 1]}, "crop": {"row": 0, "col": 0, "rows": 2, "cols": 2},
      "normalisation": {"rule": "quantile", "q": 0.95}}})");
  for (const std::string mode : {"--real", "--real --check"}) {
    const auto r = safepath::testing::run_tool("make_scenarios", mode + " --real-sources " + json, dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("make_scenarios: gone: /nonexistent/gone.npz not installed (package some-package): skipped\n"),
              std::string::npos)
        << r.err;
  }
  EXPECT_FALSE(fs::exists(dir.file("gone.asc")));
}

}  // namespace
}  // namespace safepath::scenario

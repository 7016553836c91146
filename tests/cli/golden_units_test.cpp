// Each kind of study unit on a tiny field, pinned to its results version
// (study/run/unit_keys.hpp). The golden file tests/golden/<kind>_v<N>.txt holds
// the unit CSVs that version writes; code that moves a number fails here until
// the kind's version is bumped, and a bumped version is a new unit key, so
// units computed by the older code are recomputed, never reused.
//
// Numbers are compared at 6 significant digits: enough to see any change of
// method, and robust to the last bits a processor's BLAS kernels round
// differently (OpenBLAS picks them per CPU model).
//
// A missing golden file is written when SAFEPATH_WRITE_GOLDEN=1; an existing
// one is never overwritten, so the only way past a changed output is a new
// version (and its new file).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "safepath/core/atomic_file.hpp"
#include "safepath/study/run/unit_keys.hpp"
#include "support/study_fixtures.hpp"
#include "support/temp_dir.hpp"

namespace safepath::study {
namespace {

namespace fs = std::filesystem;
using safepath::testing::run_tool;
using safepath::testing::slurp;
using safepath::testing::TempDir;

// Every decimal or exponent number in `text` at 6 significant digits.
std::string rounded(const std::string& text) {
  static const std::regex number(R"(-?(\d+\.\d*|\.\d+|\d+)([eE][-+]?\d+)|-?\d+\.\d+)");
  std::string out;
  auto last = text.cbegin();
  for (std::sregex_iterator it(text.begin(), text.end(), number), end; it != end; ++it) {
    out.append(last, text.cbegin() + it->position());
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.6g", std::stod(it->str()));
    out += buf;
    last = text.cbegin() + it->position() + it->length();
  }
  out.append(last, text.cend());
  return out;
}

// The unit CSVs of one run, each after a "== <name>" line.
std::string unit_outputs(const std::string& out, const std::vector<std::string>& files) {
  std::string s;
  for (const auto& f : files) s += "== " + f + "\n" + rounded(slurp(out + "/" + f));
  return s;
}

void expect_golden(const std::string& kind, int version, const std::string& outputs) {
  const fs::path golden = fs::path(SAFEPATH_SOURCE_DIR) / "tests/golden" / (kind + "_v" + std::to_string(version) + ".txt");
  if (!fs::exists(golden)) {
    const char* write = std::getenv("SAFEPATH_WRITE_GOLDEN");
    if (write && std::string(write) == "1") {
      core::write_file_atomically(golden.string(), outputs);
      return;
    }
    FAIL() << golden << ": no golden output for version " << version << " of " << kind
           << " (rerun with SAFEPATH_WRITE_GOLDEN=1 to write it)";
  }
  EXPECT_EQ(slurp(golden.string()), outputs)
      << kind << "'s units moved: bump its version in lib/safepath/study/run/unit_keys.hpp (a new unit key, so "
      << "units of the old code are recomputed), then write " << kind << "_v<new>.txt with SAFEPATH_WRITE_GOLDEN=1";
}

TEST(GoldenUnits, KernelUnitsWithTheirRegretRows) {
  TempDir dir;
  const std::string field = test::tiny_field(dir), out = dir.file("k");
  const auto r = run_tool("kernel_rmse", "--scenarios " + field + " --kernels matern3,nn --bin 4 --seeds 3 --turns 6 "
                          "--regret-turns 3 --regret-queries 2 --jobs 1 --out " + out + " --tables " + out + "/t", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_golden("kernel_rmse", kKernelUnitsVersion,
                unit_outputs(out, {"kernel_rmse.csv", "kernel_regret.csv", "kernel_regret_queries.csv"}));
}

TEST(GoldenUnits, VecchiaKernelUnits) {
  TempDir dir;
  const std::string field = test::tiny_field(dir), out = dir.file("v");
  const auto r = run_tool("kernel_rmse", "--scenarios " + field + " --kernels matern3 --seeds 3 --turns 4 --no-regret "
                          "--eval-every 2 --inference vecchia --neighbours 8 --jobs 1 --out " + out + " --tables " + out +
                          "/t", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_golden("kernel_rmse_vecchia", kKernelUnitsVersion, unit_outputs(out, {"kernel_rmse.csv"}));
}

TEST(GoldenUnits, PathUnits) {
  TempDir dir;
  const std::string field = test::tiny_field(dir), out = dir.file("p");
  const auto r = run_tool("path_study", "--scenarios " + field + " --bin 4 --iterations 200 --alphas 0,2 "
                          "--planners astar,rrtstar --sensitivity-lengths 6 --sensitivity-switches 5 --queries 2 "
                          "--jobs 1 --out " + out + " --tables " + out + "/t", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_golden("paths", kPathUnitsVersion,
                unit_outputs(out, {"paths.csv", "paths_no_capture.csv", "paths_sensitivity.csv", "paths_queries.csv"}));
}

TEST(GoldenUnits, SurveyUnits) {
  TempDir dir;
  const std::string field = test::tiny_field(dir), out = dir.file("s");
  const auto r = run_tool("survey_study", "--scenarios " + field + " --seeds 2 --strategies lawnmower,path_aware "
                          "--bin 10 --draws 16 --budget-fraction 0.3 --jobs 1 --out " + out + " --tables " + out + "/t",
                          dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_golden("survey_study", kSurveyUnitsVersion,
                unit_outputs(out, {"survey_study.csv", "survey_tracks.csv", "survey_plans.csv", "survey_risk.csv"}));
}

TEST(GoldenUnits, RoundingKeepsSixSignificantDigitsAndLeavesIntegers) {
  EXPECT_EQ(rounded("a,12,0.123456789,-3.14159265e-05,log_ell=2.718281828;x=7\n"),
            "a,12,0.123457,-3.14159e-05,log_ell=2.71828;x=7\n");
  EXPECT_EQ(rounded("nan,inf,1e+300\n"), "nan,inf,1e+300\n");
}

}  // namespace
}  // namespace safepath::study

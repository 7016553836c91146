// Numerical robustness (issue 9): degenerate but legal inputs give a sane
// result or a clear error, never NaN, a hang or a crash. GP: duplicate
// training points, all-equal and all-zero targets (Ky near singular, jitter
// escalation). Planners: a one-cell-wide passage, a goal on the field's edge
// or corner, fields of all zeros and all ones. Studies: the same fields end to end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "safepath/field/esri_ascii.hpp"
#include "safepath/gp/exact/gaussian_process.hpp"
#include "safepath/gp/fit/hyper_fit.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"
#include "safepath/metrics/path_metrics.hpp"
#include "safepath/plan/astar.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/rrtstar.hpp"
#include "support/temp_dir.hpp"

namespace safepath::testing {
namespace {

class GpDegenerateData : public ::testing::TestWithParam<std::string> {};

// End to end: the studies on uniform fields finish (zeros) or stop with one
// clear line (ones: every start is inside an obstacle, so every study that
// plans refuses the field before any unit), with finite RMSE.
TEST(StudiesOnUniformFields, ZerosRunAndOnesStopClearly) {
  TempDir dir;
  field::write_asc(dir.file("zeros.asc"), field::Field(40, 40, 1.0, 0, 0, 0.0));
  field::write_asc(dir.file("ones.asc"), field::Field(40, 40, 1.0, 0, 0, 1.0));
  for (const std::string name : {"zeros", "ones"}) {
    const std::string out = dir.file(name + "_out");
    const std::string common = " --scenarios " + dir.file(name + ".asc") + " --jobs 2 --out " + out + " --tables " + out;
    RunResult r = run_tool("kernel_rmse", common + " --kernels se,matern_add,nn", dir);
    if (name == "ones") {  // the regret study plans on it: refused; the RMSE alone runs
      EXPECT_EQ(r.exit_code, 2) << r.err;
      EXPECT_NE(r.err.find("query 0"), std::string::npos) << r.err;
      EXPECT_NE(r.err.find("obstacle"), std::string::npos) << r.err;
      r = run_tool("kernel_rmse", common + " --kernels se,matern_add,nn --no-regret", dir);
    }
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    const io::TextTable rmse = io::read_text_csv(out + "/kernel_rmse.csv");
    ASSERT_FALSE(rmse.rows.empty());
    int last_turn = 0;
    for (const auto& row : rmse.rows) last_turn = std::max(last_turn, std::stoi(row[rmse.column_index("turn")]));
    for (const auto& row : rmse.rows) {
      const double v = std::stod(row[rmse.column_index("rmse")]);
      EXPECT_TRUE(std::isfinite(v) && v >= 0 && v <= 1) << name << ": rmse " << v;
      // Zero-mean GP: unsurveyed parts of the ones field sit near 0 in early
      // turns; once every cell is seen the constant is recovered.
      if (std::stoi(row[rmse.column_index("turn")]) == last_turn) {
        EXPECT_LT(v, 0.05) << name << " " << row[rmse.column_index("kernel")] << ": final rmse " << v;
      }
    }
    r = run_tool("path_study", common + " --planners astar,rrtstar --alphas 0,1 --iterations 300", dir);
    if (name == "zeros") {
      EXPECT_EQ(r.exit_code, 0) << r.err;
      const io::TextTable paths = io::read_text_csv(out + "/paths.csv");
      for (const auto& row : paths.rows) {
        if (row[paths.column_index("planner")] == "astar") {
          const bool planned = row[paths.column_index("phase")] == "planned";
          EXPECT_EQ(row[paths.column_index("status")], planned ? "solved" : "reached");
        }
      }
    } else {
      EXPECT_EQ(r.exit_code, 2) << r.err;
      EXPECT_NE(r.err.find("start"), std::string::npos) << r.err;
      EXPECT_NE(r.err.find("obstacle"), std::string::npos) << r.err;
    }
  }
}

}  // namespace
}  // namespace safepath::testing

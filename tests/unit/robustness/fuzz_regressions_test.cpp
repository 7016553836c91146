// Inputs the fuzzers (fuzz/) found or that guard what they check, each now a
// fixed bug: kept here so they stay fixed without a clang build.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "safepath/field/esri_ascii.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"
#include "safepath/plan/path_csv.hpp"
#include "safepath/scenario/scenario.hpp"
#include "support/temp_dir.hpp"

namespace safepath::testing {
namespace {

// fuzz_scenario_json: a number beyond double range is json::out_of_range, not
// a parse_error, and escaped the reader as an uncaught exception (abort).
TEST(FuzzRegressions, ScenarioNumberOverflowIsAnInputError) {
  TempDir dir;
  field::write_asc(dir.file("g.asc"), field::Field(8, 6, 1.0, 0, 0, 0.5));
  for (const std::string text : {R"({"grid": "g.asc", "goal": {"x": 1, "y": 1e400}})", R"([1e400])", R"({"grid": -1e999})"}) {
    try {
      scenario::parse_scenario_json(text, dir.file("s.json"));
      ADD_FAILURE() << "accepted " << text;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("s.json"), std::string::npos) << e.what();
    }
  }
}

// fuzz_scenario_json: on a grid under 20 m the default start and goal (10 m
// in from opposite corners) lay outside the field, or in swapped corners.
TEST(FuzzRegressions, DefaultStartAndGoalLieInsideSmallGrids) {
  TempDir dir;
  for (const auto& [cols, rows] : {std::pair{8, 6}, std::pair{1, 1}, std::pair{19, 40}, std::pair{40, 20}}) {
    const std::string grid = dir.file("g" + std::to_string(cols) + "x" + std::to_string(rows) + ".asc");
    field::write_asc(grid, field::Field(cols, rows, 1.0, 5, -3, 0.5));
    for (const scenario::Scenario& s : {scenario::load_scenario(grid),
                                        scenario::parse_scenario_json("{\"grid\": \"" + grid + "\"}", dir.file("s.json"))}) {
      EXPECT_TRUE(s.truth.contains(s.start.x, s.start.y)) << cols << "x" << rows;
      EXPECT_TRUE(s.truth.contains(s.goal.x, s.goal.y)) << cols << "x" << rows;
      // South-west to north-east, and two distinct points (a grid exactly two
      // insets tall keeps both on its middle line, as before).
      EXPECT_LE(s.start.x, s.goal.x) << cols << "x" << rows;
      EXPECT_LE(s.start.y, s.goal.y) << cols << "x" << rows;
      EXPECT_GT(std::hypot(s.goal.x - s.start.x, s.goal.y - s.start.y), 0.0) << cols << "x" << rows;
    }
  }
}

// Not found by a crash, but what fuzz_asc's memory limit guards: a header
// promising 1e10 cells allocated the grid before noticing the file was short.
TEST(FuzzRegressions, AscHeaderLargerThanTheFileFailsBeforeAllocating) {
  EXPECT_THROW(field::parse_asc("ncols 100000\nnrows 100000\ncellsize 1\n0 0 0\n", "big.asc"), core::InputError);
  EXPECT_THROW(field::parse_asc("ncols 3\nnrows 1\nxllcorner inf\ncellsize 1\n0 0 0\n", "inf.asc"), core::InputError);
  // The bound is exact enough for the smallest valid files.
  EXPECT_EQ(field::parse_asc("ncols 2\nnrows 1\ncellsize 1\n0 1", "tiny.asc").size(), 2u);
  EXPECT_EQ(field::parse_asc("ncols 1\nnrows 1\ncellsize 1\n1", "one.asc").size(), 1u);
}

// fuzz_csv: the text readers and the file readers agree (one code path).
TEST(FuzzRegressions, TextAndFileCsvReadersAgree) {
  TempDir dir;
  const std::string text = "x_m,y_m\n1,2\n3,4\n";
  const std::string file = dir.write("p.csv", text);
  EXPECT_EQ(plan::parse_path_csv(text, file).size(), plan::read_path_csv(file).size());
  EXPECT_EQ(io::parse_numeric_csv(text, file).rows, io::read_numeric_csv(file).rows);
  EXPECT_EQ(io::parse_text_csv(text, file).rows, io::read_text_csv(file).rows);
  // An empty file with a required header: the caller's lookup names the column.
  try {
    plan::parse_path_csv("", "empty.csv");
    ADD_FAILURE();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace safepath::testing

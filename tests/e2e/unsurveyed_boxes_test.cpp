// scripts/unsurveyed_boxes.awk: the extrapolation figure's veil. Its
// rectangles must cover every unsurveyed cell of a coverage grid once and no
// surveyed cell, and a lawnmower's band must come out as one rectangle.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "support/temp_dir.hpp"

namespace {

using safepath::testing::run_command;
using safepath::testing::slurp;
using safepath::testing::TempDir;

const std::string kScript = "awk -f " + std::string(SAFEPATH_SOURCE_DIR) + "/scripts/unsurveyed_boxes.awk ";

// Rows of the grid, northern first; '0' unsurveyed, '1' surveyed.
std::string coverage_asc(const std::vector<std::string>& rows) {
  std::ostringstream out;
  out << "ncols " << rows.front().size() << "\nnrows " << rows.size() << "\nxllcorner 0\nyllcorner 0\ncellsize 1\n";
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) out << (i ? " " : "") << (row[i] == '1' ? "1.000000" : "0.000000");
    out << '\n';
  }
  return out.str();
}

struct Box {
  double x, y, xlow, xhigh, ylow, yhigh;
};

std::vector<Box> boxes_of(const std::vector<std::string>& rows, TempDir& dir) {
  dir.write("coverage.asc", coverage_asc(rows));
  const auto r = run_command("{ " + kScript + dir.file("coverage.asc") + " > " + dir.file("boxes.txt") + "; }", dir, "boxes");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(slurp(dir.file("boxes.txt")));
  std::vector<Box> boxes;
  Box b{};
  while (in >> b.x >> b.y >> b.xlow >> b.xhigh >> b.ylow >> b.yhigh) boxes.push_back(b);
  return boxes;
}

// How many boxes cover cell (i, j): centre (i, j), j = 0 the first row.
int cover_count(const std::vector<Box>& boxes, int i, int j) {
  int n = 0;
  for (const auto& b : boxes) n += b.xlow < i && i < b.xhigh && b.ylow < j && j < b.yhigh;
  return n;
}

TEST(UnsurveyedBoxes, CoverEveryUnsurveyedCellOnceAndNoSurveyedCell) {
  const std::vector<std::string> rows = {"110000", "110000", "111100", "111110", "011111", "111111"};
  TempDir dir;
  const auto boxes = boxes_of(rows, dir);
  ASSERT_FALSE(boxes.empty());
  for (int j = 0; j < static_cast<int>(rows.size()); ++j)
    for (int i = 0; i < static_cast<int>(rows[0].size()); ++i)
      EXPECT_EQ(cover_count(boxes, i, j), rows[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)] == '0' ? 1 : 0)
          << "cell " << i << ", " << j;
  for (const auto& b : boxes) {  // x, y is the centre, where gnuplot's boxxy draws from
    EXPECT_DOUBLE_EQ(b.x, (b.xlow + b.xhigh) / 2);
    EXPECT_DOUBLE_EQ(b.y, (b.ylow + b.yhigh) / 2);
  }
}

TEST(UnsurveyedBoxes, ALawnmowersBandIsOneRectangleAndAFinishedSurveyNone) {
  TempDir dir;
  const auto band = boxes_of({"11100", "11100", "11100"}, dir);
  ASSERT_EQ(band.size(), 1u);
  EXPECT_DOUBLE_EQ(band[0].xlow, 2.5);
  EXPECT_DOUBLE_EQ(band[0].xhigh, 4.5);
  EXPECT_DOUBLE_EQ(band[0].ylow, -0.5);
  EXPECT_DOUBLE_EQ(band[0].yhigh, 2.5);
  EXPECT_TRUE(boxes_of({"111", "111"}, dir).empty());
}

}  // namespace

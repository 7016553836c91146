// The studies' one markdown table writer: these bytes are what every
// tables/*.md holds, so a change here is a change of every report.
#include "safepath/study/report/markdown_table.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace safepath::study {
namespace {

TEST(MarkdownTable, HeaderRuleAndRowsOneLineEach) {
  MarkdownTable t({"claim", "verdict"});
  t.row({"P1", "holds as stated"});
  t.row({"P2", "–"});
  EXPECT_EQ(t.str(),
            "| claim | verdict |\n"
            "|---|---|\n"
            "| P1 | holds as stated |\n"
            "| P2 | – |\n");
  EXPECT_FALSE(t.empty());
}

TEST(MarkdownTable, EmptyTableIsHeaderAndRule) {
  const MarkdownTable t({"a", "b", "c"});
  EXPECT_TRUE(t.empty());
  EXPECT_EQ(t.str(), "| a | b | c |\n|---|---|---|\n");
}

TEST(MarkdownTable, AnEmptyCellIsTwoSpaces) {
  MarkdownTable t({"kernel", "RMSE", "note"});
  t.row({"se", "0.1", ""});
  EXPECT_EQ(t.str(), "| kernel | RMSE | note |\n|---|---|---|\n| se | 0.1 |  |\n");
}

TEST(MarkdownTable, PipesInCellsAreEscaped) {
  MarkdownTable t({"a|b"});
  t.row({"mean |g_exec − g_plan|"});
  EXPECT_EQ(t.str(), "| a\\|b |\n|---|\n| mean \\|g_exec − g_plan\\| |\n");
  EXPECT_EQ(markdown_cell("no pipe, *as is*"), "no pipe, *as is*");
}

TEST(MarkdownTable, RowsOfAnotherWidthAreRefused) {
  MarkdownTable t({"a", "b"});
  EXPECT_THROW(t.row({"1"}), std::logic_error);
  EXPECT_THROW(t.row({"1", "2", "3"}), std::logic_error);
}

}  // namespace
}  // namespace safepath::study

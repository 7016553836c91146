// CsvSchema and SchemaTable: each CSV's columns declared once, written and
// read back through them (study/schema/ holds the suite's).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "safepath/core/error.hpp"
#include "safepath/io/csv.hpp"
#include "support/temp_dir.hpp"

namespace safepath::io {
namespace {

using safepath::testing::TempDir;

enum Column : std::size_t { scenario, seed, rmse };
const CsvSchema kSchema("runs.csv", {"scenario", "seed", "rmse"});

// The message of what `f` throws as E, or "no error".
template <class E, class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "no error";
}

TEST(CsvSchema, WritesTheHeaderAndRowsOfItsWidth) {
  EXPECT_EQ(kSchema.header(), "scenario,seed,rmse");
  EXPECT_EQ(kSchema.line({"a", "1", "0.5"}), "a,1,0.5\n");
  EXPECT_EQ(kSchema.column(rmse), "rmse");
}

TEST(CsvSchema, ARowOfAnotherWidthNamesTheFileAndColumn) {
  const std::string short_row = error_of<std::logic_error>([] { kSchema.line({"a", "1"}); });
  EXPECT_EQ(short_row, "runs.csv: row of 2 cells has none for column 'rmse' (3 columns)");
  const std::string long_row = error_of<std::logic_error>([] { kSchema.line({"a", "1", "0.5", "x"}); });
  EXPECT_EQ(long_row, "runs.csv: row of 4 cells, the schema's last column is 'rmse' (3 columns)");
  // The same check in the atomic writer.
  TempDir dir;
  CsvWriter w(dir.file("runs.csv"), kSchema);
  EXPECT_THROW(w.row("a", 1), std::logic_error);
}

TEST(CsvSchema, ASchemaNamingAColumnTwiceIsABug) {
  EXPECT_EQ(error_of<std::logic_error>([] { CsvSchema("x.csv", {"a", "b", "a"}); }),
            "x.csv: schema names column 'a' twice");
  EXPECT_THROW(CsvSchema("x.csv", {"a", ""}), std::logic_error);
}

TEST(SchemaTable, ReadsBackWhatTheSchemaWrote) {
  TempDir dir;
  const std::string path = dir.write("runs.csv", kSchema.header() + "\n" + kSchema.line({"a", "1", "0.5"}) +
                                                     kSchema.line({"b", "2", "nan"}));
  const SchemaTable t = read_schema_csv(path, kSchema);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.text(1, scenario), "b");
  EXPECT_EQ(t.number(0, rmse), 0.5);
  EXPECT_TRUE(std::isnan(t.number(1, rmse)));
  EXPECT_EQ(t.source(), path);
}

TEST(SchemaTable, FindsColumnsInAnyOrderBesideOthers) {
  const SchemaTable t = parse_schema_csv("setting,rmse,scenario,seed\nx,0.25,c,3\n", "wide.csv", kSchema);
  EXPECT_EQ(t.text(0, scenario), "c");
  EXPECT_EQ(t.text(0, seed), "3");
  EXPECT_EQ(t.number(0, rmse), 0.25);
}

TEST(SchemaTable, AMissingColumnNamesTheFileAndColumn) {
  const std::string e = error_of<core::InputError>([] { parse_schema_csv("scenario,rmse\na,0.5\n", "runs.csv", kSchema); });
  EXPECT_EQ(e, "runs.csv: column 'seed': a header naming that column");
}

TEST(SchemaTable, AnotherCsvsHeaderNamesItsFirstMissingColumn) {
  // A timing file handed to the reader of results: its first column matches, then not.
  const std::string e =
      error_of<core::InputError>([] { parse_schema_csv("scenario,plan_s,follow_s\na,0.1,0.2\n", "timing.csv", kSchema); });
  EXPECT_EQ(e, "timing.csv: column 'seed': a header naming that column");
}

TEST(SchemaTable, AColumnTwiceInTheHeaderIsAmbiguous) {
  const std::string e =
      error_of<core::InputError>([] { parse_schema_csv("scenario,seed,rmse,seed\na,1,0.5,2\n", "runs.csv", kSchema); });
  EXPECT_EQ(e, "runs.csv: column 'seed': once in the header, found twice");
}

TEST(SchemaTable, ANonNumberNamesTheFileLineAndColumn) {
  const SchemaTable t = parse_schema_csv("scenario,seed,rmse\na,1,0.5\nb,2,x\n", "runs.csv", kSchema);
  EXPECT_EQ(error_of<core::InputError>([&] { t.number(1, rmse); }), "runs.csv: line 3 column 'rmse': a number, found 'x'");
  EXPECT_EQ(error_of<core::InputError>([&] { t.number(0, scenario); }),
            "runs.csv: line 2 column 'scenario': a number, found 'a'");
}

TEST(SchemaTable, AColumnBeyondTheSchemaIsABug) {
  const SchemaTable t = parse_schema_csv("scenario,seed,rmse,extra\na,1,0.5,9\n", "runs.csv", kSchema);
  EXPECT_EQ(error_of<std::logic_error>([&] { t.text(0, 3); }), "runs.csv: schema has 3 columns, asked for column 4");
}

}  // namespace
}  // namespace safepath::io

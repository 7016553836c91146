#include "safepath/io/csv.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "safepath/core/error.hpp"
#include "support/temp_dir.hpp"

namespace safepath::io {
namespace {

using safepath::testing::TempDir;

TEST(FormatNumber, RoundTripsEveryDouble) {
  for (double v : {0.1, 1.0 / 3.0, -2.5e-300, 123456789.125, 0.0}) EXPECT_EQ(std::strtod(format_number(v).c_str(), nullptr), v);
  EXPECT_EQ(format_number(0.5), "0.5");
}

TEST(Csv, ReadsHeaderAndRows) {
  TempDir dir;
  const auto path = dir.write("t.csv", "x_m,y_m,value\n1,2,0.5\n3,4,0.25\n");
  const NumericTable t = read_numeric_csv(path);
  ASSERT_EQ(t.columns.size(), 3u);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.column("value"), (std::vector<double>{0.5, 0.25}));
  EXPECT_THROW(t.column_index("z"), core::InputError);
}

TEST(Csv, HeaderlessNumericTable) {
  TempDir dir;
  const NumericTable t = read_numeric_csv(dir.write("t.csv", "1,2\n3,4\n"), Header::Auto, 2);
  EXPECT_TRUE(t.columns.empty());
  EXPECT_EQ(t.rows.size(), 2u);
}

TEST(Csv, BadInputsNameFileLineAndColumn) {
  TempDir dir;
  auto message = [&](const std::string& text, std::size_t width = 0) {
    try {
      read_numeric_csv(dir.write("bad.csv", text), Header::Auto, width);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("a,b\n1,x\n").find("line 2 column 2"), std::string::npos);
  EXPECT_NE(message("a,b\n1,2,3\n").find("line 2"), std::string::npos);
  EXPECT_NE(message("a,b\n1,nan\n").find("finite"), std::string::npos);
  EXPECT_NE(message("a,b,c\n1,2,3\n", 2).find("header"), std::string::npos);
  EXPECT_NE(message("a,b\n1,2\n").find("accepted"), std::string::npos);
  EXPECT_NE(message("a,b\n1,\n").find("bad.csv"), std::string::npos);
}

TEST(AtomicWriter, NothingAppearsUntilCommit) {
  TempDir dir;
  const auto path = dir.file("sub/out.csv");
  {
    CsvWriter w(path, {"a", "b"});
    w.row(1, 2.5);
    EXPECT_FALSE(std::filesystem::exists(path));
    w.commit();
  }
  EXPECT_EQ(safepath::testing::slurp(path), "a,b\n1,2.5\n");
  // No temporary is left behind.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path() / "sub")) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST(AtomicWriter, UnwritableFolderIsAClearError) {
  EXPECT_THROW(core::write_file_atomically("/proc/no_such_dir/x.csv", "x"), core::InputError);
}

}  // namespace
}  // namespace safepath::io

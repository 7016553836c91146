#include "safepath/field/esri_ascii.hpp"

#include <gtest/gtest.h>

#include "safepath/core/error.hpp"
#include "support/temp_dir.hpp"

namespace safepath::field {
namespace {

using safepath::testing::TempDir;

const char* kSmall =
    "ncols 3\nnrows 2\nxllcorner 10\nyllcorner 20\ncellsize 2\n"
    "0.1 0.2 0.3\n"
    "0.4 0.5 0.6\n";

TEST(EsriAscii, NorthRowComesFirstInTheFile) {
  const Field f = parse_asc(kSmall, "small.asc");
  ASSERT_EQ(f.cols(), 3);
  ASSERT_EQ(f.rows(), 2);
  EXPECT_DOUBLE_EQ(f.x0(), 10);
  EXPECT_DOUBLE_EQ(f.y0(), 20);
  EXPECT_DOUBLE_EQ(f.cell_size(), 2);
  EXPECT_DOUBLE_EQ(f.at(0, 1), 0.1);  // first file row is the northern one
  EXPECT_DOUBLE_EQ(f.at(2, 0), 0.6);
}

// Desktop GIS exports may begin the file with a UTF-8 byte-order mark: the
// same grid, read from a file as from text; a mark elsewhere is still an error.
TEST(EsriAscii, AByteOrderMarkAtTheStartIsSkipped) {
  TempDir dir;
  const std::string with_bom = std::string("\xEF\xBB\xBF") + kSmall;
  const Field plain = parse_asc(kSmall, "small.asc");
  const Field f = read_asc(dir.write("bom.asc", with_bom));
  EXPECT_EQ(f.cols(), 3);
  EXPECT_EQ(f.values(), plain.values());
  EXPECT_DOUBLE_EQ(f.x0(), plain.x0());
  EXPECT_THROW(parse_asc(std::string("ncols 3\n\xEF\xBB\xBF") + (kSmall + 8), "mid.asc"), core::InputError);
}

TEST(EsriAscii, CentreRegisteredHeaderShiftsTheOrigin) {
  const Field f = parse_asc("ncols 1\nnrows 1\nxllcenter 5\nyllcenter 7\ncellsize 2\n0.5\n", "c.asc");
  EXPECT_DOUBLE_EQ(f.x0(), 4);
  EXPECT_DOUBLE_EQ(f.y0(), 6);
}

TEST(EsriAscii, WriteThenReadRoundTripsSixDecimals) {
  TempDir dir;
  Field f(7, 5, 1.5, 3.0, -2.0);
  for (std::size_t i = 0; i < f.size(); ++i) f.values()[i] = static_cast<double>((i * 7919) % 1000) / 1000.0;
  write_asc(dir.file("f.asc"), f);
  const Field g = read_asc(dir.file("f.asc"));
  ASSERT_EQ(g.cols(), f.cols());
  ASSERT_EQ(g.rows(), f.rows());
  EXPECT_DOUBLE_EQ(g.x0(), 3.0);
  EXPECT_DOUBLE_EQ(g.y0(), -2.0);
  EXPECT_EQ(g.values(), f.values());
  EXPECT_EQ(format_asc(g), format_asc(f));
}

TEST(EsriAscii, NodataIsAnErrorUnlessAFillIsGiven) {
  const char* text = "ncols 2\nnrows 1\nxllcorner 0\nyllcorner 0\ncellsize 1\nNODATA_value -9999\n0.5 -9999\n";
  EXPECT_THROW(parse_asc(text, "n.asc"), core::InputError);
  AscReadOptions opt;
  opt.nodata_fill = 0.0;
  EXPECT_DOUBLE_EQ(parse_asc(text, "n.asc", opt).at(1, 0), 0.0);
}

// Every malformed input: one message naming the file and the field at fault.
struct BadAsc {
  const char* name;
  const char* text;
  const char* must_mention;
};

class EsriAsciiBadInput : public ::testing::TestWithParam<BadAsc> {};

TEST_P(EsriAsciiBadInput, IsRejectedWithFileAndField) {
  const BadAsc& bad = GetParam();
  try {
    parse_asc(bad.text, "bad.asc");
    FAIL() << "accepted " << bad.name;
  } catch (const core::InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bad.asc"), std::string::npos) << msg;
    EXPECT_NE(msg.find(bad.must_mention), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Catalogue, EsriAsciiBadInput,
    ::testing::Values(
        BadAsc{"truncated", "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n0.1 0.2\n0.3\n", "truncated"},
        BadAsc{"too many values", "ncols 1\nnrows 1\nxllcorner 0\nyllcorner 0\ncellsize 1\n0.1 0.2\n", "found more"},
        BadAsc{"non-numeric", "ncols 2\nnrows 1\nxllcorner 0\nyllcorner 0\ncellsize 1\n0.1 abc\n", "column 2"},
        BadAsc{"nan", "ncols 1\nnrows 1\nxllcorner 0\nyllcorner 0\ncellsize 1\nnan\n", "NaN"},
        BadAsc{"above one", "ncols 1\nnrows 1\nxllcorner 0\nyllcorner 0\ncellsize 1\n1.5\n", "[0,1]"},
        BadAsc{"negative", "ncols 1\nnrows 1\nxllcorner 0\nyllcorner 0\ncellsize 1\n-0.1\n", "[0,1]"},
        BadAsc{"zero cell", "ncols 1\nnrows 1\nxllcorner 0\nyllcorner 0\ncellsize 0\n0.1\n", "cellsize"},
        BadAsc{"negative cell", "ncols 1\nnrows 1\nxllcorner 0\nyllcorner 0\ncellsize -1\n0.1\n", "cellsize"},
        BadAsc{"missing nrows", "ncols 1\nxllcorner 0\nyllcorner 0\ncellsize 1\n0.1\n", "nrows"},
        BadAsc{"fractional ncols", "ncols 1.5\nnrows 1\nxllcorner 0\nyllcorner 0\ncellsize 1\n0.1\n", "ncols"},
        BadAsc{"header value", "ncols x\nnrows 1\nxllcorner 0\nyllcorner 0\ncellsize 1\n0.1\n", "ncols"},
        BadAsc{"unknown key", "ncols 1\nnrows 1\nfoo 0\ncellsize 1\n0.1\n", "foo"},
        BadAsc{"empty", "", "ncols"}),
    [](const auto& info) {
      std::string n = info.param.name;
      for (char& c : n)
        if (!isalnum(static_cast<unsigned char>(c))) c = '_';
      return n;
    });

TEST(EsriAscii, MissingFileNamesTheFile) {
  try {
    read_asc("/nonexistent/field.asc");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/field.asc"), std::string::npos);
  }
}

}  // namespace
}  // namespace safepath::field

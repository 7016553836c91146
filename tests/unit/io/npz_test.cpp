#include "safepath/io/npz.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "safepath/core/error.hpp"
#include "support/temp_dir.hpp"

namespace safepath::io {
namespace {

using safepath::testing::slurp;

// Made by tests/data/npz/make_fixtures.py (its README says how).
std::string fixture(const std::string& name) { return std::string(SAFEPATH_SOURCE_DIR) + "/tests/data/npz/" + name; }

// The message of the InputError `f` throws ("" if it throws nothing).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

void expect_arrays_as_stored(const std::string& path) {
  SCOPED_TRACE(path);
  const NpyArray f4 = read_npz_array(path, "f4");
  EXPECT_EQ(f4.descr, "<f4");
  EXPECT_EQ(f4.shape, (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(f4.values, (std::vector<double>{1.5, -2.25, 3.0, 4.0, 5.5, -6.125}));  // exact in float
  const NpyArray f8 = read_npz_array(path, "f8");
  EXPECT_EQ(f8.shape, (std::vector<std::size_t>{3}));
  EXPECT_EQ(f8.values, (std::vector<double>{0.1, -1e300, 2.5}));
  const NpyArray i2 = read_npz_array(path, "i2");
  EXPECT_EQ(i2.descr, "<i2");
  EXPECT_EQ(i2.shape, (std::vector<std::size_t>{2, 2}));
  EXPECT_EQ(i2.values, (std::vector<double>{-32768, 32767, 0, -1}));
  EXPECT_EQ(read_npz_array(path, "i4").values, (std::vector<double>{2147483647, -2147483648.0, 7}));
  EXPECT_EQ(read_npz_array(path, "u1").values, (std::vector<double>{0, 255}));
  const NpyArray step = read_npz_array(path, "step");
  EXPECT_TRUE(step.shape.empty());
  EXPECT_EQ(step.values, (std::vector<double>{1.0 / 1200}));
}

TEST(Npz, ReadsStoredEntries) { expect_arrays_as_stored(fixture("stored.npz")); }

TEST(Npz, ReadsDeflatedEntries) { expect_arrays_as_stored(fixture("deflate.npz")); }

TEST(Npz, ReadsNpyFormatVersionsTwoAndThree) {
  for (const char* name : {"v2", "v3"}) {
    const NpyArray a = read_npz_array(fixture("versions.npz"), name);
    EXPECT_EQ(a.shape, (std::vector<std::size_t>{2, 3})) << name;
    EXPECT_EQ(a.values, (std::vector<double>{1.5, -2.25, 3.0, 4.0, 5.5, -6.125})) << name;
  }
}

TEST(Npz, AMissingArrayIsNamedWithWhatTheArchiveHolds) {
  const std::string e = error_of([] { read_npz_array(fixture("stored.npz"), "topo"); });
  EXPECT_NE(e.find(fixture("stored.npz") + ": array 'topo'"), std::string::npos) << e;
  EXPECT_NE(e.find("f4, f8, i2, i4, u1, step"), std::string::npos) << e;
}

TEST(Npz, RefusesFortranOrderAndOtherDtypes) {
  const std::string fortran = error_of([] { read_npz_array(fixture("fortran.npz"), "a"); });
  EXPECT_NE(fortran.find("array 'a' fortran_order: False (C order)"), std::string::npos) << fortran;
  const std::string complex = error_of([] { read_npz_array(fixture("unsupported.npz"), "complex"); });
  EXPECT_NE(complex.find("array 'complex' descr"), std::string::npos) << complex;
  EXPECT_NE(complex.find("found '<c16'"), std::string::npos) << complex;
  const std::string big = error_of([] { read_npz_array(fixture("unsupported.npz"), "big_endian"); });
  EXPECT_NE(big.find("found '>f8'"), std::string::npos) << big;
}

TEST(Npz, AMissingFileIsAnInputError) {
  EXPECT_NE(error_of([] { read_npz_array("/nonexistent/x.npz", "a"); }).find("/nonexistent/x.npz: file"), std::string::npos);
}

// Every prefix of an archive is truncated (its end record is last), and each
// must say so on one line, never crash or throw anything else.
TEST(Npz, EveryTruncationIsAOneLineInputError) {
  for (const char* name : {"stored.npz", "deflate.npz"}) {
    const std::string bytes = slurp(fixture(name));
    for (std::size_t n = 0; n < bytes.size(); ++n) {
      const std::string e = error_of([&] { parse_npz_array(bytes.substr(0, n), name, "f4"); });
      ASSERT_FALSE(e.empty()) << name << " cut to " << n << " bytes was read";
      EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    }
    EXPECT_NE(error_of([&] { parse_npz_array(bytes.substr(0, bytes.size() - 1), name, "f4"); }).find("truncated"),
              std::string::npos);
  }
}

// Each byte flipped in turn: every array reads as before (the byte was a
// timestamp, say), or the reader says what is wrong as a one-line InputError;
// a corrupted value is always caught, by the CRC if nothing else.
TEST(Npz, EveryFlippedByteIsReadOrRefusedCleanly) {
  const std::vector<std::string> arrays = {"f4", "f8", "i2", "i4", "u1", "step"};
  for (const char* name : {"stored.npz", "deflate.npz"}) {
    const std::string bytes = slurp(fixture(name));
    std::vector<std::vector<double>> good;
    for (const auto& a : arrays) good.push_back(parse_npz_array(bytes, name, a).values);
    int refused = 0;
    for (std::size_t k = 0; k < bytes.size(); ++k) {
      std::string bad = bytes;
      bad[k] = static_cast<char>(bad[k] ^ 0x5a);
      try {
        for (std::size_t i = 0; i < arrays.size(); ++i)
          EXPECT_EQ(parse_npz_array(bad, name, arrays[i]).values, good[i])
              << name << " byte " << k << " changed array " << arrays[i] << " unnoticed";
      } catch (const core::InputError& e) {
        ++refused;
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
      }
    }
    EXPECT_GT(refused, static_cast<int>(bytes.size()) / 2) << name;
  }
}

TEST(Npz, ACorruptedValueFailsItsCrc) {
  std::string bytes = slurp(fixture("stored.npz"));
  // The first entry (f4.npy) is stored: its last data byte is part of -6.125.
  const std::size_t at = bytes.find("PK\x03\x04", 4) - 1;
  bytes[at] = static_cast<char>(bytes[at] ^ 1);
  const std::string e = error_of([&] { parse_npz_array(bytes, "x.npz", "f4"); });
  EXPECT_NE(e.find("x.npz: entry 'f4.npy': data matching its CRC-32"), std::string::npos) << e;
}

std::string npy(const std::string& header, const std::string& data, int version = 1) {
  std::string out = "\x93NUMPY";
  out += static_cast<char>(version);
  out += '\0';
  const std::size_t n = header.size();
  out += static_cast<char>(n & 0xff);
  out += static_cast<char>(n >> 8);
  if (version > 1) out += std::string(2, '\0');
  return out + header + data;
}

TEST(Npy, HeaderAndDataErrorsNameWhatWasExpected) {
  const std::string eight(8, '\0');
  EXPECT_EQ(parse_npy(npy("{'descr': '<f8', 'fortran_order': False, 'shape': (1,), }", eight), "w", "a").values,
            std::vector<double>{0.0});
  // Whitespace and key order are free; the trailing comma optional.
  EXPECT_EQ(parse_npy(npy("{ 'shape':(1 ,) ,'fortran_order':False,'descr':'<f8'}", eight), "w", "a").shape,
            std::vector<std::size_t>{1});
  struct Bad {
    std::string bytes, expected;
  };
  const std::vector<Bad> cases = {
      {"not a npy file", "w: a: a .npy file starting with"},
      {npy("{'descr': '<f8', 'shape': (1,)}", eight), "'fortran_order' entry"},
      {npy("{'descr': '<f8', 'fortran_order': False, 'shape': (2,), }", eight), "16 bytes of data after the header"},
      {npy("{'descr': '<f8', 'fortran_order': False, 'shape': (1,), }", eight + "x"), "found 9"},
      {npy("{'descr': '<f8', 'fortran_order': 0, 'shape': (1,), }", eight), "a string, True, False or a tuple"},
      {npy("{'descr': [('x', '<f8')], 'fortran_order': False, 'shape': (1,), }", eight), "structured dtypes"},
      {npy("{'descr': '<f8', 'fortran_order': False, 'shape': (1,-2), }", eight), "a whole number in the shape"},
      {npy("{'descr': '<f8', 'fortran_order': False, 'shape': (99999999999,99999999999), }", eight), "fits in memory"},
      {npy("{'descr': '<f8', 'fortran_order': False, 'shape': (1,)", eight), "',' or '}'"},
      {npy("{'descr': '<f8'", "") .substr(0, 12), "a complete .npy header"},
      {npy("{'descr': '<f8', 'fortran_order': False, 'shape': (1,), }", eight, 4), "version 1, 2 or 3, found 4"},
  };
  for (const Bad& b : cases) {
    const std::string e = error_of([&] { parse_npy(b.bytes, "w", "a"); });
    EXPECT_NE(e.find(b.expected), std::string::npos) << "'" << b.expected << "' in: " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

TEST(Zip, NotAZipArchiveIsNamed) {
  const std::string e = error_of([] { parse_npz_array(std::string(100, 'x'), "junk.npz", "a"); });
  EXPECT_NE(e.find("junk.npz: zip end-of-central-directory record"), std::string::npos) << e;
}

}  // namespace
}  // namespace safepath::io

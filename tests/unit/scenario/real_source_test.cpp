// Real-field recipes (lib/safepath/scenario/real_source.hpp) over the small .npz
// fixtures of tests/data/npz: what a recipe makes, what an uninstalled package
// gives, and every bad field named.
#include "safepath/scenario/real_field.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "safepath/core/error.hpp"
#include "safepath/io/r_dataset.hpp"
#include "support/temp_dir.hpp"

namespace safepath::scenario {
namespace {

using safepath::testing::TempDir;

std::string npz_fixture(const std::string& name) { return std::string(SAFEPATH_SOURCE_DIR) + "/tests/data/npz/" + name; }

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RealSource, MetresPerDegreeOnWgs84) {
  // At the equator: a · π/180 and a (1 − e²) · π/180.
  EXPECT_NEAR(metres_per_degree(0).lon, 111319.4908, 1e-4);
  EXPECT_NEAR(metres_per_degree(0).lat, 110574.2758, 1e-4);
  // Elsewhere the usual series for WGS 84 agree to a fraction of a metre:
  // 111132.954 − 559.822 cos 2φ + 1.175 cos 4φ (latitude) and
  // 111412.84 cos φ − 93.5 cos 3φ + 0.118 cos 5φ (longitude).
  for (double lat : {36.57, 45.0, 49.0}) {
    const double p = lat * M_PI / 180;
    EXPECT_NEAR(metres_per_degree(lat).lat, 111132.954 - 559.822 * std::cos(2 * p) + 1.175 * std::cos(4 * p), 0.5);
    EXPECT_NEAR(metres_per_degree(lat).lon, 111412.84 * std::cos(p) - 93.5 * std::cos(3 * p) + 0.118 * std::cos(5 * p), 0.5);
  }
  EXPECT_NEAR(metres_per_degree(-45).lon, metres_per_degree(45).lon, 1e-9);
}

// A recipe over the small fixture archives of tests/data/npz.
std::string recipe(const std::string& source_fields) {
  return R"({"id": "t", "grid": "t.asc", "source": {)" + source_fields + "}}";
}
const std::string kGood = R"("kind": "npz", "package": "p", "file": ")" + npz_fixture("stored.npz") +
                          R"(", "array": "f4", "first_row": "south", "first_col": "west", "cell": {"metres": [3, 2]},
      "crop": {"row": 0, "col": 0, "rows": 2, "cols": 3}, "normalisation": {"rule": "quantile", "q": 0.9})";

TEST(RealSource, AFixtureRecipeMakesAUnitField) {
  TempDir dir;
  const RealSource s = parse_real_source(recipe(kGood), dir.file("t.json"));
  EXPECT_EQ(s.grid_path, dir.file("t.asc"));
  const RealField made = make_real_field(s);
  ASSERT_FALSE(made.absent);
  EXPECT_EQ(made.field.cols(), 256);
  EXPECT_EQ(made.field.cell_size(), 1.0);
  EXPECT_GE(made.field.min_value(), 0.0);
  EXPECT_EQ(made.field.max_value(), 1.0);
  for (double v : made.field.values()) EXPECT_EQ(v, std::round(v * 1e6) / 1e6);
}

// All of datasets::volcano (87 × 61).
io::RMatrixQuery volcano_window() {
  io::RMatrixQuery q;
  q.r_package = "datasets";
  q.dataset = "volcano";
  q.rows = 87;
  q.cols = 61;
  return q;
}

TEST(RealSource, AnUninstalledPackageIsAbsentNotAnError) {
  std::string fields = kGood;
  fields.replace(fields.find(npz_fixture("stored.npz")), npz_fixture("stored.npz").size(), "/nonexistent/data.npz");
  const RealField made = make_real_field(parse_real_source(recipe(fields), "t.json"));
  EXPECT_TRUE(made.absent);
  EXPECT_EQ(made.missing, "/nonexistent/data.npz");
  // Without Rscript an R data set is absent in the same way.
  const io::RRead no_r = io::read_r_matrix(volcano_window(), "t.json", "no-such-Rscript-program");
  EXPECT_FALSE(no_r.matrix.has_value());
  EXPECT_EQ(no_r.missing, "Rscript");
}

TEST(RealSource, AnRDataSetIsReadWhenRIsInstalled) {
  if (!io::program_on_path("Rscript")) GTEST_SKIP() << "Rscript not installed (package r-base-core)";
  const auto m = io::read_r_matrix(volcano_window(), "t.json").matrix;
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->full_rows, 87);
  EXPECT_EQ(m->full_cols, 61);
  EXPECT_EQ(m->rows, 87);
  EXPECT_EQ(m->cols, 61);
  EXPECT_EQ(m->at(0, 0), 100);  // volcano[1, 1]
  EXPECT_EQ(*std::max_element(m->values.begin(), m->values.end()), 195);
  // A window is clipped to the matrix, and says where it starts.
  io::RMatrixQuery corner = volcano_window();
  corner.row = 85, corner.col = -3, corner.rows = 5, corner.cols = 5;
  const auto w = io::read_r_matrix(corner, "t.json").matrix;
  ASSERT_TRUE(w.has_value());
  EXPECT_EQ(w->row, 85);
  EXPECT_EQ(w->col, 0);
  EXPECT_EQ(w->rows, 2);
  EXPECT_EQ(w->cols, 2);
  EXPECT_EQ(w->at(1, 1), m->at(86, 1));
  // The transpose swaps rows and columns.
  io::RMatrixQuery turned = volcano_window();
  turned.transpose = true, turned.rows = 61, turned.cols = 87;
  const auto t = io::read_r_matrix(turned, "t.json").matrix;
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->full_rows, 61);
  EXPECT_EQ(t->at(5, 40), m->at(40, 5));
  const std::string e = error_of([] {
    io::RMatrixQuery q = volcano_window();
    q.dataset = "nosuchdata";
    io::read_r_matrix(q, "t.json");
  });
  EXPECT_NE(e.find("t.json: R data set datasets::nosuchdata"), std::string::npos) << e;
  EXPECT_NE(e.find("not found"), std::string::npos) << e;
  // An R package that is not installed is absent, not an error.
  io::RMatrixQuery other = volcano_window();
  other.r_package = "no.such.package";
  const io::RRead absent = io::read_r_matrix(other, "t.json");
  EXPECT_FALSE(absent.matrix.has_value());
  EXPECT_EQ(absent.missing, "R package no.such.package");
}

TEST(RealSource, NamesThatReachTheShellArePlain) {
  io::RMatrixQuery q = volcano_window();
  q.member = {"v'); system('true"};
  EXPECT_NE(error_of([&] { io::read_r_matrix(q, "t.json"); }).find("t.json: source.member: a plain R list element name"),
            std::string::npos);
  q = volcano_window();
  q.dataset = "";
  q.raster_file = "/tmp/a b.tif";
  EXPECT_NE(error_of([&] { io::read_r_matrix(q, "t.json"); }).find("t.json: source.file: a path of letters"),
            std::string::npos);
}

// Bad recipes (the binary's view of the same is in tests/catalogue/).
TEST(RealSource, BadSourceFieldsAreNamed) {
  struct Bad {
    std::string from, to, expected;
  };
  const std::vector<Bad> cases = {
      {R"("kind": "npz")", R"("kind": "zip")", "t.json: source.kind: 'npz', 'r_dataset' or 'raster_file', found \"zip\""},
      {R"("package": "p", )", "", "t.json: source.package: a string"},
      {R"("first_row": "south")", R"("first_row": "up")", "source.first_row: 'south' or 'north'"},
      {R"("cell": {"metres": [3, 2]})", R"("cell": {"metres": [3, 0]})", "source.cell.metres[1]: a number of metres > 0"},
      {R"("cell": {"metres": [3, 2]})", R"("cell": {"feet": 3})", "source.cell: {\"metres\""},
      {R"("rows": 2)", R"("rows": 1)", "source.crop.rows: a whole number >= 2, found 1"},
      {R"("col": 0)", R"("col": -1)", "source.crop.col: a whole number >= 0"},
      {R"("q": 0.9)", R"("q": 1.5)", "source.normalisation.q: a quantile in (0, 1], found 1.5"},
      {R"("cell": {"metres": [3, 2]})", R"("cell": {"degrees": {"lon_step": 0.1, "lat_step": 0.1, "lat_edges": [0, 95]}})",
       "source.cell.degrees.lat_edges[1]: a latitude in degrees within ±91, found 95"},
      {R"("cell": {"metres": [3, 2]})", R"("cell": {"degrees": {"lon_step": 0.1, "lat_step": -1, "lat_edges": [0, 9]}})",
       "source.cell.degrees.lat_step: a number of degrees > 0, found -1"},
      {R"("rule": "quantile")", R"("rule": "max")", "source.normalisation.rule: \"quantile\", found \"max\""},
      {R"("kind": "npz")", R"("kind": "npz", "vrm_window": 4)", "source.vrm_window: an odd number of cells in [3, 99], found 4"},
  };
  for (const Bad& b : cases) {
    std::string fields = kGood;
    fields.replace(fields.find(b.from), b.from.size(), b.to);
    const std::string e = error_of([&] { parse_real_source(recipe(fields), "t.json"); });
    EXPECT_NE(e.find(b.expected), std::string::npos) << "'" << b.expected << "' in: " << e;
  }
  EXPECT_NE(error_of([] { parse_real_source(R"({"grid": "t.asc"})", "t.json"); }).find("t.json: source: an object"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              parse_real_source(recipe(R"("kind": "r_dataset", "package": "r-base-core", "dataset": "volcano",
                "first_row": "south", "first_col": "east", "cell": {"degrees": {"lon_step": "a", "lat_step": "b",
                "lat_edges": ["c", "d"]}}, "crop": {"row": 0, "col": 0, "rows": 2, "cols": 2},
                "normalisation": {"rule": "quantile", "q": 0.9})"),
                                "t.json");
            }).find("t.json: source.cell: {\"metres\": [dx, dy]} or degrees as numbers for data read through R"),
            std::string::npos);
}

TEST(RealSource, DataThatDoNotFitTheRecipeAreNamed) {
  using Edits = std::vector<std::pair<std::string, std::string>>;
  auto made_with = [](const Edits& edits) {
    std::string fields = kGood;
    for (const auto& [from, to] : edits) fields.replace(fields.find(from), from.size(), to);
    return error_of([&] { make_real_field(parse_real_source(recipe(fields), "t.json")); });
  };
  const std::string degrees = R"("cell": {"degrees": {"lon_centres": "f8", "lat_centres": "u1"}})";
  const std::string metres = R"("cell": {"metres": [3, 2]})";
  const std::vector<std::pair<Edits, std::string>> cases = {
      {{{R"("cols": 3)", R"("cols": 4)"}},
       "t.json: source.crop: rows 0..1 and columns 0..3 inside the 2 × 3 raster of " + npz_fixture("stored.npz") +
           " array 'f4'"},
      {{{R"("array": "f4")", R"("array": "f8")"}}, "array 'f8': a 2-D array (rows × columns), found shape (3,)"},
      {{{R"("array": "f4")", R"("array": "topo")"}}, "array 'topo': an array of the .npz (it holds: f4, f8"},
      // Coordinate arrays: one per column, and in the stated orientation.
      {{{metres, R"("cell": {"degrees": {"lon_centres": "u1", "lat_centres": "u1"}})"}},
       "array 'u1': one coordinate per raster column (3), found shape (2,)"},
      {{{metres, degrees}, {R"("first_row": "south")", R"("first_row": "north")"}},
       "t.json: source.first_row: 'south': array 'u1' runs from 0.000000 to 255.000000"},
      {{{metres, degrees}}, "t.json: source.cell.degrees: a latitude within ±89°"},
      {{{metres, R"("cell": {"degrees": {"lon_step": "step", "lat_step": "step", "lat_edges": ["step", "f4"]}})"}},
       "array 'f4': one finite number, found shape (2, 3)"},
      {{{metres, R"("cell": {"degrees": {"lon_step": "step", "lat_step": "step", "lat_edges": ["step", "step"]}})"}},
       "t.json: source.cell.degrees.lat_edges: edges 2 rows × 0.000833° apart, found 0.000000 degrees"},
      // Steps and edges as numbers are held to the same rule.
      {{{metres, R"("cell": {"degrees": {"lon_step": 0.001, "lat_step": 0.001, "lat_edges": [10, 20]}})"}},
       "t.json: source.cell.degrees.lat_edges: edges 2 rows × 0.001000° apart, found 10.000000 degrees"},
  };
  for (const auto& [edits, expected] : cases) {
    const std::string e = made_with(edits);
    EXPECT_NE(e.find(expected), std::string::npos) << "'" << expected << "' in: " << e;
  }
}

}  // namespace
}  // namespace safepath::scenario

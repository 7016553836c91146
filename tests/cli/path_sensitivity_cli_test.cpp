// The path study's sensitivity runs (hull length x LOS acceptance distance,
// and the undilated field): one planned and one executed row per setting, the
// main setting's rows equal to the study's own, and the settings really differ.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "safepath/core/atomic_file.hpp"
#include "safepath/field/esri_ascii.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/study/analysis/path_sensitivity.hpp"
#include "safepath/study/report/sensitivity_tables.hpp"
#include "support/temp_dir.hpp"

namespace safepath::study {
namespace {

using safepath::testing::run_tool;
using safepath::testing::TempDir;

// A 64 m field with a ridge of obstacles across the diagonal, open at both ends:
// every path bends round it, so the guidance has corners to handle.
std::string small_field(const TempDir& dir) {
  field::Field f(64, 64, 1.0);
  for (int r = 0; r < f.rows(); ++r)
    for (int c = 0; c < f.cols(); ++c) {
      const auto p = f.cell_center(c, r);
      const double across = (p.x + p.y - 64) / std::sqrt(2.0), along = (p.x - p.y) / std::sqrt(2.0);
      const double ridge = std::abs(along) < 22 ? 0.88 * std::exp(-across * across / 80) : 0.0;
      f.at(c, r) = std::round((0.1 + ridge) * 1e6) / 1e6;
    }
  field::write_asc(dir.file("small.asc"), f);
  return dir.file("small.asc");
}

std::string args(const std::string& field, const std::string& out) {
  return "--scenarios " + field + " --bin 4 --iterations 400 --alphas 0,0.75 --jobs 2 --sensitivity-lengths 6,12 "
         "--sensitivity-switches 0,10 --sensitivity-dilations 0 --out " + out + " --tables " + out + "/tables";
}

TEST(PathSensitivity, EverySettingHasItsRowsAndTheMainOneEqualsTheStudy) {
  TempDir dir;
  const std::string field = small_field(dir);
  const auto r = run_tool("path_study", args(field, dir.file("p")), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::TextTable sens = io::read_text_csv(dir.file("p/paths_sensitivity.csv"));
  const io::TextTable paths = io::read_text_csv(dir.file("p/paths.csv"));
  // 3 default planners x (2 hulls x 2 distances + 1 undilated) x {planned, executed}.
  ASSERT_EQ(sens.rows.size(), 3u * 5u * 2u);
  const auto col = [&](const char* name) { return sens.column_index(name); };
  const std::size_t cl = col("vessel_length_m"), cr = col("switch_distance_m"), cd = col("dilation_m"),
                    crho = col("turning_radius_m"), cp = col("planner"), cph = col("phase"), clen = col("length_m");
  std::map<std::string, double> radius;
  std::map<std::string, std::string> length;  // planner/phase/L/R/dilation -> length cell
  for (const auto& row : sens.rows) {
    EXPECT_EQ(row[sens.column_index("alpha")], "0.75");
    radius[row[cl]] = std::stod(row[crho]);
    length[row[cp] + "/" + row[cph] + "/" + row[cl] + "/" + row[cr] + "/" + row[cd]] = row[clen];
  }
  // The hull is Froude-scaled, so its turning circle (and the Dubins radius) doubles with its length.
  EXPECT_NEAR(radius["12"], 2 * radius["6"], 0.02 * radius["12"]);
  // The main setting (6 m hull, R = 0, dilation 5) is the study's own plan and run, cell for cell.
  for (const auto& row : paths.rows) {
    if (row[paths.column_index("alpha")] != "0.75") continue;
    const std::string key = row[paths.column_index("planner")] + "/" + row[paths.column_index("phase")] + "/6/0/5";
    ASSERT_TRUE(length.count(key)) << key;
    EXPECT_EQ(length[key], row[paths.column_index("length_m")]) << key;
  }
  // A 10 m acceptance distance hands over early: a different executed path from the same plan.
  EXPECT_EQ(length["astar/planned/6/0/5"], length["astar/planned/6/10/5"]);
  EXPECT_NE(length["astar/executed/6/0/5"], length["astar/executed/6/10/5"]);

  for (const char* f : {"p/tables/sensitivity.md", "p/tables/sensitivity.csv", "p/tables/sensitivity_claims.csv",
                        "p/sensitivity_wide.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir.file(f))) << f;
  const auto settings = read_sensitivity(dir.file("p/paths_sensitivity.csv"));
  ASSERT_EQ(settings.size(), 5u);
  EXPECT_EQ(settings.back().label, "6 m hull, R = 0 m, dilation 0 m");
  for (const auto& s : settings) {
    ASSERT_EQ(s.claims.size(), 3u);  // P5-P7
    EXPECT_EQ(s.claims[0].id, "P5");
    EXPECT_EQ(s.alpha, 0.75);
  }

  // The table's preamble names the alpha the runs planned with; runs at
  // another alpha than the paper's leave P5-P7 untested, and it says so.
  const std::string md = core::read_file(dir.file("p/tables/sensitivity.md"));
  EXPECT_NE(md.find("at α = 0.75: "), std::string::npos) << md.substr(0, 200);
  EXPECT_EQ(md.find("untested"), std::string::npos);
  std::string csv = core::read_file(dir.file("p/paths_sensitivity.csv"));
  const std::size_t header_end = csv.find('\n');
  for (std::size_t at = csv.find(",0.75,", header_end); at != std::string::npos; at = csv.find(",0.75,", at))
    csv.replace(at, 6, ",2,");
  core::write_file_atomically(dir.file("at2.csv"), csv);
  std::filesystem::create_directories(dir.file("at2"));
  write_sensitivity_tables(dir.file("at2.csv"), dir.file("at2"), dir.file("at2"));
  const std::string md2 = core::read_file(dir.file("at2/sensitivity.md"));
  EXPECT_NE(md2.find("at α = 2: "), std::string::npos) << md2.substr(0, 200);
  EXPECT_NE(md2.find("runs at another α leave them untested"), std::string::npos) << md2.substr(0, 400);
}

TEST(PathSensitivity, BadSettingsAreOneLineErrorsNamingTheFlag) {
  TempDir dir;
  const std::string field = small_field(dir);
  for (const char* bad : {"--switch-distance -1", "--dilation -2", "--sensitivity-lengths 6,0",
                          "--sensitivity-switches 0,-5", "--sensitivity-dilations -1"}) {
    const std::string flag = std::string(bad).substr(0, std::string(bad).find(' '));
    const auto r = run_tool("path_study", args(field, dir.file("p")) + " " + bad, dir);
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find(flag), std::string::npos) << bad << ": " << r.err;
  }
}

}  // namespace
}  // namespace safepath::study

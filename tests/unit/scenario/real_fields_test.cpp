// The committed real fields (scenarios/real/, docs/design.md §4.1): each
// regenerates from its package to the byte and is a safe-path problem.
#include "safepath/scenario/real_field.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <vector>

#include "safepath/field/esri_ascii.hpp"
#include "safepath/scenario/family.hpp"
#include "safepath/scenario/scenario.hpp"
#include "support/temp_dir.hpp"

namespace safepath::scenario {
namespace {

namespace fs = std::filesystem;
using safepath::testing::slurp;

const std::string kRealDir = std::string(SAFEPATH_SCENARIO_DIR) + "/real";
const std::vector<std::string> kRealFields = {
    "bei",          "clmfires",     "etopo_atlantic", "etopo_azores",     "etopo_galapagos",
    "etopo_hawaii", "gorillas",     "jacksboro",      "luxembourg",       "olinda",
    "prism_appalachia", "prism_sierra", "vancouver",  "volcano"};

// The raster a recipe reads: its file (and array), or its R data set.
std::string raster_of(const RealSource& s) {
  if (s.kind == RealSource::Kind::r_dataset) {
    std::string r = s.r_package + "::" + s.dataset;
    for (const auto& m : s.member) r += "$" + m;
    return r;
  }
  return s.file + (s.array.empty() ? "" : ":" + s.array);
}

TEST(RealFields, EveryCommittedRecipeIsListedHere) {
  std::vector<std::string> ids;
  for (const auto& e : fs::directory_iterator(kRealDir))
    if (e.path().extension() == ".json" && has_real_source(nlohmann::json::parse(slurp(e.path().string()))))
      ids.push_back(e.path().stem().string());
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, kRealFields);
}

// Windows of one raster are one cluster when fields are judged together
// (scenario::cluster_of: the id up to its first '_'), so the ids must say
// which raster each window is of: one prefix per raster, one raster per prefix.
TEST(RealFields, WindowsOfOneRasterShareAClusterAndNoOthersDo) {
  std::map<std::string, std::string> raster_of_cluster, cluster_of_raster;
  for (const std::string& id : kRealFields) {
    SCOPED_TRACE(id);
    const std::string raster = raster_of(read_real_source(kRealDir + "/" + id + ".json"));
    const std::string cluster = cluster_of(id);
    const auto a = raster_of_cluster.emplace(cluster, raster).first;
    EXPECT_EQ(a->second, raster) << "cluster " << cluster << " spans two rasters";
    const auto b = cluster_of_raster.emplace(raster, cluster).first;
    EXPECT_EQ(b->second, cluster) << raster << " is split over two clusters";
  }
  EXPECT_EQ(raster_of_cluster.size(), 10u);
}

// The committed .asc is what the recipe makes from the installed package, to
// the byte (skipped where the package is not installed).
TEST(RealFields, RegenerateByteForByteFromThePackageData) {
  std::vector<std::string> absent;
  for (const std::string& id : kRealFields) {
    SCOPED_TRACE(id);
    const RealSource source = read_real_source(kRealDir + "/" + id + ".json");
    EXPECT_EQ(source.id, id);
    EXPECT_EQ(source.grid_path, kRealDir + "/" + id + ".asc");
    const RealField made = make_real_field(source);
    if (made.absent) {
      absent.push_back(id + ": " + made.missing + " not installed (package " + source.package + ")");
      continue;
    }
    EXPECT_EQ(field::format_asc(made.field), slurp(source.grid_path))
        << id << " no longer regenerates from " << source.package << " (committed from " << source.package_version << ")";
  }
  if (!absent.empty()) {
    std::string why;
    for (const auto& a : absent) why += (why.empty() ? "" : "; ") + a;
    GTEST_SKIP() << why;
  }
}

// Each is a full-size grid normalised to a maximum of 1, as the families are
// (that it is a safe-path problem: tests/unit/problem/safe_path_problems_test.cpp).
TEST(RealFields, AreFullSizeAndNormalised) {
  for (const std::string& id : kRealFields) {
    SCOPED_TRACE(id);
    const Scenario s = load_scenario(id, SAFEPATH_SCENARIO_DIR);
    EXPECT_EQ(s.truth.cols(), kRealFieldCells);
    EXPECT_EQ(s.truth.rows(), kRealFieldCells);
    EXPECT_EQ(s.truth.max_value(), 1.0);
  }
}

}  // namespace
}  // namespace safepath::scenario

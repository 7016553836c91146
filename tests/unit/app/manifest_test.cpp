#include "safepath/app/manifest.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>

#include "safepath/core/unit_store.hpp"
#include "safepath/scenario/scenario.hpp"
#include "support/temp_dir.hpp"

namespace safepath::app {
namespace {

TEST(Manifest, NamesCommitBuildLibrariesAndMachine) {
  const nlohmann::json m = environment_manifest(SAFEPATH_SOURCE_DIR);
  const std::string commit = m["git"]["commit"];
  EXPECT_TRUE(commit == "unknown" || std::regex_match(commit, std::regex("[0-9a-f]{40}"))) << commit;
  EXPECT_TRUE(m["git"]["dirty"].is_boolean());
  EXPECT_FALSE(m["build"]["build_type"].get<std::string>().empty());
  EXPECT_NE(m["build"]["flags"].get<std::string>().find("-Wall"), std::string::npos);
  EXPECT_EQ(m["libraries"]["ompl"], "1.5.2");
  EXPECT_TRUE(std::regex_match(m["libraries"]["eigen"].get<std::string>(), std::regex("3\\.[0-9]+\\.[0-9]+")));
  EXPECT_GE(m["machine"]["hardware_threads"].get<int>(), 1);
}

TEST(UnitsManifest, CountsEachStoresFilesByCommitAndSplitsComputedFromReused) {
  safepath::testing::TempDir dir;
  const core::UnitStore kernel(dir.file("data/units/kernel_rmse"), "kernel v1"), memo(dir.file("data/units/refits"), "memo");
  const core::UnitStore vecchia(dir.file("data/vecchia_raw/units/kernel_rmse"), "kernel v1 vecchia");
  const core::UnitStore variant(dir.file("data/nn_sensitivity/centred/units/kernel_rmse"), "kernel v1 centred");  // deeper
  kernel.save("old", "1\n");
  std::filesystem::remove(core::record_path(kernel.path("old")));  // saved before unit records
  std::filesystem::last_write_time(kernel.path("old"), std::filesystem::file_time_type::clock::now() - std::chrono::hours(2));
  const long long since =
      std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch()).count() - 60;
  kernel.save("new", "2\n");
  memo.save("fit", "3\n");
  vecchia.save("v", "4\n");
  variant.save("c", "5\n");
  const nlohmann::json u = units_manifest(dir.path().string(), since);
  ASSERT_EQ(u.size(), 3u) << u.dump(1) << " (the refit memo is no study's results)";
  EXPECT_EQ(u[0]["dir"], "data/nn_sensitivity/centred/units/kernel_rmse");
  EXPECT_EQ(u[1]["dir"], "data/units/kernel_rmse");
  EXPECT_EQ(u[2]["dir"], "data/vecchia_raw/units/kernel_rmse");
  const std::string commit = core::build_revision().commit + (core::build_revision().dirty ? "+dirty" : "");
  EXPECT_EQ(u[1]["unit_files"], 2);
  EXPECT_EQ(u[1]["commits"][commit], 1);
  EXPECT_EQ(u[1]["commits"]["unknown"], 1);
  EXPECT_EQ(u[1]["computed"]["unit_files"], 1);
  EXPECT_EQ(u[1]["computed"]["commits"][commit], 1);
  EXPECT_EQ(u[1]["reused"]["unit_files"], 1);
  EXPECT_EQ(u[1]["reused"]["commits"]["unknown"], 1);
  EXPECT_EQ(u[1]["settings"][kernel.settings_hash()], "kernel v1");
  EXPECT_EQ(u[1]["files"]["unknown"][0], "old." + kernel.settings_hash() + ".csv");
  // Without the run's start there is no split; the same folder gives the same record.
  const nlohmann::json plain = units_manifest(dir.path().string());
  EXPECT_FALSE(plain[1].contains("computed"));
  EXPECT_EQ(plain.dump(), units_manifest(dir.path().string()).dump());
}

}  // namespace
}  // namespace safepath::app

#include "safepath/core/unit_store.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "safepath/core/error.hpp"
#include "support/temp_dir.hpp"

namespace safepath::core {
namespace {

using safepath::testing::TempDir;

TEST(UnitStore, SavedUnitsAreDoneAndAssembleInTheGivenOrder) {
  TempDir dir;
  UnitStore store(dir.file("units"), "settings v1");
  EXPECT_FALSE(store.done("b/se"));
  store.save("b/se", "b,se,1\n");
  store.save("a/se", "a,se,2\n");
  EXPECT_TRUE(store.done("b/se"));
  store.assemble(dir.file("out.csv"), "scenario,kernel,x", {"a/se", "b/se"});
  EXPECT_EQ(safepath::testing::slurp(dir.file("out.csv")), "scenario,kernel,x\na,se,2\nb,se,1\n");
}

TEST(UnitStore, OtherSettingsDoNotSeeEachOthersUnits) {
  TempDir dir;
  UnitStore v1(dir.file("units"), "turns=10"), v2(dir.file("units"), "turns=20");
  v1.save("a/se", "x\n");
  EXPECT_TRUE(v1.done("a/se"));
  EXPECT_FALSE(v2.done("a/se"));
}

TEST(UnitStore, EachSavedUnitHasARecordOfItsCommitAndSettingsAndItsRowsUnchanged) {
  TempDir dir;
  UnitStore store(dir.file("units"), "turns=10 bin=5");
  store.save("a/se", "a,se,1\n");
  EXPECT_EQ(safepath::testing::slurp(store.path("a/se")), "a,se,1\n") << "the rows file holds the rows only";
  const auto record = read_record(store.path("a/se"));
  ASSERT_TRUE(record);
  EXPECT_EQ(record->settings, "turns=10 bin=5");
  EXPECT_EQ(record->commit, build_revision().commit);
  EXPECT_EQ(record_path(store.path("a/se")), dir.file("units/a_se." + store.settings_hash() + ".prov"));
  const std::string& commit = build_revision().commit;
  EXPECT_TRUE(commit == "unknown" || (commit.size() == 40 && commit.find_first_not_of("0123456789abcdef") ==
                                                                 std::string::npos))
      << commit;
  EXPECT_EQ(settings_hash_of(store.path("a/se")), store.settings_hash());
}

TEST(UnitStore, AUnitSavedBeforeRecordsIsStillReusedAndHasNone) {
  TempDir dir;
  UnitStore store(dir.file("units"), "turns=10");
  store.save("a/se", "x\n");
  std::filesystem::remove(record_path(store.path("a/se")));
  EXPECT_TRUE(store.done("a/se"));
  EXPECT_EQ(store.load("a/se"), "x\n");
  EXPECT_FALSE(read_record(store.path("a/se")));
}

TEST(UnitStore, AMalformedRecordNamesItsFile) {
  TempDir dir;
  UnitStore store(dir.file("units"), "k");
  store.save("u", "x\n");
  dir.write("units/u." + store.settings_hash() + ".prov", "garbage\n");
  try {
    read_record(store.path("u"));
    ADD_FAILURE() << "accepted a malformed record";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(".prov: line 1: 'safepath unit record v1'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace safepath::core

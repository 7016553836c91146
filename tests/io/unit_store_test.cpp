#include "safepath/io/unit_store.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>

#include "support/temp_dir.hpp"

namespace safepath::io {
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

TEST(ParallelFor, RunsEveryIndexOnceAndPropagatesErrors) {
  std::vector<std::atomic<int>> hits(50);
  parallel_for(50, 2, [&](int i) { ++hits[i]; });
  for (auto& h : hits) EXPECT_EQ(h.load(), 1);
  EXPECT_THROW(parallel_for(10, 2, [](int i) {
                 if (i == 3) throw std::runtime_error("unit 3 failed");
               }),
               std::runtime_error);
}

}  // namespace
}  // namespace safepath::io

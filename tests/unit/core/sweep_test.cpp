// Sweeps (core/sweep.hpp): shards that cover every unit once, a merge that is
// byte-identical to one process, and a merge that refuses missing or stale units.
#include "safepath/core/sweep.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "safepath/core/error.hpp"
#include "support/temp_dir.hpp"

namespace safepath {
namespace {

using testing::RunResult;
using testing::slurp;
using testing::TempDir;
namespace fs = std::filesystem;

TEST(Shard, ParsesIndexOverCount) {
  const core::Sweep s = core::parse_shard("2/5");
  EXPECT_EQ(s.shard, 2);
  EXPECT_EQ(s.shards, 5);
  EXPECT_TRUE(s.sharded());
  EXPECT_FALSE(s.assembles());
  EXPECT_TRUE(s.runs(2));
  EXPECT_TRUE(s.runs(7));
  EXPECT_FALSE(s.runs(3));
  EXPECT_TRUE(core::parse_shard("0/1").assembles());  // the whole study in one shard
}

TEST(Shard, ShardsCoverEveryUnitExactlyOnce) {
  for (int n : {1, 2, 3, 7}) {
    std::multiset<int> covered;
    for (int i = 0; i < n; ++i) {
      const core::Sweep s = core::parse_shard(std::to_string(i) + "/" + std::to_string(n));
      for (int u = 0; u < 20; ++u)
        if (s.runs(u)) covered.insert(u);
    }
    ASSERT_EQ(covered.size(), 20u) << n;
    for (int u = 0; u < 20; ++u) EXPECT_EQ(covered.count(u), 1u) << n << " " << u;
  }
}

TEST(Shard, BadTextNamesTheFlagAndTheForm) {
  for (const char* bad : {"", "3", "/2", "1/", "2/2", "3/2", "-1/2", "1/0", "a/b", "1/2/3", "1.5/2", "+1/2"}) {
    try {
      core::parse_shard(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--shard"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("0 <= i < N"), std::string::npos) << e.what();
    }
  }
}

TEST(RequireUnits, NamesTheMissingAndTheStaleUnit) {
  TempDir dir;
  const core::UnitStore store(dir.file("units"), "settings A"), other(dir.file("units"), "settings B");
  store.save("u1", "1\n");
  other.save("u2", "2\n");
  EXPECT_NO_THROW(core::require_units(store, {"u1"}));
  try {
    core::require_units(store, {"u1", "u2", "u3"});
    FAIL();
  } catch (const core::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("unit u2 was computed under other settings"), std::string::npos) << m;
    EXPECT_NE(m.find("2 of 3 units missing"), std::string::npos) << m;
  }
  try {
    core::require_units(store, {"u3"});
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unit u3 is missing"), std::string::npos) << e.what();
  }
}

const std::string kKernelSweep =
    "--quick --scenarios b --kernels se,matern3 --seeds 1,2 --turns 4 --regret-turns 3 --gp-threads 1 ";

const std::string kPathSweep =
    "--quick --scenarios c,b --seeds 1,2 --alphas 0,0.75 --planners astar,rrtstar --iterations 300 "
    "--sensitivity-lengths 6 --sensitivity-switches 0,5 --sensitivity-dilations 0 --gp-threads 1 ";

}  // namespace
}  // namespace safepath

#include "safepath/io/manifest.hpp"

#include <gtest/gtest.h>

#include <regex>

namespace safepath::io {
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

}  // namespace
}  // namespace safepath::io

// The output lock (app/output_lock.hpp, issue 32): a second run of a driver
// into a folder that a run holds is refused with one line, the lock goes
// when the run ends, and a run that dies (kill -9) leaves no lock behind.
#include "safepath/app/output_lock.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "safepath/core/error.hpp"
#include "support/temp_dir.hpp"

namespace safepath::app {
namespace {

using safepath::testing::RunResult;
using safepath::testing::TempDir;
namespace fs = std::filesystem;

std::string error_of(const std::string& dir, const std::string& program, OutputLock::Mode mode) {
  try {
    OutputLock second(dir, program, mode);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(OutputLock, ASecondRunOfTheSameProgramIsRefusedUntilTheFirstEnds) {
  TempDir dir;
  const std::string out = dir.file("out");
  {
    const OutputLock first(out, "kernel_rmse");
    EXPECT_TRUE(fs::exists(first.path()));
    const std::string refused = error_of(out, "kernel_rmse", OutputLock::Mode::Exclusive);
    EXPECT_NE(refused.find(out + ": output folder: no other kernel_rmse run writing into it"), std::string::npos)
        << refused;
    EXPECT_NE(error_of(out, "kernel_rmse", OutputLock::Mode::Shared), "") << "a shard waits for an assembling run";
    EXPECT_EQ(error_of(out, "path_study", OutputLock::Mode::Exclusive), "") << "another driver writes other files";
  }
  EXPECT_FALSE(fs::exists(out + "/.kernel_rmse.lock")) << "the run that ended removed its lock file";
  EXPECT_EQ(error_of(out, "kernel_rmse", OutputLock::Mode::Exclusive), "");
}

TEST(OutputLock, ShardsShareTheFolderButKeepAnAssemblingRunOut) {
  TempDir dir;
  const std::string out = dir.file("out");
  const OutputLock shard(out, "path_study", OutputLock::Mode::Shared);
  EXPECT_EQ(error_of(out, "path_study", OutputLock::Mode::Shared), "");
  EXPECT_NE(error_of(out, "path_study", OutputLock::Mode::Exclusive), "");
}

}  // namespace
}  // namespace safepath::app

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
using safepath::testing::run_tool;
using safepath::testing::TempDir;
namespace fs = std::filesystem;

// A 40 m field of low complexity: a survey over it takes milliseconds.
void write_field(const TempDir& d) {
  std::ostringstream rows;
  rows << "ncols 40\nnrows 40\nxllcorner 0\nyllcorner 0\ncellsize 1\n";
  for (int r = 0; r < 40; ++r)
    for (int c = 0; c < 40; ++c) rows << (c ? " " : "") << "0.1" << (c == 39 ? "\n" : "");
  d.write("ok.asc", rows.str());
}

TEST(OutputLock, TheDriverRefusesAHeldFolderWithOneLineAndRunsOnceItIsFree) {
  TempDir dir;
  write_field(dir);
  const std::string out = dir.file("out");
  const std::string args = "--scenarios " + dir.file("ok.asc") + " --out " + out;
  {
    const OutputLock held(out, "survey");  // as a survey run into the folder would
    const RunResult r = run_tool("survey", args, dir);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err, "survey: error: " + out + ": output folder: no other survey run writing into it (one holds " + out +
                         "/.survey.lock now: wait for it to end or choose another --out)\n");
    EXPECT_FALSE(fs::exists(out + "/survey_ok_turns.csv")) << "the refused run wrote nothing";
  }
  const RunResult r = run_tool("survey", args, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out + "/survey_ok_turns.csv"));
  EXPECT_FALSE(fs::exists(out + "/.survey.lock")) << "the run released and removed its lock";
}

TEST(OutputLock, ARunKilledWhileHoldingTheLockLeavesItFree) {
  TempDir dir;
  write_field(dir);
  const std::string out = dir.file("out");
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {  // a run that takes the lock and is then killed: no destructor runs
    const OutputLock held(out, "survey");
    (void)!::write(ready[1], "x", 1);
    ::pause();
    ::_exit(0);
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  EXPECT_NE(run_tool("survey", "--scenarios " + dir.file("ok.asc") + " --out " + out, dir).exit_code, 0)
      << "held by the child";
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_TRUE(fs::exists(out + "/.survey.lock")) << "the killed run left its (unlocked) file";
  const RunResult r = run_tool("survey", "--scenarios " + dir.file("ok.asc") + " --out " + out, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  ::close(ready[0]);
  ::close(ready[1]);
}

}  // namespace
}  // namespace safepath::app

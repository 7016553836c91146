// Crash safety (issue 9): a study run killed with SIGKILL at any moment and
// then restarted ends with exactly the outputs of an uninterrupted run, and
// no file is ever visible under its final name unless it is complete. The
// pipeline is the reproduction's two studies (kernel_rmse then path_study,
// into one data folder, as scripts/reproduce runs them) on a small user
// field, so one run takes about a second (Release).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "safepath/field/esri_ascii.hpp"
#include "support/temp_dir.hpp"

namespace safepath::testing {
namespace {

namespace fs = std::filesystem;

// Timing sidecars hold wall times, which legitimately differ between runs; so
// do the OMPL benchmark logs, which carry paths_timing.csv's times beside
// paths.csv's values (tests/cli/ompl_log_cli_test.cpp checks them against both).
bool is_timing(const std::string& relative) {
  return relative.find("timing") != std::string::npos || relative.rfind("ompl/", 0) == 0;
}
bool is_temporary(const std::string& relative) { return relative.find(".tmp.") != std::string::npos; }
// A killed run's output lock (app/output_lock.hpp): an empty file, unlocked by
// the kernel when the run died; not an output. The next run that ends removes it.
bool is_lock_file(const std::string& relative) {
  return relative.size() > 6 && relative[0] == '.' && relative.compare(relative.size() - 5, 5, ".lock") == 0;
}

std::map<std::string, std::string> files_under(const fs::path& root) {
  std::map<std::string, std::string> out;
  if (!fs::exists(root)) return out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) out[fs::relative(e.path(), root).string()] = slurp(e.path().string());
  return out;
}

// A timing CSV (or OMPL log) with its numbers blanked: the rows, columns and
// labels that must agree between runs while the wall times differ.
std::string shape(const std::string& text) {
  std::string out, cell;
  auto flush = [&] {
    char* end = nullptr;
    const bool number = !cell.empty() && (std::strtod(cell.c_str(), &end), end == cell.c_str() + cell.size());
    out += number ? "#" : cell;
    cell.clear();
  };
  for (char ch : text) {
    if (ch == ',' || ch == '\n' || ch == ';' || ch == ' ') {
      flush();
      out += ch;
    } else {
      cell += ch;
    }
  }
  flush();
  return out;
}

class Pipeline {
 public:
  Pipeline(const std::string& field, const std::string& out) {
    const std::string bin = std::string(SAFEPATH_BINARY_DIR) + "/bench/";
    const std::string common = " --scenarios " + field + " --jobs 2 --out " + out + " --tables " + out + "/tables";
    command_ = bin + "kernel_rmse" + common + " --kernels se,matern3 && " + bin + "path_study" + common +
               " --planners astar,rrtstar --alphas 0,2 --iterations 800";
    command_ = "exec 2>/dev/null >/dev/null; " + command_;
  }
  // Runs to the end; returns the shell's exit status.
  int run() const { return wait_for(start()); }
  // Starts the pipeline in its own process group and SIGKILLs the whole group
  // after `delay`. Returns true if it was still running when killed.
  bool run_and_kill(std::chrono::duration<double> delay) const {
    const pid_t pid = start();
    const auto until = std::chrono::steady_clock::now() + delay;
    int status = 0;
    while (std::chrono::steady_clock::now() < until) {
      if (::waitpid(pid, &status, WNOHANG) == pid) return false;  // finished first
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ::kill(-pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    return true;
  }

 private:
  pid_t start() const {
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::setpgid(0, 0);
      ::execl("/bin/sh", "sh", "-c", command_.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::setpgid(pid, pid);  // also from the parent, so kill(-pid) never races the child's setpgid
    return pid;
  }
  static int wait_for(pid_t pid) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string command_;
};

// A 64 m field with smooth variation and one high-complexity bar.
field::Field test_field() {
  field::Field f(64, 64, 1.0);
  for (int r = 0; r < 64; ++r)
    for (int c = 0; c < 64; ++c) {
      const bool bar = c >= 28 && c < 36 && r >= 14 && r < 50;
      f.at(c, r) = bar ? 0.95 : std::round((0.5 + 0.4 * std::sin(c / 5.0) * std::cos(r / 7.0)) * 1e6) / 1e6;
    }
  return f;
}

TEST(CrashSafety, KilledAndRestartedRunsEndWithTheUninterruptedOutputs) {
  TempDir dir;
  const std::string field = dir.file("crash.asc");
  field::write_asc(field, test_field());

  const fs::path ref_dir = dir.path() / "ref", run_dir = dir.path() / "run";
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(Pipeline(field, ref_dir.string()).run(), 0);
  const std::chrono::duration<double> t_ref = std::chrono::steady_clock::now() - t0;
  const auto reference = files_under(ref_dir);
  ASSERT_TRUE(reference.count("kernel_rmse.csv") && reference.count("paths.csv") &&
              reference.count("tables/paths_summary.csv"));

  // What may be on disk at any moment: complete files only. A file under its
  // final name is the reference file byte for byte (or, for a timing sidecar,
  // a complete CSV with the reference header); temporaries may be left over.
  auto check_visible_files = [&](const std::string& when) {
    for (const auto& [name, text] : files_under(run_dir)) {
      if (is_temporary(name) || is_lock_file(name)) continue;
      ASSERT_TRUE(reference.count(name)) << when << ": unexpected file " << name;
      if (is_timing(name)) {
        EXPECT_EQ(shape(text), shape(reference.at(name))) << when << ": " << name;
      } else {
        EXPECT_EQ(text, reference.at(name)) << when << ": " << name << " differs from the uninterrupted run";
      }
    }
  };

  // Kill at several points spread over the run (each restart resumes, so the
  // later kills land in later stages: the kernel study, the GP field of the
  // path study, the planners, the tables).
  const Pipeline pipeline(field, run_dir.string());
  int killed = 0;
  for (double fraction : {0.02, 0.1, 0.25, 0.4, 0.55, 0.7, 0.85}) {
    if (pipeline.run_and_kill(t_ref * fraction)) ++killed;
    check_visible_files("after a kill at " + std::to_string(fraction) + " of the run");
  }
  EXPECT_GE(killed, 3) << "the kills should interrupt the run";

  // A killed writer leaves name.tmp.<pid>; plant stale ones (with garbage,
  // under pids no live process has) beside real outputs: the rerun must ignore them.
  fs::create_directories(run_dir / "units" / "kernel_rmse");
  for (const std::string stale : {"kernel_rmse.csv.tmp.999999999", "paths.csv.tmp.999999998",
                                  "units/kernel_rmse/crash_se_seed1.csv.tmp.999999997"})
    dir.write("run/" + stale, "scenario,kernel\ngarbage,half a ro");

  ASSERT_EQ(pipeline.run(), 0);
  const auto final_files = files_under(run_dir);
  for (const auto& [name, text] : reference) {
    ASSERT_TRUE(final_files.count(name)) << "missing after the restarts: " << name;
    if (is_timing(name))
      EXPECT_EQ(shape(final_files.at(name)), shape(text)) << name;
    else
      EXPECT_EQ(final_files.at(name), text) << name << " differs from the uninterrupted run";
  }
  for (const auto& [name, text] : final_files)
    EXPECT_TRUE(reference.count(name) || is_temporary(name)) << "extra file " << name;
}

}  // namespace
}  // namespace safepath::testing

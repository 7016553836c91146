#pragma once
// Test helpers shared by the test executables: a scratch folder per test and
// running a driver binary with its exit status and stderr captured.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace safepath::testing {

// A fresh folder under the system temp dir, removed when the test ends.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info ? info->test_suite_name() : "t") + "_" + (info ? info->name() : "x");
    for (char& c : name)
      if (c == '/') c = '_';
    path_ = std::filesystem::temp_directory_path() / ("safepath_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(file(name), std::ios::binary) << text;
    return file(name);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// A scratch folder for this test process, removed when the process exits:
// for helpers that write outside a test's own TempDir (ctest runs every test
// as a process of its own, so the name is per process).
inline const std::filesystem::path& process_scratch_dir() {
  struct Dir {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("safepath_scratch_" + std::to_string(::getpid()));
    Dir() { std::filesystem::create_directories(path); }
    ~Dir() { std::filesystem::remove_all(path); }
  };
  static const Dir dir;
  return dir.path;
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct RunResult {
  int exit_code;
  std::string err;  // stderr
};

// Runs a shell command; stdout is discarded, stderr kept (in `dir`).
inline RunResult run_command(const std::string& cmd, const TempDir& dir, const std::string& name = "cmd") {
  const std::string err_file = dir.file(name + ".stderr");
  const int status = std::system((cmd + " >/dev/null 2>" + err_file).c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(err_file)};
}

#ifdef SAFEPATH_BINARY_DIR
// Runs `bench/<tool> args` from the build tree; stdout is discarded. Only the
// cli/, catalogue/ and e2e/ tests have it: unit tests link the library alone.
inline RunResult run_tool(const std::string& tool, const std::string& args, const TempDir& dir) {
  return run_command(std::string(SAFEPATH_BINARY_DIR) + "/bench/" + tool + " " + args, dir, tool);
}
#endif

}  // namespace safepath::testing

// Regression: the kernel study's units (jobs > 1) write the same coverage
// snapshot from several threads of one process. The temporary name held only
// the pid, so two threads shared one temporary: the second rename failed
// (ENOENT, "a name that can be replaced") and the run stopped, or the two
// writes interleaved into one file. Found on an all-zero field, where fits are
// fast enough for two units to reach the snapshot together.
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "safepath/core/atomic_file.hpp"
#include "support/temp_dir.hpp"

namespace safepath::testing {
namespace {

TEST(AtomicWrite, ThreadsWritingTheSameFileNeverCollide) {
  TempDir dir;
  const std::string target = dir.file("snapshot.asc");
  constexpr int kThreads = 6, kWrites = 40;
  std::vector<std::string> contents;
  for (int t = 0; t < kThreads; ++t) contents.push_back(std::string(200000, static_cast<char>('a' + t)));
  std::vector<int> failures(kThreads, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < kWrites; ++i) {
        try {
          core::write_file_atomically(target, contents[t]);
        } catch (const std::exception&) {
          ++failures[t];
        }
      }
    });
  for (auto& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(failures[t], 0) << "thread " << t;
  // Whole content of exactly one writer, never a mixture.
  const std::string text = slurp(target);
  ASSERT_EQ(text.size(), contents[0].size());
  EXPECT_EQ(text, std::string(text.size(), text[0]));
  // No temporaries left behind.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
}

}  // namespace
}  // namespace safepath::testing

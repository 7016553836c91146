// The one fork-join pool (core/parallel.hpp) and the study unit loop on it
// (core/unit_runner.hpp).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "safepath/core/parallel.hpp"
#include "safepath/core/unit_runner.hpp"

namespace safepath::core {
namespace {

TEST(ParallelFor, RunsEveryJobOnceWhateverTheWorkers) {
  for (int workers : {0, 1, 2, 3, 64}) {
    std::vector<std::atomic<int>> hits(50);
    parallel_for(50, workers, [&](int i) { ++hits[static_cast<std::size_t>(i)]; });
    for (auto& h : hits) EXPECT_EQ(h.load(), 1) << workers << " workers";
  }
  parallel_for(0, 4, [](int) { ADD_FAILURE() << "a job of none"; });
}

TEST(ParallelFor, RethrowsTheLowestNumberedFailureNotTheFirstInTime) {
  // Job 5 fails late, job 12 at once: the rule names job 5 whatever the timing
  // (job 5 is handed out before job 12, so it always runs).
  for (int workers : {1, 4}) {
    try {
      parallel_for(20, workers, [](int i) {
        if (i == 5) {
          std::this_thread::sleep_for(std::chrono::milliseconds(50));
          throw std::runtime_error("job 5");
        }
        if (i == 12) throw std::runtime_error("job 12");
      });
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "job 5") << workers << " workers";
    }
  }
}

TEST(ParallelFor, StartsNoJobAfterAFailureInOrder) {
  std::vector<int> ran;
  EXPECT_THROW(parallel_for(10, 1,
                            [&](int i) {
                              ran.push_back(i);
                              if (i == 3) throw std::runtime_error("job 3");
                            }),
               std::runtime_error);
  EXPECT_EQ(ran, (std::vector<int>{0, 1, 2, 3}));
}

TEST(UnitRunner, SkipsSavedUnitsAndCountsOnlyTheComputedOnes) {
  std::mutex m;
  std::set<int> computed;
  testing::internal::CaptureStderr();
  const int n = run_units({"demo", 5, 2, [](int i) { return "u" + std::to_string(i); },
                           [](int i) { return i == 1 || i == 3; },
                           [&](int i, Progress&) {
                             std::lock_guard<std::mutex> lock(m);
                             computed.insert(i);
                           }});
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_EQ(n, 3);
  EXPECT_EQ(computed, (std::set<int>{0, 2, 4}));
  // One line per unit, in Progress's format: skipped units say so.
  for (int i : {1, 3}) EXPECT_NE(log.find("] u" + std::to_string(i) + " already done  elapsed "), std::string::npos) << log;
  for (int i : {0, 2, 4}) EXPECT_NE(log.find("] u" + std::to_string(i) + " done  elapsed "), std::string::npos) << log;
  EXPECT_EQ(log.rfind("[demo ", 0), 0u) << log;
  EXPECT_NE(log.find("[demo 5/5] "), std::string::npos) << log;
}

TEST(UnitRunner, AFailingUnitStopsTheLoopAndIsRethrown) {
  int computed = 0;
  testing::internal::CaptureStderr();
  EXPECT_THROW(run_units({"demo", 6, 1, [](int i) { return "u" + std::to_string(i); }, [](int) { return false; },
                          [&](int i, Progress&) {
                            if (i == 2) throw std::runtime_error("unit 2");
                            ++computed;
                          }}),
               std::runtime_error);
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_EQ(computed, 2);
  EXPECT_EQ(log.find("u2 done"), std::string::npos) << log;
}

}  // namespace
}  // namespace safepath::core

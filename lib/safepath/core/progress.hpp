#pragma once
// One progress line per finished unit of work on stderr: what finished, how
// many of how many, elapsed time and an ETA from the mean time per unit so far.
#include <chrono>
#include <mutex>
#include <string>

namespace safepath::core {

class Progress {
 public:
  Progress(std::string task, int total);
  // Thread-safe; `what` names the unit ("b/matern_add/seed 1").
  void finished(const std::string& what);
  // A unit that was already done by an earlier run (resume): counted, not timed.
  void skipped(const std::string& what);
  // A line about work in progress (no count change), e.g. a turn inside a unit.
  void note(const std::string& what);
  int done() const { return done_; }

 private:
  void print(const std::string& what, const char* verb);
  std::string task_;
  int total_;
  int done_ = 0;
  int timed_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

std::string format_duration(double seconds);

}  // namespace safepath::core

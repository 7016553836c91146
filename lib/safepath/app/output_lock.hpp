#pragma once
// One run of a driver per output folder (docs/design.md §5, Output lock).
// Two runs of one driver into one --out at once would each write the folder's
// CSVs and tables (each file atomically, core/atomic_file.hpp) from their own
// settings, so the folder could end up holding one run's CSV beside the
// other's tables. The lock refuses the second run with one line instead.
//
// It is flock(2) on <out>/.<program>.lock: the kernel releases it when the
// process ends, however it ends (a crash or kill -9 leaves no stale lock, at
// most the empty file, which the next run locks again). Per program, because
// different drivers write different files into one folder (kernel_rmse and
// path_study both into reports/data) and may run side by side.
//
// Shards (--shard i/N) of one study run at once by design, each writing only
// its own units atomically: they take the lock shared, which keeps out an
// assembling run (a whole run, --merge, --tables-only) but not each other.
#include <string>

namespace safepath::app {

class OutputLock {
 public:
  enum class Mode { Exclusive, Shared };
  // Creates `dir` if needed and locks it for `program`, or throws InputError
  // "<dir>: output folder: ..." naming the run that holds it.
  OutputLock(const std::string& dir, const std::string& program, Mode mode = Mode::Exclusive);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
  Mode mode_;
};

}  // namespace safepath::app

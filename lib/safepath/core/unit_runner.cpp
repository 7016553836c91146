#include "safepath/core/unit_runner.hpp"

#include <atomic>

#include "safepath/core/parallel.hpp"

namespace safepath::core {

int run_units(const UnitLoop& loop) {
  Progress progress(loop.task, loop.units);
  std::atomic<int> computed{0};
  parallel_for(loop.units, loop.jobs, [&](int i) {
    const std::string what = loop.what(i);
    if (loop.saved(i)) return progress.skipped(what);
    loop.compute(i, progress);
    ++computed;
    progress.finished(what);
  });
  return computed;
}

}  // namespace safepath::core

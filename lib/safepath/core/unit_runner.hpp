#pragma once
// The loop every study runs over its units (core/unit_store.hpp): the units
// in parallel, each one skipped if an earlier run already saved it, one
// progress line per unit ("[task k/n] <what> done" or "... already done").
// It needs no study type, only the unit's name, whether it is saved and how
// to compute it, so it lives in core beside the store and the pool.
#include <functional>
#include <string>

#include "safepath/core/progress.hpp"

namespace safepath::core {

struct UnitLoop {
  std::string task;  // the progress lines' task name, e.g. "kernel_rmse"
  int units = 0;     // this process's units, 0..units-1
  int jobs = 1;      // units computed at once (core/parallel.hpp's rule on errors)
  std::function<std::string(int)> what;                // names unit i in its progress line
  std::function<bool(int)> saved;                      // unit i's files are all in the store
  std::function<void(int, Progress&)> compute;         // computes and saves unit i; may add progress notes
};

// Runs the loop; returns how many units it computed (the skipped ones not
// counted). A unit that throws stops the loop (no new unit starts) and its
// exception is rethrown once the running ones have finished and saved.
int run_units(const UnitLoop& loop);

}  // namespace safepath::core

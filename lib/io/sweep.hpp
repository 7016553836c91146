#pragma once
// One process's part in a sweep of a study's units (docs/design.md §4.9): all of
// them (the default), one shard of them, or none (merge). A shard computes and
// saves its units only; the merge computes nothing and assembles the study's
// CSVs from the saved units, which must all be there. Units are taken in the
// study's fixed order, so the shards of i/N for i = 0..N-1 cover every unit once
// and a merge is byte-identical to a single-process run of the same settings.
#include <cstddef>
#include <string>
#include <vector>

#include "safepath/io/unit_store.hpp"

namespace safepath::io {

struct Sweep {
  int shard = 0;
  int shards = 1;           // 1 = this process runs every unit and writes the outputs
  bool merge_only = false;  // run nothing; assemble the saved units

  bool sharded() const { return shards > 1; }
  // Whether this process computes unit i (of the study's ordered list).
  bool runs(int i) const { return !merge_only && i % shards == shard; }
  // Whether this process writes the study's CSVs and tables.
  bool assembles() const { return !sharded() || merge_only; }
};

// "i/N" with 0 <= i < N (N = the number of units runs exactly one unit each).
// Throws InputError(flag, ...) otherwise.
Sweep parse_shard(const std::string& text, const std::string& flag = "--shard");

// Throws InputError("--shard", ...) if there are more shards than the study's
// `units` (each shard must have a unit: a larger N is a miscount).
void check_shard_count(const Sweep& sweep, std::size_t units);

// Before a merge: throws InputError naming the first unit that is missing
// from `store`, or that was saved under other settings (a file of the same
// unit with another settings hash), and how many units are missing in all.
void require_units(const UnitStore& store, const std::vector<std::string>& units);

}  // namespace safepath::io

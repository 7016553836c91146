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

#include "safepath/core/unit_store.hpp"

namespace safepath::core {

struct Sweep {
  int shard = 0;
  int shards = 1;           // 1 = this process runs every unit and writes the outputs
  bool merge_only = false;  // run nothing; assemble the saved units
  bool check_only = false;  // with merge_only: check the saved units' settings, assemble nothing (start_unit_check)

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
// In a unit check (start_unit_check) it instead prints every such unit and
// throws UnitCheckDone.
void require_units(const UnitStore& store, const std::vector<std::string>& units);

// The stale-report check (--check-units, docs/design.md §4.6): the study runs
// as a merge (it computes nothing), forms its settings key and unit names by
// its own code, and require_units compares them with the saved units: a line
// on stdout for every unit file saved under another settings key ("<file>:
// stale: <what differs>") or not saved at all ("<file>: missing: ..."), then
// a summary on stderr. The units are those in the store's folder or, where
// that folder holds none and `record` names a manifest.json, those the
// manifest records (units are not committed; the manifest is). Process-wide:
// the drivers call it while parsing their flags, before the study runs.
void start_unit_check(const std::string& record);
bool unit_check_started();

// Thrown by require_units at the end of a unit check (not an error: it ends
// the study before anything is assembled); app::guarded_main returns `status`,
// 0 if every unit is saved under the current settings, else 1.
struct UnitCheckDone {
  int status;
};

// What differs between a unit's recorded settings key and the current one,
// token by token ("v5 -> v6, rrt_iterations=5000 -> 6000, x=1 only in the
// unit"); "" if they are equal.
std::string settings_difference(const std::string& recorded, const std::string& current);

}  // namespace safepath::core

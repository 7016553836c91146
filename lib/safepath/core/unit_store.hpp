#pragma once
// Resumable runs: a long study is split into units (one scenario × kernel ×
// seed, say). Each finished unit's CSV rows are saved atomically under a
// folder of its own; a rerun skips units already saved, and the final CSV is
// assembled from the units in a fixed order, so it is byte-identical however
// the run was interrupted, resumed or parallelised.
//
// Beside each unit's rows, "<unit>.<hash>.csv", a provenance record
// "<unit>.<hash>.prov" says what computed it: the git commit of the source the
// program was built from (and whether that tree had uncommitted changes) and
// the whole settings key. The rows file stays exactly the rows, so units
// saved before records existed are still reused (their record reads as
// "unknown"). docs/design.md §4.6.
#include <optional>
#include <string>
#include <vector>

namespace safepath::core {

// What a unit's provenance record says.
struct UnitRecord {
  std::string commit = "unknown";  // 40 hex digits, or "unknown"
  bool dirty = false;              // the source tree had uncommitted changes
  std::string settings;            // the store's whole settings key; "" if not recorded
};

// The commit of the source tree this library was built from, and whether it
// was dirty (changes under reports/ do not count), asked of git once per
// process; "unknown" if git or the tree is absent.
const UnitRecord& build_revision();

class UnitStore {
 public:
  // `dir` holds one file per finished unit; `settings_key` names the settings
  // the units were computed with: units saved under other settings are stale
  // and recomputed.
  // keep_records = false for a cache whose entries no result stands on (the
  // refit memo): its files are then only the entries.
  UnitStore(std::string dir, std::string settings_key, bool keep_records = true);

  bool done(const std::string& unit) const;
  // Saves the rows (CSV body lines without the header) of a finished unit,
  // after its provenance record (build_revision() and the settings key).
  void save(const std::string& unit, const std::string& rows) const;
  std::string load(const std::string& unit) const;

  // Writes header + every unit's rows, in the order given, to `path` atomically.
  void assemble(const std::string& path, const std::string& header, const std::vector<std::string>& units) const;

  const std::string& dir() const { return dir_; }
  const std::string& settings_key() const { return settings_key_; }
  // The 12 hex digits of the settings key that end every unit file's stem.
  std::string settings_hash() const;
  // The file a unit is (or would be) saved in.
  std::string path(const std::string& unit) const { return file(unit); }
  // Files in dir() of `unit` saved under other settings than this store's.
  std::vector<std::string> stale_files(const std::string& unit) const;

 private:
  std::string file(const std::string& unit) const;
  std::string dir_;
  std::string settings_key_;
  bool keep_records_ = true;
};

// "<dir>/x.<hash>.csv" -> "<dir>/x.<hash>.prov": where a unit file's record is.
std::string record_path(const std::string& unit_file);
// The record of a unit file; nullopt if it has none (saved before records).
// Throws InputError naming the record if it is malformed.
std::optional<UnitRecord> read_record(const std::string& unit_file);
// The settings hash in a unit file's name ("x.0123456789ab.csv" ->
// "0123456789ab"); "" if the name has none.
std::string settings_hash_of(const std::string& unit_file);

}  // namespace safepath::core

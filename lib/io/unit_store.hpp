#pragma once
// Resumable runs: a long study is split into units (one scenario × kernel ×
// seed, say). Each finished unit's CSV rows are saved atomically under a
// folder of its own; a rerun skips units already saved, and the final CSV is
// assembled from the units in a fixed order, so it is byte-identical however
// the run was interrupted, resumed or parallelised.
#include <functional>
#include <string>
#include <vector>

namespace safepath::io {

class UnitStore {
 public:
  // `dir` holds one file per finished unit; `settings_key` names the settings
  // the units were computed with: units saved under other settings are stale
  // and recomputed.
  UnitStore(std::string dir, std::string settings_key);

  bool done(const std::string& unit) const;
  // Saves the rows (CSV body lines without the header) of a finished unit.
  void save(const std::string& unit, const std::string& rows) const;
  std::string load(const std::string& unit) const;

  // Writes header + every unit's rows, in the order given, to `path` atomically.
  void assemble(const std::string& path, const std::string& header, const std::vector<std::string>& units) const;

  const std::string& dir() const { return dir_; }
  // The file a unit is (or would be) saved in.
  std::string path(const std::string& unit) const { return file(unit); }
  // Files in dir() of `unit` saved under other settings than this store's.
  std::vector<std::string> stale_files(const std::string& unit) const;

 private:
  std::string file(const std::string& unit) const;
  std::string dir_;
  std::string settings_key_;
};

// Runs body(i) for i in [0, n) on `jobs` threads (jobs <= 1: in order, on this
// thread). The first exception is rethrown after all threads stop.
void parallel_for(int n, int jobs, const std::function<void(int)>& body);

}  // namespace safepath::io

#pragma once
// Provenance: what produced a set of results (docs/design.md §4.6 manifest.json): the git
// commit and whether the code was dirty (changes under reports/ do not count), compiler and flags, library versions,
// the machine. Callers add their own settings, seeds and wall times.
#include <optional>
#include <string>

#include "safepath/core/settings.hpp"
#include "safepath/core/source_revision.hpp"

#include <nlohmann/json.hpp>

namespace safepath::app {

// Collected once per call; shells out to git (in `source_dir`, the checkout the
// programs were built from) and dpkg-query (absent tools give "unknown" rather
// than an error, so a manifest never stops a run).
nlohmann::json environment_manifest(const std::string& source_dir);

// The units of every study store under `reports_dir` (data/units/<study>/ and
// data/<run>/units/<study>/; the refit memo, units/refits, is no study's
// results), one entry per store folder in name order: "dir" (relative to
// reports_dir), "settings" (settings hash -> the whole key, from the units'
// records; a hash whose units have no record maps to ""), "unit_files",
// "commits" (commit -> how many files were computed at it, "unknown" for
// files saved before unit records, "+dirty" marking a tree with uncommitted
// changes) and "files" (commit -> the file names, sorted). With `since` (Unix
// seconds, the run's start), also "computed" (files saved at or after it)
// and "reused" (the others), each with its commits.
nlohmann::json units_manifest(const std::string& reports_dir, std::optional<long long> since = std::nullopt);

// An option struct's settings and unit fields as the manifest's
// code_settings shows them (core/settings.hpp): numbers and flags as JSON
// numbers and booleans, lists as arrays, groups as objects; the place fields
// (folders, jobs, threads) are left out, as the machine's and not the code's.
class SettingsJson {
 public:
  template <class T>
  void setting(const char* name, const T& value, const char*) { json_[name] = to_json(value); }
  template <class T>
  void unit(const char* name, const T& value, const char*) { json_[name] = to_json(value); }
  template <class T>
  void place(const char*, const T&, const char*) {}
  template <class S>
  void group(const char* name, const S& sub) {
    SettingsJson inner;
    describe(inner, sub);
    json_[name] = inner.json_;
  }
  const nlohmann::json& json() const { return json_; }

 private:
  template <class T>
  static nlohmann::json to_json(const T& value) {
    if constexpr (std::is_arithmetic_v<T>) {
      return value;
    } else if constexpr (std::is_same_v<T, std::string>) {
      return value;
    } else if constexpr (core::is_optional<T>::value || std::is_enum_v<T> || core::has_describe<T>::value) {
      return core::setting_text(value);
    } else {
      nlohmann::json a = nlohmann::json::array();
      for (const auto& x : value) a.push_back(to_json(x));
      return a;
    }
  }
  nlohmann::json json_ = nlohmann::json::object();
};

template <class S>
nlohmann::json settings_json(const S& options) {
  SettingsJson j;
  describe(j, options);
  return j.json();
}

}  // namespace safepath::app

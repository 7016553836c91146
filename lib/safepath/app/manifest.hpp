#pragma once
// Provenance: what produced a set of results (docs/design.md §4.6 manifest.json): the git
// commit and whether the code was dirty (changes under reports/ do not count), compiler and flags, library versions,
// the machine. Callers add their own settings, seeds and wall times.
#include <optional>
#include <string>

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

}  // namespace safepath::app

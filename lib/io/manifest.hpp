#pragma once
// Provenance: what produced a set of results (docs/design.md §4.6 manifest.json): the git
// commit and whether the code was dirty (changes under reports/ do not count), compiler and flags, library versions,
// the machine. Callers add their own settings, seeds and wall times.
#include <string>

#include <nlohmann/json.hpp>

namespace safepath::io {

// Collected once per call; shells out to git (in `source_dir`, the checkout the
// programs were built from) and dpkg-query (absent tools give "unknown" rather
// than an error, so a manifest never stops a run).
nlohmann::json environment_manifest(const std::string& source_dir);

}  // namespace safepath::io

#pragma once
// Path polylines on disk: a CSV with the header x_m,y_m, one waypoint a row.
// Written by the planners' drivers and read back by the vessel follower.
#include <string>

#include "safepath/plan/path.hpp"

namespace safepath::plan {

// Atomic (temp file + rename), shortest round-trip number format.
void write_path_csv(const std::string& file, const Path& path);

// Throws core::InputError naming the file for a missing x_m / y_m column, a
// non-numeric or non-finite entry, or fewer than `min_points` rows.
Path read_path_csv(const std::string& file, std::size_t min_points = 2);
// The same from text in memory; `source` names it in errors.
Path parse_path_csv(const std::string& text, const std::string& source, std::size_t min_points = 2);

}  // namespace safepath::plan

#pragma once
// Which field a study row stands for (docs/design.md §4.1). The ids a–f name
// seeded scenario *families*: study seed k runs on realisation k of each, so a
// family contributes one field per seed. Every other scenario (a real field
// under scenarios/real/, a user's .json or .asc) is one fixed field, and its
// seeds change only the sonar noise, the refit half and the planners' samples.
#include <cstdint>
#include <string>

namespace safepath::scenario {

// True for the family ids 'a'..'f'.
inline bool is_family(const std::string& scenario_id) {
  return scenario_id.size() == 1 && scenario_id[0] >= 'a' && scenario_id[0] <= 'f';
}

// The realisation a study seed runs on: the seed itself for a family, 1 (the
// one field there is) for a fixed field.
inline std::uint64_t realisation_for_seed(const std::string& scenario_id, std::uint64_t seed) {
  return is_family(scenario_id) ? seed : 1;
}

// The per-field label of tables and figures: "a#3" (family a, realisation 3)
// or the fixed field's id ("volcano").
inline std::string field_label(const std::string& scenario_id, std::uint64_t seed) {
  return is_family(scenario_id) ? scenario_id + "#" + std::to_string(seed) : scenario_id;
}

}  // namespace safepath::scenario

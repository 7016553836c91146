#pragma once
// Which field a study row stands for (docs/design.md §4.1). The ids a–h name
// seeded scenario *families*: study seed k runs on realisation k of each, so a
// family contributes one field per seed. Every other scenario (a real field
// under scenarios/real/, a user's .json or .asc) is one fixed field, and its
// seeds change only the sonar noise, the refit half and the planners' samples.
#include <cstdint>
#include <string>

namespace safepath::scenario {

// How a study treats a family's seeds: each seed a new realisation (the
// design), or every seed on realisation 1 (the committed grid: the seeds then
// change only the noise, as before the families; kept so a result made that
// way can be reproduced and checked).
enum class FieldMode { Realisations, Fixed };

// The last family id: a-f are the paper's six stand-ins, g and h the
// obstacle-bearing families beyond them (generator.hpp).
inline constexpr char kLastFamily = 'h';

// True for the family ids 'a'..kLastFamily.
inline bool is_family(const std::string& scenario_id) {
  return scenario_id.size() == 1 && scenario_id[0] >= 'a' && scenario_id[0] <= kLastFamily;
}

// The realisation a study seed runs on: the seed itself for a family, 1 (the
// one field there is) for a fixed field or in FieldMode::Fixed.
inline std::uint64_t realisation_for_seed(const std::string& scenario_id, std::uint64_t seed,
                                          FieldMode mode = FieldMode::Realisations) {
  return is_family(scenario_id) && mode == FieldMode::Realisations ? seed : 1;
}

// The per-field label of tables and figures: "a#3" (family a, realisation 3)
// or the fixed field's id ("volcano"; also a family in FieldMode::Fixed).
inline std::string field_label(const std::string& scenario_id, std::uint64_t seed,
                               FieldMode mode = FieldMode::Realisations) {
  return is_family(scenario_id) && mode == FieldMode::Realisations ? scenario_id + "#" + std::to_string(seed)
                                                                  : scenario_id;
}

// "realisations" / "fixed", the command lines' spelling (--fields).
inline const char* to_string(FieldMode mode) { return mode == FieldMode::Realisations ? "realisations" : "fixed"; }
inline FieldMode field_mode_named(const std::string& name) {
  return name == "fixed" ? FieldMode::Fixed : FieldMode::Realisations;  // the drivers' --fields check allows these two only
}

}  // namespace safepath::scenario

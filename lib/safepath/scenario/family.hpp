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

// Whether a kernel or path study runs the seed at `index` (0-based, in the
// order of its --seeds) on this scenario. A family: every seed, each on its
// own realisation. A fixed field: its first seed only, since its other seeds
// would re-draw only the sensor noise, the refit half and the planners'
// samples: replicates of one field, which measure determinism, not
// generality, and would count that field as five. (The survey study has
// always run a fixed field once.) In FieldMode::Fixed every seed runs: that
// mode reproduces the runs before the families, seeds as noise replicates.
inline bool study_runs_seed(const std::string& scenario_id, std::size_t index, FieldMode mode) {
  return index == 0 || mode == FieldMode::Fixed || is_family(scenario_id);
}

// The per-field label of tables and figures: "a#3" (family a, realisation 3)
// or the fixed field's id ("volcano"; also a family in FieldMode::Fixed).
inline std::string field_label(const std::string& scenario_id, std::uint64_t seed,
                               FieldMode mode = FieldMode::Realisations) {
  return is_family(scenario_id) && mode == FieldMode::Realisations ? scenario_id + "#" + std::to_string(seed)
                                                                  : scenario_id;
}

// The cluster a field counts in when fields are judged together
// (docs/design.md §4.7, Clusters): fields of one cluster are not independent
// trials. A family's realisations share its kind of seabed: the family id.
// Windows of one raster share its source: a fixed field's id up to its first
// '_' ("etopo_hawaii" and "etopo_azores" are both "etopo"; "volcano" is
// itself). The real fields' recipes keep to this (tests/unit/scenario/
// real_fields_test.cpp: one prefix per raster, one raster per prefix); a
// user's own fields named "x_1", "x_2" count as one cluster, the safe side.
inline std::string cluster_of(const std::string& scenario_id) {
  if (is_family(scenario_id)) return scenario_id;
  const std::size_t cut = scenario_id.find('_');
  return cut == 0 || cut == std::string::npos ? scenario_id : scenario_id.substr(0, cut);
}

// "realisations" / "fixed", the command lines' spelling (--fields).
inline const char* to_string(FieldMode mode) { return mode == FieldMode::Realisations ? "realisations" : "fixed"; }
inline FieldMode field_mode_named(const std::string& name) {
  return name == "fixed" ? FieldMode::Fixed : FieldMode::Realisations;  // the drivers' --fields check allows these two only
}

}  // namespace safepath::scenario

#pragma once
// The fields a study runs on (scenario/family.hpp): one per scenario and seed.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "safepath/scenario/family.hpp"
#include "safepath/scenario/scenario.hpp"

namespace safepath::study {

// fields[si][j]: scenario `specs[si]` under `seeds[j]` (a family's realisation
// seeds[j] in FieldMode::Realisations, else the scenario as loaded). Scenarios for which `needed(si)` is false
// (a shard's other scenarios) stay default-constructed and are never run.
// A study that plans (`plans`) poses the fields' planning problem, so each
// field loaded passes the problem check first (problem::rate_query on its
// query, the scenario's start and goal): a goal inside an obstacle of the
// dilated truth, or no safe path on the truth, is a core::InputError naming
// the field and the query before any unit runs.
std::vector<std::vector<scenario::Scenario>> load_study_fields(const std::vector<std::string>& specs,
                                                               const std::vector<std::uint64_t>& seeds,
                                                               const std::string& scenario_dir,
                                                               const std::function<bool(std::size_t)>& needed,
                                                               scenario::FieldMode mode, bool plans);

}  // namespace safepath::study

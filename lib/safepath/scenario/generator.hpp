#pragma once
// The synthetic seabed-complexity scenario families (docs/design.md §4.1): a–f,
// the paper's six stand-ins (its HUGIN data sets are not public; these have the
// same character: sharp boundaries and patches as well as smooth variation),
// and g, h beyond them, where obstacles lie across most paths (scattered
// rocks, a wreck field), so that safety is at stake on most synthetic fields. Each
// family is a kind of seabed whose feature positions, sizes, orientations and
// levels are drawn per realisation; realisation 1 is the committed .asc (the
// paper-facing figures), and every realisation is a pure function of the
// family's seed and its number, so regenerating reproduces it byte for byte.
#include <cstdint>
#include <string>
#include <vector>

#include "safepath/field/field.hpp"
#include "safepath/field/obstacles.hpp"

namespace safepath::scenario {

struct BuiltinScenario {
  char id;                  // 'a'..'h'
  std::string name;         // short title for figures
  std::string description;  // one sentence
  std::uint64_t seed;       // the family's generator seed (realisation 1's)
  // Non-empty for a family that holds features finer than the survey's 5 m
  // bins resolve (a wavelength under two bins) on purpose: what they are.
  std::string sub_bin_features;
};

// Realisations are numbered from 1 (study seed k runs on realisation k); a
// draw that is no safe-path problem is drawn again, at most this often.
inline constexpr int kMaxDrawAttempts = 64;
// A drawn realisation is kept only if it is a safe-path problem for the
// planners' defaults (field/obstacles.hpp): start and goal, `inset` metres in
// from opposite corners, joined by cells below field::kObstacleThreshold and
// outside field::kDilationRadiusM of any cell at or above it.

const std::vector<BuiltinScenario>& builtin_scenarios();
const BuiltinScenario& builtin_scenario(char id);
// The ids of the families that hold sub-bin features on purpose ("e", "f").
std::vector<std::string> sub_bin_families();  // throws core::InputError for unknown ids

// Generates scenario `id` on a cols × rows grid of `cell` metres (the suite's
// default is 256 × 256 at 1 m). Values are in [0,1] and rounded to the six
// decimals the .asc format stores, so the in-memory field equals the file.
field::Field generate_scenario(char id, int cols = 256, int rows = 256, double cell = 1.0);

// Realisation `realisation` (≥ 1) of family `id`; 1 is generate_scenario's field.
// Throws core::InputError for an unknown id or a realisation out of range.
field::Field generate_realisation(char id, std::uint64_t realisation, int cols = 256, int rows = 256,
                                  double cell = 1.0);

// The generator seed of a realisation's `attempt`-th draw (realisation 1: the family's seed).
std::uint64_t realisation_seed(char id, std::uint64_t realisation, int attempt);

// Whether start and goal (`inset` m in from the south-west and north-east
// corners) are joined by a path of free cells (see field/obstacles.hpp).
bool is_safe_path_problem(const field::Field& f, double inset = 10.0);

}  // namespace safepath::scenario

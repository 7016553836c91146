#pragma once
// The six synthetic seabed-complexity scenarios a–f (docs/design.md §4.1). The paper's
// HUGIN data sets are not public; these stand-ins have the same character:
// sharp boundaries and patches as well as smooth variation. Each is a pure
// function of its fixed seed, so regenerating reproduces the committed .asc.
#include <cstdint>
#include <string>
#include <vector>

#include "safepath/field/field.hpp"

namespace safepath::scenario {

struct BuiltinScenario {
  char id;                  // 'a'..'f'
  std::string name;         // short title for figures
  std::string description;  // one sentence
  std::uint64_t seed;       // fixed generator seed
};

const std::vector<BuiltinScenario>& builtin_scenarios();
const BuiltinScenario& builtin_scenario(char id);  // throws io::InputError for unknown ids

// Generates scenario `id` on a cols × rows grid of `cell` metres (the suite's
// default is 256 × 256 at 1 m). Values are in [0,1] and rounded to the six
// decimals the .asc format stores, so the in-memory field equals the file.
field::Field generate_scenario(char id, int cols = 256, int rows = 256, double cell = 1.0);

}  // namespace safepath::scenario
